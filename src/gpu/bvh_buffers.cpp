#include "bvh_buffers.h"

#include <algorithm>
#include <cstring>

#include "bvh.h"
#include "errors.h"
#include "render_pipelines.h"
#include "shared_types.h"

namespace illum {
namespace {

static_assert(ILLUM_BVH_MAX_DEPTH == kBvhMaxDepth, "the shaders' traversal stack is the builder's depth");
static_assert(kBvhMaxLeafTriangles < (1u << ILLUM_BVH_COUNT_BITS), "a leaf's count fits a stack entry's low bits");

constexpr VkBufferUsageFlags kTexels = VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;

glm::vec4 withBits(const glm::vec3& xyz, uint32_t bits) {
    float w;
    std::memcpy(&w, &bits, sizeof(w));
    return glm::vec4(xyz, w);
}

// A root whose lower corner is above its upper: the slab test finds no
// entry, so every traversal stops there. And one triangle, never read.
const std::vector<glm::vec4> kNoNodes = {withBits(glm::vec3(1.0f), 0), withBits(glm::vec3(-1.0f), 0)};
const std::vector<glm::vec4> kNoTriangles(3, glm::vec4(0.0f));

}  // namespace

BvhBuffers::BvhBuffers(const VulkanContext& context) { upload(context, kNoNodes, kNoTriangles); }

BvhBuffers::BvhBuffers(const VulkanContext& context, const std::vector<glm::vec3>& positions,
                       const std::vector<uint32_t>& indices) {
    const Bvh bvh = buildBvh(positions, indices);
    if (bvh.nodes.empty()) {
        upload(context, kNoNodes, kNoTriangles);
        return;
    }
    checkTexelCount(context, 2 * uint64_t(bvh.nodes.size()), "the BVH's nodes");
    checkTexelCount(context, 3 * uint64_t(bvh.triangles.size()), "the BVH's triangles");
    // A stack entry keeps an offset (a node's, or a leaf's first triangle) above the count's bits.
    if (std::max(bvh.nodes.size(), bvh.triangles.size()) >= (size_t(1) << (32 - ILLUM_BVH_COUNT_BITS)))
        throw Error("the BVH's " + std::to_string(bvh.nodes.size()) + " nodes and " +
                    std::to_string(bvh.triangles.size()) + " leaf triangles are over the traversal's limit of " +
                    std::to_string(size_t(1) << (32 - ILLUM_BVH_COUNT_BITS)) + " each");
    std::vector<glm::vec4> nodes(2 * bvh.nodes.size());
    static_assert(sizeof(BvhNode) == 2 * sizeof(glm::vec4));
    std::memcpy(nodes.data(), bvh.nodes.data(), bvh.nodes.size() * sizeof(BvhNode));
    std::vector<glm::vec4> triangles;
    triangles.reserve(3 * bvh.triangles.size());
    for (uint32_t t : bvh.triangles) {
        triangles.push_back(withBits(positions[indices[3 * t]], t));
        triangles.push_back(glm::vec4(positions[indices[3 * t + 1]], 0.0f));
        triangles.push_back(glm::vec4(positions[indices[3 * t + 2]], 0.0f));
    }
    upload(context, nodes, triangles);
}

void BvhBuffers::upload(const VulkanContext& context, const std::vector<glm::vec4>& nodes,
                        const std::vector<glm::vec4>& triangles) {
    nodes_ = uploadBuffer(context, nodes, kTexels);
    triangles_ = uploadBuffer(context, triangles, kTexels);
    nodeTexels_ = texelView(context, nodes_, VK_FORMAT_R32G32B32A32_SFLOAT);
    triangleTexels_ = texelView(context, triangles_, VK_FORMAT_R32G32B32A32_SFLOAT);
}

void BvhBuffers::describe(DescriptorContents& contents) const {
    contents.texels(ILLUM_BINDING_BVH_NODES, nodeTexels_);
    contents.texels(ILLUM_BINDING_BVH_TRIANGLES, triangleTexels_);
}

}  // namespace illum
