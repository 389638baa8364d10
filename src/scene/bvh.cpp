#include "bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace illum {
namespace {

constexpr int kBins = 16;
// SAH's cost of a node's test against a triangle's: two box tests and a
// stack step cost the compute path on lavapipe about three triangle tests
// (docs/benchmarks.md, "Rays": the traversal was fastest with 3).
constexpr float kNodeCost = 3.0f;
constexpr float kInfinity = std::numeric_limits<float>::infinity();
// A box's far distance grown by 2 gamma(3) (Ize, 2013), so that rounding in
// the slab test never culls a box whose triangle the watertight test hits.
constexpr float kFarScale = 1.0f + 2.0f * (3.0f * 0x1p-24f) / (1.0f - 3.0f * 0x1p-24f);

// The axis of v's largest component, the first of equals.
int largestAxis(const glm::vec3& v) { return v.x >= v.y && v.x >= v.z ? 0 : v.y >= v.z ? 1 : 2; }

struct Box {
    glm::vec3 lower{kInfinity}, upper{-kInfinity};

    void grow(const glm::vec3& p) {
        lower = glm::min(lower, p);
        upper = glm::max(upper, p);
    }
    void grow(const Box& b) {
        lower = glm::min(lower, b.lower);
        upper = glm::max(upper, b.upper);
    }
    // Half the surface area, which is all SAH compares; 0 for an empty box.
    float halfArea() const {
        glm::vec3 d = upper - lower;
        return d.x < 0.0f ? 0.0f : d.x * d.y + d.y * d.z + d.z * d.x;
    }
};

struct Builder {
    const std::vector<glm::vec3>& positions;
    const std::vector<uint32_t>& indices;
    std::vector<Box> boxes;             // per triangle
    std::vector<glm::vec3> centroids;   // per triangle, of its box
    std::vector<uint32_t> order;        // triangles, partitioned in place as the tree grows
    std::vector<BvhNode> nodes;
    uint32_t maxDepth;

    struct Range {
        uint32_t node, first, count, depth;
    };

    Builder(const std::vector<glm::vec3>& p, const std::vector<uint32_t>& i, uint32_t depth)
        : positions(p), indices(i), maxDepth(depth) {
        const size_t triangles = indices.size() / 3;
        boxes.resize(triangles);
        centroids.resize(triangles);
        for (size_t t = 0; t < triangles; ++t) {
            for (int k = 0; k < 3; ++k) boxes[t].grow(positions[indices[3 * t + k]]);
            centroids[t] = (boxes[t].lower + boxes[t].upper) * 0.5f;
        }
        order.resize(triangles);
        std::iota(order.begin(), order.end(), 0u);
    }

    // How many levels of halving by count take `count` triangles to leaves.
    static uint32_t levelsToLeaves(uint32_t count) {
        uint32_t levels = 0;
        for (; count > kBvhMaxLeafTriangles; count = (count + 1) / 2) ++levels;
        return levels;
    }

