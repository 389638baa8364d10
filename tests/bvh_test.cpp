// The BVH that rays traverse (src/scene/bvh.h), on the CPU: every triangle
// in exactly one leaf, every box around what it holds, closest hits equal to
// a brute-force loop over every triangle, and the watertight test: a ray at
// a closed mesh's shared edges and vertices never passes through.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>

#include "builtin_scenes.h"
#include "bvh.h"
#include "scene_loader.h"

namespace illum {
namespace {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
    size_t triangles() const { return indices.size() / 3; }
};

Mesh meshOf(const Scene& scene) {
    Mesh mesh;
    for (const Vertex& v : scene.vertices) mesh.positions.push_back(v.position);
    mesh.indices = scene.indices;
    return mesh;
}

bool inside(const glm::vec3& p, const BvhNode& box) {
    return glm::all(glm::greaterThanEqual(p, box.lower)) && glm::all(glm::lessThanEqual(p, box.upper));
}

// Every node reached once from the root, no deeper than kBvhMaxDepth, each
// child's box inside its parent's, each leaf's corners inside its box, every
// leaf of at most kBvhMaxLeafTriangles, and every triangle in exactly one
// leaf. `deepest` gets the deepest leaf's depth (the root's is 1).
void expectWellFormed(const Bvh& bvh, const Mesh& mesh, uint32_t* deepest = nullptr) {
    ASSERT_EQ(bvh.triangles.size(), mesh.triangles());
    if (mesh.triangles() == 0) {
        EXPECT_TRUE(bvh.nodes.empty());
        return;
    }
    std::vector<int> nodeVisits(bvh.nodes.size(), 0), triangleVisits(mesh.triangles(), 0);
    std::vector<std::pair<uint32_t, uint32_t>> todo{{0, 1}};  // node, depth
    while (!todo.empty()) {
        auto [index, depth] = todo.back();
        todo.pop_back();
        ASSERT_LT(index, bvh.nodes.size());
        ASSERT_LE(depth, kBvhMaxDepth);
        ++nodeVisits[index];
        const BvhNode& node = bvh.nodes[index];
        if (node.count == 0) {
            for (uint32_t child : {node.offset, node.offset + 1}) {
                ASSERT_LT(child, bvh.nodes.size());
                EXPECT_TRUE(inside(bvh.nodes[child].lower, node) && inside(bvh.nodes[child].upper, node))
                    << "node " << child << " pokes out of its parent " << index;
                todo.push_back({child, depth + 1});
            }
            continue;
        }
        ASSERT_LE(size_t(node.offset) + node.count, bvh.triangles.size());
        ASSERT_LE(node.count, kBvhMaxLeafTriangles) << "leaf " << index;
        if (deepest) *deepest = std::max(*deepest, depth);
        for (uint32_t i = node.offset; i < node.offset + node.count; ++i) {
            uint32_t t = bvh.triangles[i];
            ASSERT_LT(t, mesh.triangles());
            ++triangleVisits[t];
            for (int k = 0; k < 3; ++k)
                EXPECT_TRUE(inside(mesh.positions[mesh.indices[3 * t + k]], node))
                    << "triangle " << t << " pokes out of its leaf " << index;
        }
    }
    for (size_t i = 0; i < nodeVisits.size(); ++i) ASSERT_EQ(nodeVisits[i], 1) << "node " << i;
    for (size_t t = 0; t < triangleVisits.size(); ++t) ASSERT_EQ(triangleVisits[t], 1) << "triangle " << t;
}

std::optional<RayHit> bruteForce(const Mesh& mesh, const glm::vec3& origin, const glm::vec3& direction, float tMax) {
    WatertightRay ray(origin, direction);
    std::optional<RayHit> nearest;
    for (uint32_t t = 0; t < mesh.triangles(); ++t) {
        const uint32_t* c = &mesh.indices[3 * size_t(t)];
        if (auto hit = intersectTriangle(ray, mesh.positions[c[0]], mesh.positions[c[1]], mesh.positions[c[2]], 0.0f,
                                         nearest ? nearest->t : tMax)) {
            hit->triangle = t;
            nearest = hit;
        }
    }
    return nearest;
}

// `count` rays from random points in and around the mesh's bounds, in random
// directions: the BVH's closest hit is the brute-force loop's (the same
// distance; the same triangle, or one the ray meets at that distance too),
// and anyHit agrees, up to and short of that distance.
void expectBruteForceHits(const Mesh& mesh, int count, uint32_t seed) {
    const Bvh bvh = buildBvh(mesh.positions, mesh.indices);
    glm::vec3 lower(INFINITY), upper(-INFINITY);
    for (const glm::vec3& p : mesh.positions) lower = glm::min(lower, p), upper = glm::max(upper, p);
    const glm::vec3 margin = (upper - lower) * 0.1f;
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> normal;
    int hits = 0;
    for (int r = 0; r < count; ++r) {
        glm::vec3 origin = lower - margin + (upper - lower + 2.0f * margin) * glm::vec3(unit(random), unit(random), unit(random));
        glm::vec3 direction = glm::normalize(glm::vec3(normal(random), normal(random), normal(random)));
        std::optional<RayHit> expected = bruteForce(mesh, origin, direction, INFINITY);
        std::optional<RayHit> found = closestHit(bvh, mesh.positions, mesh.indices, origin, direction, 0.0f, INFINITY);
        ASSERT_EQ(found.has_value(), expected.has_value()) << "ray " << r;
        EXPECT_EQ(anyHit(bvh, mesh.positions, mesh.indices, origin, direction, 0.0f, INFINITY), expected.has_value());
        if (!expected) continue;
        ++hits;
        ASSERT_EQ(found->t, expected->t) << "ray " << r;
        if (found->triangle != expected->triangle) {
            const uint32_t* c = &mesh.indices[3 * size_t(found->triangle)];
            auto same = intersectTriangle(WatertightRay(origin, direction), mesh.positions[c[0]], mesh.positions[c[1]],
                                          mesh.positions[c[2]], 0.0f, INFINITY);
            ASSERT_TRUE(same && same->t == expected->t) << "ray " << r << " found triangle " << found->triangle;
        } else {
            EXPECT_EQ(found->barycentrics, expected->barycentrics);
        }
        EXPECT_FALSE(anyHit(bvh, mesh.positions, mesh.indices, origin, direction, 0.0f, expected->t))
            << "ray " << r << ": a hit short of the nearest";
    }
    EXPECT_GT(hits, count / 10) << "too few rays met the mesh to test anything";
}

TEST(Bvh, EveryTriangleIsInOneLeafAndEveryBoxHoldsWhatItHolds) {
    for (const char* name : {"builtin:default", "builtin:shapes", "builtin:city?blocks=4&detail=8"}) {
        SCOPED_TRACE(name);
        Mesh mesh = meshOf(loadScene(name));
        expectWellFormed(buildBvh(mesh.positions, mesh.indices), mesh);
    }
}

TEST(Bvh, LeavesStayWithinTheirCountWhereSahWouldPassTheDepthLimit) {
    // 100 triangles nested in one another at a shared corner, each 1.5 times
    // the one before: SAH splits off the largest few at each level.
    Mesh nested;
    for (uint32_t i = 0; i < 100; ++i) {
        const float size = std::pow(1.5f, float(i));
        const uint32_t first = uint32_t(nested.positions.size());
        nested.positions.insert(nested.positions.end(), {{0, 0, 0}, {size, 0, 0}, {0, size, 0}});
        nested.indices.insert(nested.indices.end(), {first, first + 1, first + 2});
    }
    uint32_t unlimited = 0, limited = 0;
    expectWellFormed(buildBvh(nested.positions, nested.indices), nested, &unlimited);
    // 100 triangles in leaves of at most 7 need 5 levels; SAH alone goes deeper.
    const uint32_t limit = 6;
    ASSERT_GT(unlimited, limit) << "SAH no longer goes past the limit on this mesh, so this tests nothing";
    expectWellFormed(buildBvh(nested.positions, nested.indices, limit), nested, &limited);
    EXPECT_LE(limited, limit);
}

TEST(Bvh, ClosestHitsEqualABruteForceLoopOverEveryTriangle) {
    expectBruteForceHits(meshOf(loadScene("builtin:city?blocks=3&detail=8")), 10000, 1);
}

TEST(Bvh, ClosestHitsEqualABruteForceLoopOnASharedModel) {
    const std::string model = ILLUM_SHARED_DIR "/gltf/Duck/glTF/Duck.gltf";
    if (!std::filesystem::exists(model)) GTEST_SKIP() << model << " is not there: skipped";
    Mesh mesh = meshOf(loadScene(model));
    expectWellFormed(buildBvh(mesh.positions, mesh.indices), mesh);
    expectBruteForceHits(mesh, 10000, 2);
}

// An octahedron subdivided `levels` times onto the unit sphere, every vertex
// shared by the triangles around it: a closed mesh.
Mesh closedSphere(int levels, const glm::mat4& placed) {
    Mesh mesh;
    mesh.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    mesh.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> middles;
        auto middle = [&](uint32_t a, uint32_t b) {
            auto key = std::minmax(a, b);
            auto [it, added] = middles.try_emplace(key, uint32_t(mesh.positions.size()));
            if (added) mesh.positions.push_back(glm::normalize(mesh.positions[a] + mesh.positions[b]));
            return it->second;
        };
        std::vector<uint32_t> finer;
        for (size_t t = 0; t < mesh.indices.size(); t += 3) {
            uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
            uint32_t ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
            finer.insert(finer.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
        }
        mesh.indices = std::move(finer);
    }
    for (glm::vec3& p : mesh.positions) p = glm::vec3(placed * glm::vec4(p, 1.0f));
    return mesh;
}

TEST(Bvh, RaysAtTheSharedEdgesAndVerticesOfAClosedMeshNeverPassThrough) {
    // Placed off the axes, so that its coordinates are not round numbers.
    glm::mat4 placed = glm::translate(glm::mat4(1.0f), glm::vec3(0.37f, -1.21f, 2.05f)) *
                       glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, 3.0f))) *
                       glm::scale(glm::mat4(1.0f), glm::vec3(3.3f));
    Mesh mesh = closedSphere(3, placed);
    const Bvh bvh = buildBvh(mesh.positions, mesh.indices);
    std::vector<glm::vec3> targets = mesh.positions;  // every vertex
    for (size_t t = 0; t < mesh.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k)  // and every edge, at its middle
            targets.push_back((mesh.positions[mesh.indices[t + k]] + mesh.positions[mesh.indices[t + (k + 1) % 3]]) * 0.5f);
    const glm::vec3 centre(placed * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    int through = 0;
    for (const glm::vec3& inner : {centre, glm::vec3(placed * glm::vec4(0.2f, -0.3f, 0.1f, 1.0f))}) {
        for (const glm::vec3& target : targets) {
            // From inside, the ray must leave through the surface; from outside,
            // on the same line (so that it crosses the surface at the target,
            // not grazes it), it must meet it.
            const glm::vec3 outside = inner + (target - inner) * 3.0f;
            through += !anyHit(bvh, mesh.positions, mesh.indices, inner, target - inner, 0.0f, INFINITY);
            through += !closestHit(bvh, mesh.positions, mesh.indices, outside, inner - outside, 0.0f, INFINITY);
        }
    }
    EXPECT_EQ(through, 0) << "of " << 4 * targets.size() << " rays at shared edges and vertices";
}

