// The CPU reference's rays, in double precision over every triangle in a
// plain loop: the shadow rays of shaders/shadows.glsl, and the nearest hit
// that Whitted's rays take (shaders/whitted.glsl). Each notes where float
// and double may decide differently, for the tests to excuse.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

#include "reference_textures.h"
#include "scene.h"

namespace illum::reference {

// Where float and double may decide differently: a ray this close
// (barycentric) to a triangle's edge, an alpha this close to its test.
inline constexpr double kEdgeMargin = 1e-4;
inline constexpr double kAlphaMargin = 0.02;

inline glm::dvec3 position(const Scene& scene, uint32_t index) { return glm::dvec3(scene.vertices[index].position); }
inline glm::dvec3 normal(const Scene& scene, uint32_t index) { return glm::dvec3(scene.vertices[index].normal); }
inline const uint32_t* cornersOf(const Scene& scene, uint32_t triangle) { return &scene.indices[3 * size_t(triangle)]; }
inline const Material& materialOf(const Scene& scene, uint32_t triangle) {
    return scene.materials[scene.vertices[cornersOf(scene, triangle)[0]].material];
}

// The length of the scene's bounding-box diagonal: twice it is the longest
// ray (a directional light's shadow ray, Whitted's rays).
double sceneDiagonal(const Scene& scene);
// The offset both kinds of ray start off their surface by: ILLUM_SHADOW_RAY_OFFSET
// of that diagonal (docs/design.md, "Shadows").
double rayOffset(const Scene& scene);

// Shadow rays in double precision, from the origin shaders/shadows.glsl
// uses, over every triangle in a plain loop. `nearEdge` is set when a ray
// that nothing surely stops passes within kEdgeMargin (barycentric) of an
// occluder's edge, or within kAlphaMargin of an alpha test's threshold:
// there float and double may decide differently.
struct ShadowTracer {
    const Scene& scene;
    const MipChains& chains;
    bool nearEdge = false;
    glm::dvec3 lift{0.0};  // added to each origin, as shaders/shadows.glsl's shadowLift

    // By how much triangle t's material stops the ray at barycentrics b (its
    // alpha at the texture's full resolution, less the threshold); negative: it lets the ray through.
    double alphaStops(uint32_t t, const glm::dvec3& b) const;
    // Whether the light in unit direction L at distance d (< 0: directional)
    // is visible from P, the ray starting off the surface along N.
    bool visible(const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& L, double d);
};

// Where a ray (origin, unit direction) first meets a triangle with t in
// (0, tMax), from either side: the triangle, t and the barycentrics.
struct NearestHit {
    bool found = false;
    uint32_t triangle = 0;
    double t = 0.0;
    glm::dvec3 barycentrics{0.0};
    // Float may find another: the hit is within kEdgeMargin (barycentric) of
    // its triangle's edge, or another triangle's plane is met within that
    // margin of its edge at a t as near.
    bool nearEdge = false;
};
NearestHit nearestHit(const Scene& scene, const glm::dvec3& origin, const glm::dvec3& direction, double tMax);

}  // namespace illum::reference