    // `r` as a leaf where it fits one, else halved by count at the median
    // centroid on the axis of their largest extent.
    std::array<uint32_t, 2> halvesAtMedian(const Range& r, const Box& centres) {
        if (r.count <= kBvhMaxLeafTriangles) return {0, 0};
        const int axis = largestAxis(centres.upper - centres.lower);
        const uint32_t half = (r.count + 1) / 2;
        std::nth_element(order.begin() + r.first, order.begin() + r.first + half, order.begin() + r.first + r.count,
                         [&](uint32_t a, uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
        return {half, r.count - half};
    }

    // Splits `r` where SAH says, or makes it a leaf; returns the two halves' sizes (0, 0 for a leaf).
    std::array<uint32_t, 2> split(const Range& r) {
        Box bounds, centres;
        for (uint32_t i = r.first; i < r.first + r.count; ++i) {
            bounds.grow(boxes[order[i]]);
            centres.grow(centroids[order[i]]);
        }
        BvhNode& node = nodes[r.node];
        node.lower = bounds.lower;
        node.upper = bounds.upper;
        if (r.count == 1) return {0, 0};
        // Near the depth limit, halves by count: below this depth that is
        // what still leaves every leaf within kBvhMaxLeafTriangles.
        if (r.depth + 1 + levelsToLeaves(r.count) > maxDepth) return halvesAtMedian(r, centres);

        // SAH over the bins of each axis: a split costs a node's test and each
        // side's triangles by its area; a leaf costs its triangles.
        const glm::vec3 extent = centres.upper - centres.lower;
        auto binOf = [&](uint32_t t, int axis) {
            const float scale = float(kBins) / extent[axis];
            return std::min(kBins - 1, int((centroids[t][axis] - centres.lower[axis]) * scale));
        };
        float best = kInfinity;
        int bestAxis = 0, bestSplit = 0;
        for (int axis = 0; axis < 3; ++axis) {
            if (!(extent[axis] > 0.0f)) continue;
            std::array<Box, kBins> binBoxes;
            std::array<uint32_t, kBins> binCounts{};
            for (uint32_t i = r.first; i < r.first + r.count; ++i) {
                int b = binOf(order[i], axis);
                binBoxes[size_t(b)].grow(boxes[order[i]]);
                ++binCounts[size_t(b)];
            }
            std::array<float, kBins> rightCost{};
            Box sweep;
            uint32_t count = 0;
            for (int b = kBins - 1; b > 0; --b) {
                sweep.grow(binBoxes[size_t(b)]);
                count += binCounts[size_t(b)];
                rightCost[size_t(b)] = sweep.halfArea() * float(count);
            }
            sweep = Box();
            count = 0;
            for (int b = 1; b < kBins; ++b) {
                sweep.grow(binBoxes[size_t(b - 1)]);
                count += binCounts[size_t(b - 1)];
                float cost = sweep.halfArea() * float(count) + rightCost[size_t(b)];
                if (count > 0 && count < r.count && cost < best) best = cost, bestAxis = axis, bestSplit = b;
            }
        }
        const float leafCost = bounds.halfArea() * float(r.count);
        if (r.count <= kBvhMaxLeafTriangles && (bestSplit == 0 || kNodeCost * bounds.halfArea() + best >= leafCost))
            return {0, 0};
        uint32_t leftCount = 0;
        if (bestSplit > 0) {
            auto middle = std::partition(order.begin() + r.first, order.begin() + r.first + r.count,
                                         [&](uint32_t t) { return binOf(t, bestAxis) < bestSplit; });
            leftCount = uint32_t(middle - (order.begin() + r.first));
        }
        if (leftCount == 0 || leftCount == r.count) leftCount = r.count / 2;  // every centroid in one place
        return {leftCount, r.count - leftCount};
    }

    Bvh build() {
        Bvh bvh;
        if (order.empty()) return bvh;
        nodes.reserve(2 * order.size());
        nodes.push_back({});
        std::vector<Range> todo{{0, 0, uint32_t(order.size()), 1}};
        while (!todo.empty()) {
            Range r = todo.back();
            todo.pop_back();
            std::array<uint32_t, 2> halves = split(r);
            if (halves[0] == 0) {
                nodes[r.node].offset = r.first;
                nodes[r.node].count = r.count;
                continue;
            }
            const uint32_t children = uint32_t(nodes.size());
            nodes[r.node].offset = children;
            nodes[r.node].count = 0;
            nodes.push_back({});
            nodes.push_back({});
            todo.push_back({children + 1, r.first + halves[0], halves[1], r.depth + 1});
            todo.push_back({children, r.first, halves[0], r.depth + 1});
        }
        bvh.nodes = std::move(nodes);
        bvh.triangles = std::move(order);
        return bvh;
    }
};

// The distance at which the ray enters `node`'s box within (tMin, tMax), or
// infinity where it misses it.
float entry(const BvhNode& node, const WatertightRay& ray, float tMin, float tMax) {
    const glm::vec3 t0 = (node.lower - ray.origin) * ray.inverseDirection;
    const glm::vec3 t1 = (node.upper - ray.origin) * ray.inverseDirection;
    const glm::vec3 nearest = glm::min(t0, t1), farthest = glm::max(t0, t1);
    const float near = std::max({tMin, nearest.x, nearest.y, nearest.z});
    const float far = std::min({tMax, farthest.x, farthest.y, farthest.z}) * kFarScale;
    return near <= far ? near : kInfinity;
}

// Depth first, the nearer child first; `onHit` returns true to stop there.
template <typename OnHit>
void traverse(const Bvh& bvh, const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
              const WatertightRay& ray, float tMin, float& tMax, OnHit onHit) {
    if (bvh.nodes.empty() || entry(bvh.nodes[0], ray, tMin, tMax) == kInfinity) return;
    std::array<uint32_t, kBvhMaxDepth> stack;
    size_t size = 0;
    uint32_t current = 0;
    for (;;) {
        const BvhNode& node = bvh.nodes[current];
        if (node.count > 0) {
            for (uint32_t i = node.offset; i < node.offset + node.count; ++i) {
                const uint32_t t = bvh.triangles[i];
                const glm::vec3& p0 = positions[indices[3 * t]];
                const glm::vec3& p1 = positions[indices[3 * t + 1]];
                const glm::vec3& p2 = positions[indices[3 * t + 2]];
                if (std::optional<RayHit> hit = intersectTriangle(ray, p0, p1, p2, tMin, tMax)) {
                    hit->triangle = t;
                    tMax = hit->t;
                    if (onHit(*hit)) return;
                }
            }
        } else {
            uint32_t first = node.offset, second = node.offset + 1;
            float a = entry(bvh.nodes[first], ray, tMin, tMax), b = entry(bvh.nodes[second], ray, tMin, tMax);
            if (b < a) std::swap(a, b), std::swap(first, second);
            if (a != kInfinity) {
                if (b != kInfinity) stack[size++] = second;
                current = first;
                continue;
            }
        }
        if (size == 0) return;
        current = stack[--size];
    }
}

}  // namespace

Bvh buildBvh(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices, uint32_t maxDepth) {
    return Builder(positions, indices, std::min(maxDepth, kBvhMaxDepth)).build();
}

WatertightRay::WatertightRay(const glm::vec3& o, const glm::vec3& d) : origin(o), direction(d) {
    kz = largestAxis(glm::abs(d));
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (d[kz] < 0.0f) std::swap(kx, ky);  // keeps the triangles' winding
    sx = d[kx] / d[kz];
    sy = d[ky] / d[kz];
    sz = 1.0f / d[kz];
    // A zero component's slab is then crossed at +-1e30 times the distance,
    // never at 0 x infinity.
    for (int k = 0; k < 3; ++k)
        inverseDirection[k] = 1.0f / (std::abs(d[k]) > 1e-30f ? d[k] : std::copysign(1e-30f, d[k]));
}

std::optional<RayHit> intersectTriangle(const WatertightRay& ray, const glm::vec3& p0, const glm::vec3& p1,
                                        const glm::vec3& p2, float tMin, float tMax) {
    const glm::vec3 a = p0 - ray.origin, b = p1 - ray.origin, c = p2 - ray.origin;
    // The corners sheared and scaled so that the ray is the +z axis.
    const float ax = a[ray.kx] - ray.sx * a[ray.kz], ay = a[ray.ky] - ray.sy * a[ray.kz];
    const float bx = b[ray.kx] - ray.sx * b[ray.kz], by = b[ray.ky] - ray.sy * b[ray.kz];
    const float cx = c[ray.kx] - ray.sx * c[ray.kz], cy = c[ray.ky] - ray.sy * c[ray.kz];
    // Scaled barycentrics: twice the signed areas of the triangle's edges with the origin.
    float u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
    if (u == 0.0f || v == 0.0f || w == 0.0f) {  // on an edge in float: decided in double, as the paper does
        u = float(double(cx) * double(by) - double(cy) * double(bx));
        v = float(double(ax) * double(cy) - double(ay) * double(cx));
        w = float(double(bx) * double(ay) - double(by) * double(ax));
    }
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return std::nullopt;
    const float det = u + v + w;
    if (det == 0.0f) return std::nullopt;
    const float az = ray.sz * a[ray.kz], bz = ray.sz * b[ray.kz], cz = ray.sz * c[ray.kz];
    const float t = (u * az + v * bz + w * cz) / det;
    if (!(t > tMin && t < tMax)) return std::nullopt;
    RayHit hit;
    hit.t = t;
    hit.barycentrics = glm::vec2(v / det, w / det);
    return hit;
}

std::optional<RayHit> closestHit(const Bvh& bvh, const std::vector<glm::vec3>& positions,
                                 const std::vector<uint32_t>& indices, const glm::vec3& origin,
                                 const glm::vec3& direction, float tMin, float tMax) {
    std::optional<RayHit> nearest;
    traverse(bvh, positions, indices, WatertightRay(origin, direction), tMin, tMax, [&](const RayHit& hit) {
        nearest = hit;
        return false;
    });
    return nearest;
}

bool anyHit(const Bvh& bvh, const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
            const glm::vec3& origin, const glm::vec3& direction, float tMin, float tMax) {
    bool found = false;
    traverse(bvh, positions, indices, WatertightRay(origin, direction), tMin, tMax, [&](const RayHit&) {
        return found = true;
    });
    return found;
}

}  // namespace illum
