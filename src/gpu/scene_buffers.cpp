#include "scene_buffers.h"

#include "acceleration_structure.h"
#include "errors.h"
#include "gpu_types.h"

namespace illum {
namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

VkBufferUsageFlags geometryUsage(const VulkanContext& context, VkBufferUsageFlags usage) {
    return kStorage | usage | (context.rayQueries ? kAccelerationStructureInput : 0);
}

Buffer vertexBuffer(const VulkanContext& context, const Scene& scene) {
    return uploadBuffer(context, gpuVertices(scene), geometryUsage(context, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT));
}

// The triangles, then the points, then the lines' two ends each: the
// G-buffer pass draws each range with its own pipeline.
Buffer indexBuffer(const VulkanContext& context, const Scene& scene) {
    std::vector<uint32_t> indices = scene.indices;
    indices.insert(indices.end(), scene.points.begin(), scene.points.end());
    for (uint32_t first : scene.lines) indices.insert(indices.end(), {first, first + 1});
    return uploadBuffer(context, indices, geometryUsage(context, VK_BUFFER_USAGE_INDEX_BUFFER_BIT));
}

Buffer materialBuffer(const VulkanContext& context, const std::vector<Material>& materials,
                      const std::vector<uint32_t>& textureFirstLevels) {
    checkTexelCount(context, uint64_t(materials.size()) * ILLUM_MATERIAL_TEXELS, "the materials");
    return uploadBuffer(context, gpuMaterials(materials, textureFirstLevels), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
}

}  // namespace

SceneBuffers::SceneBuffers(const VulkanContext& context, const Scene& scene)
    : vertices(vertexBuffer(context, scene)), indices(indexBuffer(context, scene)) {
    TextureLayout textures = textureLayout(scene.textures);
    textureFirstLevels = textures.firstLevels;
    materials = materialBuffer(context, scene.materials, textureFirstLevels);
    materialTexels = texelView(context, materials, VK_FORMAT_R32G32B32A32_UINT);
    const size_t texelBytes = textures.texels * sizeof(uint32_t);
    checkStorageRange(context, texelBytes, "the textures");
    // The mip chains are made where the buffer's bytes go, not copied there
    // (a model with five 2048 x 2048 textures has 112 MB of them).
    texels = Buffer(context, texelBytes, kStorage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::DeviceLocal);
    fillBuffer(context, texels, texelBytes, [&](void* destination) {
        writeTextureTexels(scene.textures, scene.materials, textures, static_cast<uint32_t*>(destination));
    });
    textureInfos = uploadBuffer(context, textures.infos, kStorage);
}

void SceneBuffers::setMaterials(const VulkanContext& context, const std::vector<Material>& edited) {
    std::vector<gpu::Material> data = gpuMaterials(edited, textureFirstLevels);
    if (data.size() * sizeof(gpu::Material) > materials.size())
        throw Error("setMaterials: more materials than the scene had");
    vkDeviceWaitIdle(context.device);
    updateBuffer(context, materials, data.data(), data.size() * sizeof(gpu::Material));
}

}  // namespace illum
