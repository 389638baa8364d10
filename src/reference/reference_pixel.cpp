#include "reference_pixel.h"

#include <algorithm>
#include <cmath>

#include "camera.h"
#include "shadow_tracer.h"
#include "shared_types.h"

namespace illum::reference {
namespace {

// What a pixel's ray finds on its triangle: the barycentrics (clamped, and
// as they are), the texture coordinates with their footprint, and the vertex
// colour.
struct SurfaceAt {
    glm::dvec3 b;
    glm::dvec3 unclamped;
    Texcoords texcoords{};
    glm::dvec4 colour{0.0};
};

SurfaceAt surfaceAt(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y, uint32_t triangle) {
    const uint32_t* idx = cornersOf(scene, triangle);
    glm::dvec3 centre = rayBarycentrics(scene, settings, x, y, triangle);
    SurfaceAt s;
    s.unclamped = centre;
    s.b = glm::max(centre, glm::dvec3(0.0));
    s.b /= s.b.x + s.b.y + s.b.z;
    // The footprint: the unclamped barycentrics of the next pixels' rays, less this one's.
    glm::dvec3 right = rayBarycentrics(scene, settings, x + 1, y, triangle) - centre;
    glm::dvec3 below = rayBarycentrics(scene, settings, x, y + 1, triangle) - centre;
    for (int k = 0; k < 3; ++k) {
        const Vertex& v = scene.vertices[idx[k]];
        glm::dvec2 uv[2] = {glm::dvec2(v.texcoord), glm::dvec2(v.texcoord1)};
        for (int set = 0; set < 2; ++set) {
            s.texcoords.at[set] += s.b[k] * uv[set];
            s.texcoords.dx[set] += right[k] * uv[set];
            s.texcoords.dy[set] += below[k] * uv[set];
        }
        s.colour += s.b[k] * glm::dvec4(v.colour);
    }
    return s;
}

// As shaders/material.glsl's blendThreshold.
double blendThreshold(uint32_t x, uint32_t y, uint32_t triangle) {
    uint32_t h = (x * 0x8da6b343u) ^ (y * 0xd8163841u) ^ (triangle * 0xcb1ab31fu);
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return double(h >> 8) / 16777216.0;
}

}  // namespace

glm::dvec3 rayBarycentrics(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y,
                           uint32_t triangle) {
    CameraRays camera = cameraRays(scene.camera, settings.width, settings.height);
    glm::dvec3 origin, direction;
    pixelRay(camera, settings.width, settings.height, x, y, origin, direction);
    const uint32_t* idx = cornersOf(scene, triangle);
    glm::dvec3 p0 = position(scene, idx[0]), e1 = position(scene, idx[1]) - p0, e2 = position(scene, idx[2]) - p0;
    glm::dvec3 p = glm::cross(direction, e2);
    double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-300) return glm::dvec3(1.0 / 3.0);
    glm::dvec3 s = origin - p0;
    double u = glm::dot(s, p) / det, v = glm::dot(direction, glm::cross(s, e1)) / det;
    return {1.0 - u - v, u, v};
}

bool seenFromBehind(const Scene& scene, uint32_t triangle) {
    const uint32_t* idx = cornersOf(scene, triangle);
    glm::dvec3 p0 = position(scene, idx[0]);
    glm::dvec3 n = glm::cross(position(scene, idx[1]) - p0, position(scene, idx[2]) - p0);
    glm::dvec3 eye(scene.camera.eye);
    glm::dvec3 toEye = scene.camera.orthoHeight > 0.0f ? eye - glm::dvec3(scene.camera.target) : eye - p0;
    return glm::dot(n, toEye) < 0.0;
}

// The G-buffer pass takes the footprint from the fragment's derivatives,
// this from ray differentials: the two agree closely, not exactly.
double alphaMargin(const Scene& scene, const MipChains& chains, const RenderSettings& settings, uint32_t x,
                   uint32_t y, uint32_t triangle) {
    const Material& m = materialOf(scene, triangle);
    if (m.alphaMode == AlphaMode::Opaque) return INFINITY;
    SurfaceAt s = surfaceAt(scene, settings, x, y, triangle);
    double alpha = m.alpha * s.colour.a * sampleSlot(chains, m.baseColorTexture, s.texcoords, true).a;
    if (m.alphaMode == AlphaMode::Mask) return alpha - m.alphaCutoff;
    return alpha - blendThreshold(x, y, triangle);
}

