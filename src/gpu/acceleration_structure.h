// The scene's world-space triangles as one bottom-level acceleration
// structure and one top-level instance of it: what the shadow rays trace
// (shaders/shadows.glsl). Built on the device once per scene upload.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

#include "gpu_resources.h"
#include "vk_handle.h"

namespace illum {

class VulkanContext;

// The usage the vertex and index buffers need to be built from.
inline constexpr VkBufferUsageFlags kAccelerationStructureInput =
    VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_BUILD_INPUT_READ_ONLY_BIT_KHR | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;

class SceneAccelerationStructure {
public:
    SceneAccelerationStructure() = default;
    // Builds both levels and waits for them. `vertices` holds gpu::Vertex
    // (positions first), `indices` the triangle list; both were made with
    // kAccelerationStructureInput. `opaque`: no triangle's alpha can let a
    // ray through, so the triangles are marked opaque and rays never stop to
    // ask (shadows.glsl).
    SceneAccelerationStructure(const VulkanContext& context, const Buffer& vertices, uint32_t vertexCount,
                               const Buffer& indices, uint32_t triangleCount, bool opaque);

    VkAccelerationStructureKHR topLevel() const { return top_; }

private:
    Buffer bottomStorage_, topStorage_, instances_;
    OwnedAccelerationStructure bottom_, top_;
};

}  // namespace illum
