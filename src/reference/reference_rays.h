// Whitted's ray tree at one pixel, in double precision: shaders/whitted.glsl's
// tree, ray by ray, with each hit's local model (docs/design.md, "Whitted
// ray tracing"). explainPixel starts it from the pixel's own hit; `illum
// explain --shading whitted` prints it.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "reference_evaluation.h"
#include "reference_textures.h"
#include "render_settings.h"
#include "scene.h"

namespace illum::reference {

struct TracedRay {
    enum class Kind { Primary, Reflected, Refracted };
    Kind kind = Kind::Primary;
    uint32_t depth = 0;          // of its hit: the pixel's own is 0
    int parent = -1;             // the ray whose hit cast it (an index into the tree); -1: the primary
    glm::dvec3 origin{0.0}, direction{0.0};  // direction unit
    glm::dvec3 weight{1.0};      // the product of the k_r and k_t above it
    bool hit = false;            // false: it met nothing, and brings the background
    uint32_t triangle = 0;
    glm::dvec3 barycentrics{0.0};
    uint32_t material = 0;       // into Scene::materials
    PixelMaterial coefficients;  // at the hit (textures at their full resolution)
    Evaluation local;            // the local model there: P, N (never flipped), V = -direction, the lights
    glm::dvec3 share{0.0};       // weight x (the local model's sum, or the background): its part of the pixel
};

const char* rayKindName(TracedRay::Kind kind);

// Traces, depth first, the rays that the hit of rays.front() (the pixel's
// own, filled in) casts and the rays of their hits in turn, to `depth`,
// appending each. `nearEdge` is set where a ray's hit is within the margins
// (NearestHit::nearEdge) or a shadow ray's is (ShadowTracer::nearEdge).
void traceSecondaryRays(const Scene& scene, const MipChains& chains, Specular specular, uint32_t depth,
                        std::vector<TracedRay>& rays, bool keepTerms, bool& nearEdge);

}  // namespace illum::reference
