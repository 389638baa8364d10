#include "reference_rays.h"

#include <cmath>

#include "shadow_tracer.h"

namespace illum::reference {
namespace {

bool nonZero(const glm::dvec3& v) { return v != glm::dvec3(0.0); }

glm::dvec3 geometricNormal(const Scene& scene, uint32_t triangle) {
    const uint32_t* idx = cornersOf(scene, triangle);
    glm::dvec3 p0 = position(scene, idx[0]);
    return glm::normalize(glm::cross(position(scene, idx[1]) - p0, position(scene, idx[2]) - p0));
}

// As shaders/whitted.glsl's refractedDirection: false at total internal reflection.
bool refractedDirection(const glm::dvec3& d, const glm::dvec3& N, double ior, glm::dvec3& T) {
    double c = glm::dot(d, N);
    bool entering = c <= 0.0;
    double eta = entering ? 1.0 / ior : ior;
    glm::dvec3 n = entering ? N : -N;
    double cosIncidence = entering ? -c : c;
    double k = 1.0 - eta * eta * (1.0 - cosIncidence * cosIncidence);
    if (k < 0.0) return false;
    T = glm::normalize(eta * d + (eta * cosIncidence - std::sqrt(k)) * n);
    return true;
}

struct RayTree {
    const Scene& scene;
    const MipChains& chains;
    Specular specular;
    uint32_t depth;
    std::vector<TracedRay>& rays;
    bool keepTerms;
    bool nearEdge = false;

    // The ray from the hit of rays[parent] in unit direction `direction`, and its own rays.
    void cast(int parent, TracedRay::Kind kind, const glm::dvec3& direction, const glm::dvec3& weight) {
        const TracedRay& from = rays[size_t(parent)];
        glm::dvec3 Ng = geometricNormal(scene, from.triangle);
        TracedRay ray;
        ray.kind = kind;
        ray.depth = from.depth + 1;
        ray.parent = parent;
        ray.direction = direction;
        ray.weight = weight;
        ray.origin = from.local.P + (glm::dot(Ng, direction) >= 0.0 ? 1.0 : -1.0) * rayOffset(scene) * Ng;
        NearestHit hit = nearestHit(scene, ray.origin, direction, 2.0 * sceneDiagonal(scene));
        nearEdge |= hit.nearEdge;
        if (!hit.found) {
            ray.share = weight * environmentOrBackground(scene, direction);
            rays.push_back(std::move(ray));
            return;
        }
        ray.hit = true;
        ray.triangle = hit.triangle;
        ray.barycentrics = hit.barycentrics;
        const uint32_t* idx = cornersOf(scene, hit.triangle);
        ray.material = scene.vertices[idx[0]].material;
        glm::dvec3 P(0.0), N(0.0), colour(0.0);
        Texcoords texcoords{};  // no footprint: the textures' full resolution
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = scene.vertices[idx[k]];
            const double b = hit.barycentrics[k];
            P += b * position(scene, idx[k]);
            N += b * normal(scene, idx[k]);
            colour += b * glm::dvec3(v.colour);
            texcoords.at[0] += b * glm::dvec2(v.texcoord);
            texcoords.at[1] += b * glm::dvec2(v.texcoord1);
        }
        N = glm::normalize(N);  // never flipped toward the ray
        ray.coefficients = pixelMaterial(chains, scene.materials[ray.material], texcoords, colour, true,
                                          scene.environment != nullptr);
        ShadowTracer shadows{scene, chains};
        // As the pixel's: the shadow rays start from the smooth surface (shadows.glsl, liftToSmoothSurface).
        for (int k = 0; k < 3; ++k) {
            glm::dvec3 n = normal(scene, idx[k]);
            shadows.lift -= hit.barycentrics[k] * std::min(0.0, glm::dot(P - position(scene, idx[k]), n)) * n;
        }
        ray.local = evaluateModel(scene, specular, ray.coefficients, Evaluation::At::Pixel, P, N, -direction, shadows,
                                  keepTerms);
        nearEdge |= shadows.nearEdge;
        ray.share = weight * ray.local.intensity;
        rays.push_back(std::move(ray));
        castFrom(int(rays.size()) - 1);
    }

    // The reflected and refracted rays of rays[at]'s hit, where its depth allows.
    void castFrom(int at) {
        const TracedRay& hit = rays[size_t(at)];
        if (hit.depth >= depth) return;
        const PhongCoefficients c = hit.coefficients.c;
        const glm::dvec3 d = hit.direction, N = hit.local.N, weight = hit.weight;
        glm::dvec3 T;
        if (nonZero(c.kr)) cast(at, TracedRay::Kind::Reflected, glm::normalize(d - 2.0 * glm::dot(d, N) * N), weight * c.kr);
        if (nonZero(c.kt) && refractedDirection(d, N, c.ior, T)) cast(at, TracedRay::Kind::Refracted, T, weight * c.kt);
    }
};

}  // namespace

const char* rayKindName(TracedRay::Kind kind) {
    switch (kind) {
        case TracedRay::Kind::Primary: return "primary";
        case TracedRay::Kind::Reflected: return "reflected";
        case TracedRay::Kind::Refracted: return "refracted";
    }
    return "?";
}

void traceSecondaryRays(const Scene& scene, const MipChains& chains, Specular specular, uint32_t depth,
                        std::vector<TracedRay>& rays, bool keepTerms, bool& nearEdge) {
    RayTree tree{scene, chains, specular, depth, rays, keepTerms};
    tree.castFrom(0);
    nearEdge = tree.nearEdge;
}

}  // namespace illum::reference
