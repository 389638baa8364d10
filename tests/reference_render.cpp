#include "reference_render.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "camera.h"
#include "material_mapping.h"
#include "mipmaps.h"
#include "reference_model.h"

namespace illum::test {
namespace {

using reference::LightSums;

reference::SpecularTerm term(Specular s) {
    return s == Specular::Phong ? reference::SpecularTerm::Phong : reference::SpecularTerm::Blinn;
}

glm::dvec3 position(const Scene& scene, uint32_t index) { return glm::dvec3(scene.vertices[index].position); }
glm::dvec3 normal(const Scene& scene, uint32_t index) { return glm::dvec3(scene.vertices[index].normal); }

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

int wrapTexel(int i, int n, Wrap mode) {
    if (mode == Wrap::ClampToEdge) return std::clamp(i, 0, n - 1);
    if (mode == Wrap::MirroredRepeat) {
        int period = ((i % (2 * n)) + 2 * n) % (2 * n);
        return period < n ? period : 2 * n - 1 - period;
    }
    return ((i % n) + n) % n;
}

// RGBA; `srgb` decodes RGB (alpha is always linear).
glm::dvec4 texel(const Texture& t, int x, int y, const TextureSlot& slot, bool srgb) {
    x = wrapTexel(x, int(t.width), slot.wrapU);
    y = wrapTexel(y, int(t.height), slot.wrapV);
    uint32_t packed = t.texels[size_t(y) * t.width + size_t(x)];
    glm::dvec4 c((packed & 0xff) / 255.0, ((packed >> 8) & 0xff) / 255.0, ((packed >> 16) & 0xff) / 255.0,
                 (packed >> 24) / 255.0);
    return srgb ? glm::dvec4(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), c.a) : c;
}

// One level, nearest or bilinear, sRGB decoded to linear before filtering.
glm::dvec4 sampleLevel(const Texture& t, glm::dvec2 uv, bool nearest, const TextureSlot& slot, bool srgb) {
    glm::dvec2 size(t.width, t.height);
    if (nearest) {
        glm::dvec2 at = glm::floor(uv * size);
        return texel(t, int(at.x), int(at.y), slot, srgb);
    }
    glm::dvec2 coord = uv * size - 0.5;
    glm::dvec2 base = glm::floor(coord), f = coord - base;
    int x = int(base.x), y = int(base.y);
    glm::dvec4 top = glm::mix(texel(t, x, y, slot, srgb), texel(t, x + 1, y, slot, srgb), f.x);
    glm::dvec4 bottom = glm::mix(texel(t, x, y + 1, slot, srgb), texel(t, x + 1, y + 1, slot, srgb), f.x);
    return glm::mix(top, bottom, f.y);
}

// Each texture's mip chain (src/mipmaps.h), made once per comparison.
using MipChains = std::vector<std::vector<Texture>>;

MipChains mipChains(const Scene& scene) {
    MipChains chains;
    std::vector<bool> colour = texturesReadAsColour(scene.materials, scene.textures.size());
    for (size_t i = 0; i < scene.textures.size(); ++i) chains.push_back(mipChain(scene.textures[i], colour[i]));
    return chains;
}

// As shaders/surface.glsl: the footprint's longer side in level-0 texels
// gives the level of detail; magnified, minified within level 0, the
// nearest level, or a blend of the two nearest.
glm::dvec4 sampleTexture(const MipChains& chains, const TextureSlot& slot, glm::dvec2 uv, glm::dvec2 dx, glm::dvec2 dy,
                         bool srgb) {
    if (slot.index < 0) return glm::dvec4(1.0);
    const std::vector<Texture>& chain = chains[size_t(slot.index)];
    glm::dvec2 size(chain[0].width, chain[0].height);
    glm::dvec2 a = dx * size, b = dy * size;
    double lod = 0.5 * std::log2(std::max(std::max(glm::dot(a, a), glm::dot(b, b)), 1e-30));
    if (!(lod > 0.0)) return sampleLevel(chain[0], uv, slot.magnifyNearest, slot, srgb);
    double top = double(chain.size() - 1);
    switch (slot.mipmaps) {
        case MipFilter::None: return sampleLevel(chain[0], uv, slot.minifyNearest, slot, srgb);
        case MipFilter::Nearest:
            return sampleLevel(chain[size_t(std::min(std::floor(lod + 0.5), top))], uv, slot.minifyNearest, slot, srgb);
        case MipFilter::Linear: break;
    }
    double level = std::min(lod, top);
    size_t lower = size_t(std::floor(level)), upper = std::min(lower + 1, chain.size() - 1);
    return glm::mix(sampleLevel(chain[lower], uv, slot.minifyNearest, slot, srgb),
                    sampleLevel(chain[upper], uv, slot.minifyNearest, slot, srgb), level - double(lower));
}

// The texture coordinates at the pixel, per set, and their change to the
// next pixel right and down (shaders/material.glsl's PixelTexcoords).
struct Texcoords {
    glm::dvec2 at[2], dx[2], dy[2];
};

// A texture slot at the pixel: its TEXCOORD set, then its transform, then its sampler.
glm::dvec4 sampleSlot(const MipChains& chains, const TextureSlot& slot, const Texcoords& uv, bool srgb) {
    int set = slot.texCoord == 1 ? 1 : 0;
    glm::dmat3x2 transform(slot.transform);
    glm::dmat2 linear(transform[0], transform[1]);
    return sampleTexture(chains, slot, transform * glm::dvec3(uv.at[set], 1.0), linear * uv.dx[set], linear * uv.dy[set],
                         srgb);
}

// The normal under the material's normal map, as shaders/material.glsl has it.
glm::dvec3 mappedNormal(const MipChains& chains, const Material& m, const Texcoords& texcoords, glm::dvec3 N,
                        glm::dvec4 tangent) {
    if (m.normalTexture.index < 0) return N;
    glm::dvec3 t = glm::dvec3(sampleSlot(chains, m.normalTexture, texcoords, false)) * 2.0 - 1.0;
    t.x *= m.normalScale;
    t.y *= m.normalScale;
    glm::dvec3 T = glm::dvec3(tangent) - N * glm::dot(N, glm::dvec3(tangent));
    if (glm::dot(T, T) < 1e-12) return N;
    T = glm::normalize(T);
    glm::dvec3 B = glm::cross(N, T) * (tangent.w < 0.0 ? -1.0 : 1.0);
    glm::dvec3 n = T * t.x + B * t.y + N * t.z;
    return glm::dot(n, n) > 0.0 ? glm::normalize(n) : N;
}

// The pixel's coefficients, as shaders/material.glsl makes them.
struct PixelMaterial {
    PhongCoefficients c;
    glm::dvec3 emission{0.0};
};

PixelMaterial pixelMaterial(const MipChains& chains, const Material& m, const Texcoords& texcoords,
                            const glm::dvec3& vertexColour, bool textureRoughness) {
    PixelMaterial p;
    glm::dvec3 surface = glm::dvec3(sampleSlot(chains, m.baseColorTexture, texcoords, true)) * vertexColour;
    glm::dvec3 glow(sampleSlot(chains, m.emissionTexture, texcoords, true));
    switch (m.kind) {
        case MaterialKind::Coefficients:
            p.c = {glm::dvec3(m.ka) * surface, glm::dvec3(m.kd) * surface, glm::dvec3(m.ks), double(m.ns)};
            p.emission = glm::dvec3(m.emission) * glow;
            break;
        case MaterialKind::MetallicRoughness: {
            glm::dvec3 metallicRoughness(sampleSlot(chains, m.metallicRoughnessTexture, texcoords, false));
            double occlusion = 1.0 + m.occlusionStrength * (sampleSlot(chains, m.occlusionTexture, texcoords, false).r - 1.0);
            double roughness = m.roughness * (textureRoughness ? metallicRoughness.g : 1.0);
            p.c = metallicRoughnessCoefficients(glm::dvec3(m.baseColor) * surface, m.metallic * metallicRoughness.b,
                                                roughness, occlusion);
            p.emission = glm::dvec3(m.emission) * glow;
            break;
        }
        case MaterialKind::Unlit: p.emission = glm::dvec3(m.baseColor) * surface; break;
    }
    return p;
}

// Shadow rays in double precision, from the origin shaders/shadows.glsl
// uses, over every triangle in a plain loop. `nearEdge` is set when a ray
// that nothing surely stops passes within Comparison::kShadowEdge
// (barycentric) of an occluder's edge, or that close to an alpha test's
// threshold: there float and double may decide differently.
struct ShadowTracer {
    const Scene& scene;
    const MipChains& chains;
    bool nearEdge = false;
    glm::dvec3 lift{0.0};  // added to each origin, as shaders/shadows.glsl's shadowLift

