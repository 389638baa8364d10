// The scene's geometry, materials and textures on the device, in the
// layouts the shaders read (shaders/shared_types.h, gpu_types.h): each
// buffer made from the Scene by one function (scene_buffers.cpp), and the
// materials rewritten in place when the demo's panel edits them.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu_resources.h"
#include "scene.h"
#include "vk_handle.h"
#include "vulkan_context.h"

namespace illum {

struct SceneBuffers {
    SceneBuffers(const VulkanContext& context, const Scene& scene);

    // The same number of materials or fewer, with the scene's textures.
    void setMaterials(const VulkanContext& context, const std::vector<Material>& materials);

    // With ray queries, also the input of the shadow rays' acceleration structure.
    Buffer vertices, indices;
    Buffer texels, textureInfos;                 // every texture's levels, and one description a level
    std::vector<uint32_t> textureFirstLevels;    // each texture's first level in textureInfos
    Buffer materials;
    OwnedBufferView materialTexels;  // of materials, what the shaders read (ILLUM_BINDING_MATERIALS), destroyed before it
};

}  // namespace illum