TEST(Bvh, NoTriangleAndOneTriangle) {
    Mesh empty;
    Bvh none = buildBvh(empty.positions, empty.indices);
    expectWellFormed(none, empty);
    EXPECT_FALSE(closestHit(none, empty.positions, empty.indices, glm::vec3(0.0f), glm::vec3(0, 0, 1), 0.0f, INFINITY));
    EXPECT_FALSE(anyHit(none, empty.positions, empty.indices, glm::vec3(0.0f), glm::vec3(0, 0, 1), 0.0f, INFINITY));

    Mesh one{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}};
    Bvh single = buildBvh(one.positions, one.indices);
    expectWellFormed(single, one);
    ASSERT_EQ(single.nodes.size(), 1u);
    // Straight down onto (0.25, 0.5) from 2 above: t = 2, and corners 1 and 2 weigh 0.25 and 0.5.
    std::optional<RayHit> hit = closestHit(single, one.positions, one.indices, glm::vec3(0.25f, 0.5f, 2.0f),
                                           glm::vec3(0, 0, -1), 0.0f, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->t, 2.0f);
    EXPECT_EQ(hit->barycentrics, glm::vec2(0.25f, 0.5f));
    // From below too (both sides face), and not beyond tMax or at a point outside.
    EXPECT_TRUE(anyHit(single, one.positions, one.indices, glm::vec3(0.25f, 0.5f, -1.0f), glm::vec3(0, 0, 1), 0.0f, 2.0f));
    EXPECT_FALSE(anyHit(single, one.positions, one.indices, glm::vec3(0.25f, 0.5f, 2.0f), glm::vec3(0, 0, -1), 0.0f, 1.5f));
    EXPECT_FALSE(anyHit(single, one.positions, one.indices, glm::vec3(0.75f, 0.5f, 2.0f), glm::vec3(0, 0, -1), 0.0f, INFINITY));
}

TEST(Bvh, AMillionTrianglesBuildWithinTheDepthAndHitAsABruteForceLoopDoes) {
    // A 512 x 1024 grid of quads, 2^20 triangles, over a bumpy height field.
    Mesh grid;
    const uint32_t across = 513, down = 1025;
    for (uint32_t y = 0; y < down; ++y)
        for (uint32_t x = 0; x < across; ++x)
            grid.positions.push_back({float(x), float(y), std::sin(0.1f * float(x)) * std::cos(0.07f * float(y)) * 4.0f});
    for (uint32_t y = 0; y + 1 < down; ++y)
        for (uint32_t x = 0; x + 1 < across; ++x) {
            uint32_t a = y * across + x, b = a + 1, c = a + across, d = c + 1;
            grid.indices.insert(grid.indices.end(), {a, b, d, a, d, c});
        }
    ASSERT_EQ(grid.triangles(), size_t(1) << 20);
    expectWellFormed(buildBvh(grid.positions, grid.indices), grid);
    expectBruteForceHits(grid, 40, 3);
}

}  // namespace
}  // namespace illum