    // Whether triangle t's material lets the ray through at barycentrics b
    // (its alpha, at the texture's full resolution), and by how much it is sure.
    double alphaStops(uint32_t t, const glm::dvec3& b) const {
        const uint32_t* idx = &scene.indices[3 * size_t(t)];
        const Material& m = scene.materials[scene.vertices[idx[0]].material];
        if (m.alphaMode == AlphaMode::Opaque) return INFINITY;
        Texcoords uv{};
        double vertexAlpha = 0.0;
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = scene.vertices[idx[k]];
            uv.at[0] += b[k] * glm::dvec2(v.texcoord);
            uv.at[1] += b[k] * glm::dvec2(v.texcoord1);
            vertexAlpha += b[k] * v.colour.a;
        }
        double alpha = m.alpha * vertexAlpha * sampleSlot(chains, m.baseColorTexture, uv, true).a;
        return alpha - (m.alphaMode == AlphaMode::Mask ? m.alphaCutoff : 0.5);
    }

    bool visible(const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& L, double d) {
        double diagonal = std::max(glm::length(glm::dvec3(scene.bounds.max - scene.bounds.min)), 1e-6);
        double offset = ILLUM_SHADOW_RAY_OFFSET * diagonal;
        double end = d < 0.0 ? 2.0 * diagonal : d - offset;
        if (end <= 0.0) return true;
        glm::dvec3 origin = P + lift + N * offset;
        // A hit inside a triangle (in double precision) stops the ray; one
        // within the margins is a hit or a miss that float may see otherwise.
        bool sureHit = false, hit = false, close = false;
        for (uint32_t t = 0; t < scene.triangleCount(); ++t) {
            const uint32_t* idx = &scene.indices[3 * size_t(t)];
            glm::dvec3 p0 = position(scene, idx[0]), e1 = position(scene, idx[1]) - p0, e2 = position(scene, idx[2]) - p0;
            glm::dvec3 p = glm::cross(L, e2);
            double det = glm::dot(e1, p);
            if (std::abs(det) < 1e-300) continue;
            glm::dvec3 s = origin - p0, q = glm::cross(s, e1);
            double u = glm::dot(s, p) / det, v = glm::dot(L, q) / det, along = glm::dot(e2, q) / det;
            if (!(along > 0.0 && along < end)) continue;
            glm::dvec3 b(1.0 - u - v, u, v);
            double inside = std::min({b.x, b.y, b.z});
            if (inside < -Comparison::kShadowEdge) continue;
            double stops = alphaStops(t, b);
            bool sure = inside > Comparison::kShadowEdge && std::abs(stops) > Comparison::kAlphaSlack;
            if (inside >= 0.0 && stops >= 0.0) {
                hit = true;
                sureHit |= sure;
            } else if (!sure) {
                close = true;
            }
            if (sureHit) return false;
        }
        nearEdge |= hit || close;
        return !hit;
    }
};

