#include "light_buffers.h"

#include <algorithm>
#include <string>

#include "errors.h"
#include "light_grid.h"
#include "render_pipelines.h"
#include "vulkan_context.h"

namespace illum {
namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
// The shaders read the lights as texels (ILLUM_BINDING_LIGHTS).
constexpr VkBufferUsageFlags kLightUsage = VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
constexpr VkFormat kLightTexelFormat = VK_FORMAT_R32G32B32A32_SFLOAT;  // a gpu::Light is 4 of them
constexpr uint32_t kTexelsPerLight = sizeof(gpu::Light) / 16;

// light_loops.glsl loops over each type apart, with no branch on the type.
std::vector<Light> sortByType(const std::vector<Light>& lights, uint32_t& points, uint32_t& spots) {
    std::vector<Light> sorted;
    sorted.reserve(lights.size());
    for (LightType type : {LightType::Point, LightType::Spot, LightType::Directional}) {
        for (const Light& l : lights)
            if (l.type == type) sorted.push_back(l);
        if (type == LightType::Point) points = uint32_t(sorted.size());
        if (type == LightType::Spot) spots = uint32_t(sorted.size()) - points;
    }
    return sorted;
}

}  // namespace

void LightBuffers::checkCount(const VulkanContext& context, size_t lights) {
    checkCount(lights, context.quirks.maxLights, context.properties.limits.maxTexelBufferElements);
}

void LightBuffers::checkCount(size_t lights, uint32_t loopLimit, uint64_t mostTexels) {
    if (loopLimit && lights > loopLimit)
        throw Error(std::to_string(lights) + " lights: this device's driver stops a shader's loops after 65,535 "
                    "iterations, which allows at most " + std::to_string(loopLimit) + " lights (see 'illum devices')");
    if (uint64_t(lights) * kTexelsPerLight > mostTexels)
        throw Error(std::to_string(lights) + " lights: over this device's texel buffer limit of " +
                    std::to_string(mostTexels / kTexelsPerLight) + " lights (" + std::to_string(mostTexels) +
                    " texels, " + std::to_string(kTexelsPerLight) + " a light)");
}

LightBuffers::LightBuffers(const VulkanContext& context)
    : context_(context),
      lights_(context, 0, kLightUsage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::DeviceLocal),
      uniformLights_(context, kUniformBlockBytes, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                     MemoryUse::DeviceLocal),
      lightTexels_(texelView(context, lights_, kLightTexelFormat)) {
    uploadGrid(buildLightGrid({}));
}

bool LightBuffers::set(const std::vector<Light>& unsorted) {
    checkCount(context_, unsorted.size());
    uint32_t points = 0, spots = 0;  // kept only once the new lights are in place
    std::vector<Light> sorted = sortByType(unsorted, points, spots);
    std::vector<gpu::Light> data = gpuLights(sorted);
    size_t bytes = data.size() * sizeof(gpu::Light);
    bool remade = bytes > lights_.size();
    if (remade) {
        lightTexels_.reset();  // the view goes before its buffer
        lights_ = uploadBuffer(context_, data, kLightUsage);
        lightTexels_ = texelView(context_, lights_, kLightTexelFormat);
    } else
        updateBuffer(context_, lights_, data.data(), bytes);
    sorted_ = std::move(sorted);
    pointCount_ = points;
    spotCount_ = spots;
    gridStale_ = true;  // rebuilt by the next frame that culls
    uniformBlocksStale_ = sorted_.size() > ILLUM_UNIFORM_LIGHTS;
    if (!uniformBlocksStale_) uploadUniformBlocks(data);
    return remade;
}

// In whole blocks of ILLUM_UNIFORM_LIGHTS; an empty list leaves one block.
void LightBuffers::uploadUniformBlocks(const std::vector<gpu::Light>& lights) {
    VkDeviceSize blocks = std::max<VkDeviceSize>(1, (lights.size() + ILLUM_UNIFORM_LIGHTS - 1) / ILLUM_UNIFORM_LIGHTS);
    if (uniformLights_.size() < blocks * kUniformBlockBytes)
        uniformLights_ = Buffer(context_, blocks * kUniformBlockBytes,
                                VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::DeviceLocal);
    if (!lights.empty()) updateBuffer(context_, uniformLights_, lights.data(), lights.size() * sizeof(gpu::Light));
}

void LightBuffers::uploadGrid(const LightGrid& grid) {
    checkStorageRange(context_, grid.lights.size() * 4ull, "the light grid's lists");
    gridCells_ = uploadBuffer(context_, grid.cells, kStorage);
    gridLights_ = uploadBuffer(context_, grid.lights, kStorage);
    globalLights_ = uploadBuffer(context_, grid.global, kStorage);
    gridOrigin_ = grid.origin;
    gridCell_ = grid.cell;
    gridDims_ = grid.dims;
    globalLightCount_ = uint32_t(grid.global.size());
}

bool LightBuffers::stale(bool grid, bool uniformBlocks) const {
    return (grid && gridStale_) || (uniformBlocks && uniformBlocksStale_);
}

bool LightBuffers::update(bool grid, bool uniformBlocks) {
    bool remade = false;
    if (grid && gridStale_) {
        uploadGrid(buildLightGrid(sorted_));
        gridStale_ = false;
        remade = true;
    }
    if (uniformBlocks && uniformBlocksStale_) {
        VkBuffer before = uniformLights_.handle();
        uploadUniformBlocks(gpuLights(sorted_));
        uniformBlocksStale_ = false;
        remade |= uniformLights_.handle() != before;
    }
    return remade;
}

void LightBuffers::describe(DescriptorContents& contents) const {
    contents.texels(ILLUM_BINDING_LIGHTS, lightTexels_);
    contents.buffer(ILLUM_BINDING_UNIFORM_LIGHTS, uniformLights_, kUniformBlockBytes);  // one block a dispatch
    contents.buffer(ILLUM_BINDING_GRID_CELLS, gridCells_);
    contents.buffer(ILLUM_BINDING_GRID_LIGHTS, gridLights_);
    contents.buffer(ILLUM_BINDING_GLOBAL_LIGHTS, globalLights_);
}

void LightBuffers::describe(gpu::Frame& frame) const {
    frame.counts.z = count();
    frame.counts2.y = pointCount_;
    frame.counts2.z = spotCount_;
    frame.gridMin = glm::vec4(gridOrigin_, 0.0f);
    frame.gridCell = glm::vec4(gridCell_, 0.0f);
    frame.gridDims = glm::uvec4(gridDims_, globalLightCount_);
}

}  // namespace illum