namespace {

// As surface.glsl's strokeColour: a point's vertex colour; a segment's two
// ends' mixed at its point nearest the pixel's camera ray.
void explainStroke(const Scene& scene, const glm::dvec3& origin, const glm::dvec3& direction, uint32_t id,
                   PixelExplanation& px) {
    const uint32_t first = id & ILLUM_ID_VERTEX_MASK;
    px.vertices[0] = first;
    px.material = scene.vertices[first].material;
    const glm::dvec3 c0(scene.vertices[first].colour);
    if (!(id & ILLUM_ID_LINE)) {
        px.stroke = StrokeKind::Points;
        px.value = c0;
        return;
    }
    px.stroke = StrokeKind::Lines;
    px.vertices[1] = first + 1;
    const glm::dvec3 p0 = position(scene, first), e = position(scene, first + 1) - p0, w = p0 - origin;
    const double a = glm::dot(e, e), b = glm::dot(e, direction), c = glm::dot(direction, direction);
    const double denominator = a * c - b * b;
    const double t = denominator > 1e-12 * a * c
                         ? std::clamp((b * glm::dot(direction, w) - c * glm::dot(e, w)) / denominator, 0.0, 1.0)
                         : 0.0;
    px.barycentrics = glm::dvec3(t, 0.0, 0.0);
    px.value = glm::mix(c0, glm::dvec3(scene.vertices[first + 1].colour), t);
}

}  // namespace