LightSums sumsAt(const Scene& scene, const RenderSettings& settings, glm::dvec3 P, glm::dvec3 N, double ns,
                 ShadowTracer& shadows) {
    glm::dvec3 V = glm::normalize(glm::dvec3(scene.camera.eye) - P);
    return reference::lightSums(scene.lights, P, N, V, ns, term(settings.specular),
                                [&](const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& l, double d) {
                                    return shadows.visible(p, n, l, d);
                                });
}

}  // namespace

glm::dvec3 rayBarycentrics(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y,
                           uint32_t triangle) {
    CameraRays camera = cameraRays(scene.camera, settings.width, settings.height);
    glm::dvec3 origin, direction;
    pixelRay(camera, settings.width, settings.height, x, y, origin, direction);
    const uint32_t* idx = &scene.indices[3 * size_t(triangle)];
    glm::dvec3 p0 = position(scene, idx[0]), e1 = position(scene, idx[1]) - p0, e2 = position(scene, idx[2]) - p0;
    glm::dvec3 p = glm::cross(direction, e2);
    double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-300) return glm::dvec3(1.0 / 3.0);
    glm::dvec3 s = origin - p0;
    double u = glm::dot(s, p) / det, v = glm::dot(direction, glm::cross(s, e1)) / det;
    return {1.0 - u - v, u, v};
}

