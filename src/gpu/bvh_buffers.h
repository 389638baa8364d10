// The scene's BVH on the device, for shadow rays traversed in compute
// (shaders/bvh.glsl): the nodes as they are, and the leaves' triangles with
// their corners written out in leaf order, so that a leaf's test reads its
// triangles one after the other, with no index list between.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <utility>
#include <vector>

#include "gpu_resources.h"
#include "vk_handle.h"

namespace illum {

class VulkanContext;
struct DescriptorContents;

class BvhBuffers {
public:
    // One node that no ray enters, and one triangle: every descriptor
    // binding needs a buffer, also where the rays are ray queries.
    explicit BvhBuffers(const VulkanContext& context);
    // Builds the BVH of `indices` (a triangle list into `positions`) and
    // uploads it. Throws Error when a texel buffer would be over the device's limit.
    BvhBuffers(const VulkanContext& context, const std::vector<glm::vec3>& positions,
               const std::vector<uint32_t>& indices);

    // The views go before the buffers they view.
    BvhBuffers(BvhBuffers&&) = delete;
    BvhBuffers& operator=(BvhBuffers&& other) noexcept {
        nodeTexels_ = std::move(other.nodeTexels_);
        triangleTexels_ = std::move(other.triangleTexels_);
        nodes_ = std::move(other.nodes_);
        triangles_ = std::move(other.triangles_);
        return *this;
    }

    void describe(DescriptorContents& contents) const;

private:
    void upload(const VulkanContext& context, const std::vector<glm::vec4>& nodes,
                const std::vector<glm::vec4>& triangles);

    Buffer nodes_, triangles_;
    OwnedBufferView nodeTexels_, triangleTexels_;  // destroyed before the buffers
};

}  // namespace illum