PixelExplanation explainPixel(const Scene& scene, const MipChains& chains, const RenderSettings& settings,
                              bool materialInputs, uint32_t x, uint32_t y, uint32_t triangleId, bool keepTerms) {
    PixelExplanation px;
    if (triangleId == 0 || (triangleId & (ILLUM_ID_POINT | ILLUM_ID_LINE))) {
        glm::dvec3 origin, direction;
        pixelRay(cameraRays(scene.camera, settings.width, settings.height), settings.width, settings.height, x, y,
                 origin, direction);
        if (triangleId == 0) {
            px.value = backgroundAlong(scene, direction);
        } else {
            px.background = false;
            explainStroke(scene, origin, direction, triangleId, px);
        }
        return px;
    }
    px.background = false;
    ShadowTracer shadows{scene, chains};
    const uint32_t triangle = px.triangle = triangleId - 1;
    const uint32_t* idx = cornersOf(scene, triangle);
    for (int k = 0; k < 3; ++k) px.vertices[k] = idx[k];
    px.material = scene.vertices[idx[0]].material;
    const Material& m = scene.materials[px.material];
    SurfaceAt surface = surfaceAt(scene, settings, x, y, triangle);
    const glm::dvec3& b = px.barycentrics = surface.b;
    const bool phong = perPixel(settings.shading);
    px.coefficients = pixelMaterial(chains, m, surface.texcoords, glm::dvec3(surface.colour), phong,
                                    scene.environment != nullptr, keepTerms ? &px.textures : nullptr);

    // The attributes layout's P and N are the rasteriser's, interpolated at
    // the pixel centre, which its snapping covers up to 1/256 pixel outside
    // the triangle: there it extrapolates, where the ray's barycentrics are
    // clamped (on a sliver, by far more than the 1/256 pixel suggests).
    const glm::dvec3& interpolated = layoutOf(settings, materialInputs) == GBuffer::Attributes ? surface.unclamped : b;
    glm::dvec3 N(0.0);
    for (int k = 0; k < 3; ++k) {
        px.P += interpolated[k] * position(scene, idx[k]);
        N += interpolated[k] * normal(scene, idx[k]);
    }
    N = glm::normalize(N);
    if (phong) {
        glm::dvec4 tangent(0.0);
        for (int k = 0; k < 3; ++k) tangent += b[k] * glm::dvec4(scene.vertices[idx[k]].tangent);
        N = mappedNormal(chains, m, surface.texcoords, N, tangent);
    }
    glm::dvec3 p0 = position(scene, idx[0]), p1 = position(scene, idx[1]), p2 = position(scene, idx[2]);
    glm::dvec3 faceNormal = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    if (glm::dot(faceNormal, normal(scene, idx[0]) + normal(scene, idx[1]) + normal(scene, idx[2])) < 0.0)
        faceNormal = -faceNormal;
    px.flipped = m.doubleSided && seenFromBehind(scene, triangle);
    const double side = px.flipped ? -1.0 : 1.0;
    px.N = side * N;
    px.faceNormal = side * faceNormal;
    for (int k = 0; k < 3; ++k) px.vertexNormals[k] = side * normal(scene, idx[k]);
    px.V = glm::normalize(glm::dvec3(scene.camera.eye) - px.P);
    // Phong's shadow rays start on the smooth surface (shadows.glsl, liftToSmoothSurface).
    if (phong)
        for (int k = 0; k < 3; ++k)
            shadows.lift -= b[k] * std::min(0.0, glm::dot(px.P - position(scene, idx[k]), px.vertexNormals[k])) *
                            px.vertexNormals[k];
    const PhongCoefficients& c = px.coefficients.c;
    if (settings.view == View::Normals) {
        px.value = (settings.shading == Shading::Flat ? px.faceNormal : px.N) * 0.5 + 0.5;
        return px;
    }
    if (settings.view == View::Positions) {
        px.value = (px.P - glm::dvec3(scene.bounds.min)) / glm::max(glm::dvec3(scene.bounds.max - scene.bounds.min), 1e-6);
        return px;
    }

    const glm::dvec3 eye(scene.camera.eye);
    auto towardEye = [&](const glm::dvec3& at) { return glm::normalize(eye - at); };
    switch (settings.shading) {
        case Shading::Flat: {
            const glm::dvec3 centroid = (p0 + p1 + p2) / 3.0;
            PointMaterial point = pointMaterial(chains, m, px.coefficients, centroidTexcoords(scene, idx));
            Evaluation e = evaluateModel(scene, settings.specular, point.material, Evaluation::At::Centroid, centroid,
                                         px.faceNormal, towardEye(centroid), shadows, keepTerms);
            e.specularScale = point.specularScale;
            e.texel = point.texel;
            px.sums = {e.sums.diffuse, point.specularScale * e.sums.specular};
            px.ambientLight = e.ambientLight;
            px.evaluations.push_back(std::move(e));
            break;
        }
        case Shading::Gouraud: {
            // Where the raster pass interpolates the vertices' colours, its
            // weights are the interpolators', as for P and N above.
            const glm::dvec3& weights =
                rasterInterpolatesColours(settings, materialInputs) ? surface.unclamped : b;
            for (int k = 0; k < 3; ++k) {
                const glm::dvec3 corner = position(scene, idx[k]);
                PointMaterial point = pointMaterial(chains, m, px.coefficients, vertexTexcoords(scene, idx[k]));
                Evaluation e = evaluateModel(scene, settings.specular, point.material, Evaluation::At::Vertex, corner,
                                             px.vertexNormals[k], towardEye(corner), shadows, keepTerms);
                e.vertex = idx[k];
                e.weight = weights[k];
                e.specularScale = point.specularScale;
                e.texel = point.texel;
                px.sums.diffuse += weights[k] * e.sums.diffuse;
                px.sums.specular += weights[k] * point.specularScale * e.sums.specular;
                px.ambientLight += weights[k] * e.ambientLight;
                px.evaluations.push_back(std::move(e));
            }
            break;
        }
        case Shading::Phong:
        case Shading::Whitted:
            px.evaluations.push_back(evaluateModel(scene, settings.specular, px.coefficients, Evaluation::At::Pixel,
                                                   px.P, px.N, px.V, shadows, keepTerms));
            px.sums = px.evaluations[0].sums;
            px.ambientLight = px.evaluations[0].ambientLight;
            break;
    }
    px.ambient = c.ka * px.ambientLight;
    px.nearShadowEdge = shadows.nearEdge;
    // The debug views keep one term of the sum.
    switch (settings.view) {
        case View::Ambient: px.value = px.ambient; break;
        case View::Diffuse: px.value = c.kd * px.sums.diffuse; break;
        case View::Specular: px.value = c.ks * px.sums.specular; break;
        default: px.value = intensity(c, px.coefficients.emission, px.ambientLight, px.sums);
    }
    // Whitted's rays add to the model's sum (its debug views are Phong's).
    if (settings.shading == Shading::Whitted && settings.view == View::Shaded) {
        TracedRay primary;
        primary.origin = eye;
        primary.direction = glm::normalize(px.P - eye);
        primary.hit = true;
        primary.triangle = triangle;
        primary.barycentrics = b;
        primary.material = px.material;
        primary.coefficients = px.coefficients;
        primary.local = px.evaluations[0];
        primary.share = px.value;
        px.rays.push_back(std::move(primary));
        bool nearEdge = false;
        traceSecondaryRays(scene, chains, settings.specular, settings.depth, px.rays, keepTerms, nearEdge);
        px.nearRayEdge = nearEdge;
        px.value = glm::dvec3(0.0);
        for (const TracedRay& ray : px.rays) px.value += ray.share;
    }
    return px;
}

}  // namespace illum::reference