double pixelInsideTriangle(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y,
                           uint32_t triangle) {
    CameraRays camera = cameraRays(scene.camera, settings.width, settings.height);
    glm::dvec2 screen[3];
    for (int k = 0; k < 3; ++k) {
        glm::dvec4 clip = camera.viewProjection * glm::dvec4(position(scene, scene.indices[3 * size_t(triangle) + k]), 1.0);
        if (clip.w <= 0.0) return 0.0;  // behind the eye: clipped, not checked here
        screen[k] = {(clip.x / clip.w * 0.5 + 0.5) * settings.width, (clip.y / clip.w * 0.5 + 0.5) * settings.height};
    }
    glm::dvec2 p(x + 0.5, y + 0.5);
    double area = (screen[1].x - screen[0].x) * (screen[2].y - screen[0].y) -
                  (screen[1].y - screen[0].y) * (screen[2].x - screen[0].x);
    double inside = INFINITY;
    for (int k = 0; k < 3; ++k) {
        glm::dvec2 a = screen[k], b = screen[(k + 1) % 3];
        double edge = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
        double length = glm::length(b - a);
        if (length > 0.0) inside = std::min(inside, (area < 0.0 ? -edge : edge) / length);
    }
    return inside;
}

namespace {

// What a pixel's ray finds on its triangle: the barycentrics (clamped), the
// texture coordinates with their footprint, and the vertex colour.
struct SurfaceAt {
    glm::dvec3 b;
    Texcoords texcoords{};
    glm::dvec4 colour{0.0};
};

SurfaceAt surfaceAt(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y, uint32_t triangle) {
    const uint32_t* idx = &scene.indices[3 * size_t(triangle)];
    glm::dvec3 centre = rayBarycentrics(scene, settings, x, y, triangle);
    SurfaceAt s;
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

// As shaders/surface.glsl's seenFromBehind: the camera is on the side of
// the triangle's plane that its counter-clockwise normal points away from.
bool seenFromBehind(const Scene& scene, uint32_t triangle) {
    const uint32_t* idx = &scene.indices[3 * size_t(triangle)];
    glm::dvec3 p0 = position(scene, idx[0]);
    glm::dvec3 n = glm::cross(position(scene, idx[1]) - p0, position(scene, idx[2]) - p0);
    glm::dvec3 eye(scene.camera.eye);
    glm::dvec3 toEye = scene.camera.orthoHeight > 0.0f ? eye - glm::dvec3(scene.camera.target) : eye - p0;
    return glm::dot(n, toEye) < 0.0;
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

// By how much the alpha at the pixel passes its material's test (negative:
// it fails); +infinity for an opaque material. The G-buffer pass takes the
// footprint from the fragment's derivatives, this from ray differentials:
// the two agree closely, not exactly.
double alphaMargin(const Scene& scene, const MipChains& chains, const RenderSettings& settings, uint32_t x, uint32_t y,
                   uint32_t triangle) {
    const Material& m = scene.materials[scene.vertices[scene.indices[3 * size_t(triangle)]].material];
    if (m.alphaMode == AlphaMode::Opaque) return INFINITY;
    SurfaceAt s = surfaceAt(scene, settings, x, y, triangle);
    double alpha = m.alpha * s.colour.a * sampleSlot(chains, m.baseColorTexture, s.texcoords, true).a;
    if (m.alphaMode == AlphaMode::Mask) return alpha - m.alphaCutoff;
    return alpha - blendThreshold(x, y, triangle);
}

// `shadowEdge`, if given, is set when a shadow ray of the pixel passes near an occluder's edge (ShadowTracer).
glm::dvec3 referencePixel(const Scene& scene, const MipChains& chains, const RenderSettings& settings, uint32_t x,
                          uint32_t y, uint32_t triangleId, bool* shadowEdge = nullptr) {
    if (triangleId == 0) return glm::dvec3(scene.background);
    ShadowTracer shadows{scene, chains};
    uint32_t triangle = triangleId - 1;
    const uint32_t* idx = &scene.indices[3 * size_t(triangle)];
    const Material& m = scene.materials[scene.vertices[idx[0]].material];
    SurfaceAt surface = surfaceAt(scene, settings, x, y, triangle);
    const glm::dvec3& b = surface.b;
    const Texcoords& texcoords = surface.texcoords;
    glm::dvec3 colour(surface.colour);
    PixelMaterial pixel = pixelMaterial(chains, m, texcoords, colour, settings.shading == Shading::Phong);
    const PhongCoefficients& c = pixel.c;

    glm::dvec3 P(0.0), N(0.0);
    for (int k = 0; k < 3; ++k) {
        P += b[k] * position(scene, idx[k]);
        N += b[k] * normal(scene, idx[k]);
    }
    N = glm::normalize(N);
    if (settings.shading == Shading::Phong) {
        glm::dvec4 tangent(0.0);
        for (int k = 0; k < 3; ++k) tangent += b[k] * glm::dvec4(scene.vertices[idx[k]].tangent);
        N = mappedNormal(chains, m, texcoords, N, tangent);
    }
    glm::dvec3 p0 = position(scene, idx[0]), p1 = position(scene, idx[1]), p2 = position(scene, idx[2]);
    glm::dvec3 faceNormal = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    if (glm::dot(faceNormal, normal(scene, idx[0]) + normal(scene, idx[1]) + normal(scene, idx[2])) < 0.0)
        faceNormal = -faceNormal;
    // A double-sided face seen from behind: every normal flipped toward the viewer.
    double side = m.doubleSided && seenFromBehind(scene, triangle) ? -1.0 : 1.0;
    N *= side;
    faceNormal *= side;
    // Phong's shadow rays start on the smooth surface (shadows.glsl, liftToSmoothSurface).
    if (settings.shading == Shading::Phong)
        for (int k = 0; k < 3; ++k) {
            glm::dvec3 n = side * normal(scene, idx[k]);
            shadows.lift -= b[k] * std::min(0.0, glm::dot(P - position(scene, idx[k]), n)) * n;
        }
    if (settings.view == View::Normals) return (settings.shading == Shading::Flat ? faceNormal : N) * 0.5 + 0.5;
    if (settings.view == View::Positions)
        return (P - glm::dvec3(scene.bounds.min)) / glm::max(glm::dvec3(scene.bounds.max - scene.bounds.min), 1e-6);

    LightSums sums;
    if (settings.shading == Shading::Flat) {
        sums = sumsAt(scene, settings, (p0 + p1 + p2) / 3.0, faceNormal, c.ns, shadows);
    } else if (settings.shading == Shading::Gouraud) {
        for (int k = 0; k < 3; ++k) {
            LightSums vertex =
                sumsAt(scene, settings, position(scene, idx[k]), side * normal(scene, idx[k]), c.ns, shadows);
            sums.diffuse += b[k] * vertex.diffuse;
            sums.specular += b[k] * vertex.specular;
        }
    } else {
        sums = sumsAt(scene, settings, P, N, c.ns, shadows);
    }
    if (shadowEdge) *shadowEdge = shadows.nearEdge;
    // The debug views keep one term of the sum.
    switch (settings.view) {
        case View::Ambient: return c.ka * glm::dvec3(scene.ambient);
        case View::Diffuse: return c.kd * sums.diffuse;
        case View::Specular: return c.ks * sums.specular;
        default: return reference::intensity(c, pixel.emission, glm::dvec3(scene.ambient), sums);
    }
}

}  // namespace

glm::dvec3 referencePixel(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y,
                          uint32_t triangleId) {
    return referencePixel(scene, mipChains(scene), settings, x, y, triangleId);
}

double alphaMargin(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y, uint32_t triangle) {
    return alphaMargin(scene, mipChains(scene), settings, x, y, triangle);
}

Comparison compareWithReference(const Scene& scene, const RenderSettings& settings, const RenderResult& result) {
    MipChains chains = mipChains(scene);
    Comparison c;
    if (result.triangleIds.size() != size_t(result.width) * result.height) {
        c.maxError = std::numeric_limits<double>::infinity();  // fails every tolerance
        return c;
    }
    for (uint32_t y = 0; y < result.height; ++y)
        for (uint32_t x = 0; x < result.width; ++x) {
            size_t i = size_t(y) * result.width + x;
            uint32_t id = result.triangleIds[i];
            if (id != 0) {
                ++c.covered;
                uint32_t triangle = id - 1;
                const Material& m = scene.materials[scene.vertices[scene.indices[3 * size_t(triangle)]].material];
                bool culled = !m.doubleSided && seenFromBehind(scene, triangle);
                bool dropped = alphaMargin(scene, chains, settings, x, y, triangle) < -Comparison::kAlphaSlack;
                if (pixelInsideTriangle(scene, settings, x, y, triangle) < -0.01 || culled || dropped) ++c.badIds;
            }
            bool shadowEdge = false;
            glm::dvec3 ref = referencePixel(scene, chains, settings, x, y, id, &shadowEdge);
            glm::dvec3 gpu(result.rgba[4 * i], result.rgba[4 * i + 1], result.rgba[4 * i + 2]);
            auto errorOf = [&](int k) { return std::abs(gpu[k] - ref[k]) / std::max(1.0, std::abs(ref[k])); };
            if (shadowEdge && !(std::max({errorOf(0), errorOf(1), errorOf(2)}) <= Comparison::kPixelOff)) {
                ++c.shadowEdges;  // excused, and counted
                continue;
            }
            bool off = false;
            for (int k = 0; k < 3; ++k) {
                double error = errorOf(k);
                off |= !(error <= Comparison::kPixelOff);
                if (!(error <= c.maxError)) {  // also catches NaN
                    c.maxError = std::isnan(error) ? INFINITY : error;
                    c.worstX = x;
                    c.worstY = y;
                    c.worstGpu = gpu;
                    c.worstReference = ref;
                }
            }
            c.pixelsOff += off;
        }
    return c;
}

std::string Comparison::describe() const {
    std::ostringstream out;
    out << "max error " << maxError << " at (" << worstX << ", " << worstY << "): gpu (" << worstGpu.x << ", "
        << worstGpu.y << ", " << worstGpu.z << ") reference (" << worstReference.x << ", " << worstReference.y
        << ", " << worstReference.z << "); " << covered << " pixels covered, " << badIds << " with a doubtful id, "
        << pixelsOff << " off by more than " << kPixelOff << ", " << shadowEdges
        << " with a shadow ray near an occluder's edge";
    return out.str();
}

}  // namespace illum::test
