// A bounding-volume hierarchy over a scene's triangles, for rays: built once
// on the CPU, in world space, by binned SAH (the surface area heuristic over
// 16 bins of the triangles' centroids along each axis, the cheapest split
// taken). Rays are
// tested against triangles with the watertight test of Woop, Benthin and
// Wald (2013, "Watertight Ray/Triangle Intersection"), so that no ray passes
// between two triangles that share an edge.
//
// The layout is the one a shader can read as it is: 32-byte nodes, each two
// children next to each other, and the leaves' triangles in one list.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace illum {

struct BvhNode {
    glm::vec3 lower{0.0f};
    uint32_t offset = 0;  // an inner node's first child (the second follows), a leaf's first entry in Bvh::triangles
    glm::vec3 upper{0.0f};
    uint32_t count = 0;   // 0: an inner node; else how many triangles the leaf holds
};
static_assert(sizeof(BvhNode) == 32);

struct Bvh {
    std::vector<BvhNode> nodes;       // nodes[0] is the root; none for a scene without triangles
    std::vector<uint32_t> triangles;  // triangle indices (into the index list, / 3), leaf by leaf
};

// Deep enough for any tree the builder makes: it never goes past this depth,
// so a traversal's stack of this many entries never overflows.
inline constexpr uint32_t kBvhMaxDepth = 48;
// Leaves hold at most this many triangles (7, with SAH weighing a node's test
// as three triangles', was the fastest on lavapipe; docs/benchmarks.md, "Rays").
inline constexpr uint32_t kBvhMaxLeafTriangles = 7;

// `indices` a triangle list into `positions`. `maxDepth`, at most
// kBvhMaxDepth, is there for the tests, to reach the limit on a small mesh.
Bvh buildBvh(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
             uint32_t maxDepth = kBvhMaxDepth);

// A ray set up for the watertight test: its axes permuted so that z is its
// largest component, and the shear that takes it to +z. `direction` is not
// zero, and need not be of unit length.
struct WatertightRay {
    WatertightRay(const glm::vec3& origin, const glm::vec3& direction);

    glm::vec3 origin, direction, inverseDirection;
    int kx, ky, kz;
    float sx, sy, sz;
};

// Where a ray meets a triangle: its distance along the direction (in units
// of the direction's length) and the barycentrics of corners 1 and 2.
struct RayHit {
    uint32_t triangle = 0;
    float t = 0.0f;
    glm::vec2 barycentrics{0.0f};
};

// The watertight test of one triangle, either side facing; a hit with t in (tMin, tMax).
std::optional<RayHit> intersectTriangle(const WatertightRay& ray, const glm::vec3& p0, const glm::vec3& p1,
                                        const glm::vec3& p2, float tMin, float tMax);

// The nearest triangle the ray meets with t in (tMin, tMax), if any.
std::optional<RayHit> closestHit(const Bvh& bvh, const std::vector<glm::vec3>& positions,
                                 const std::vector<uint32_t>& indices, const glm::vec3& origin,
                                 const glm::vec3& direction, float tMin, float tMax);

// Whether any triangle meets the ray with t in (tMin, tMax): a shadow ray's
// question, answered at the first hit found.
bool anyHit(const Bvh& bvh, const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
            const glm::vec3& origin, const glm::vec3& direction, float tMin, float tMax);

}  // namespace illum
