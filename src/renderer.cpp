#include "renderer.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <set>
#include <string>

#include "camera.h"
#include "errors.h"
#include "fault_injection.h"
#include "gpu_barriers.h"
#include "gpu_types.h"
#include "light_grid.h"
#include "shader_modules.h"
#include "vk_check.h"

namespace illum {
namespace {

constexpr VkFormat kVisibilityFormat = VK_FORMAT_R32_UINT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkFormat kColourFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr uint64_t kMaxPixels = 1ull << 26;  // 8192 x 8192: ~3 GiB of targets and readback

enum Timestamp : uint32_t { kStart, kAfterGbuffer, kAfterLightPoints, kAfterCull, kAfterShade, kTimestampCount };

// The descriptor set's bindings and their types, one line each: the layout,
// the pool and the writes are all made from this table (the numbers are
// shared_types.h's, which bindings.glsl declares).
struct BindingSlot {
    uint32_t binding;
    VkDescriptorType type;
};
constexpr std::array<BindingSlot, ILLUM_BINDING_COUNT> kBindings = {{
    {ILLUM_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
    {ILLUM_BINDING_VERTICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_INDICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_POINT_LIGHTING, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_VISIBILITY, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
    {ILLUM_BINDING_OUTPUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
    {ILLUM_BINDING_TEXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_TEXTURE_INFOS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_GRID_CELLS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_GRID_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_GLOBAL_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_TILE_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_TILE_COUNTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_UNIFORM_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC},
    {ILLUM_BINDING_PARTIAL_SUMS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
}};

// Every binding number below ILLUM_BINDING_COUNT is in the table exactly once.
constexpr bool everyBindingOnce() {
    for (uint32_t b = 0; b < ILLUM_BINDING_COUNT; ++b) {
        int seen = 0;
        for (const BindingSlot& slot : kBindings) seen += slot.binding == b;
        if (seen != 1) return false;
    }
    return true;
}
static_assert(everyBindingOnce(), "kBindings must list each ILLUM_BINDING_* once");

constexpr uint32_t bindingsOfType(VkDescriptorType type) {
    uint32_t count = 0;
    for (const BindingSlot& slot : kBindings) count += slot.type == type;
    return count;
}

// The C++ enums are the shaders' specialization-constant values.
static_assert(int(Shading::Flat) == ILLUM_SHADING_FLAT && int(Shading::Gouraud) == ILLUM_SHADING_GOURAUD &&
              int(Shading::Phong) == ILLUM_SHADING_PHONG);
static_assert(int(Specular::Blinn) == ILLUM_SPECULAR_BLINN && int(Specular::Phong) == ILLUM_SPECULAR_PHONG);
static_assert(int(View::Shaded) == ILLUM_VIEW_SHADED && int(View::Normals) == ILLUM_VIEW_NORMALS &&
              int(View::Positions) == ILLUM_VIEW_POSITIONS && int(View::Ambient) == ILLUM_VIEW_AMBIENT &&
              int(View::Diffuse) == ILLUM_VIEW_DIFFUSE && int(View::Specular) == ILLUM_VIEW_SPECULAR);

// One block of the uniform-buffer copy of the lights: what one shading
// dispatch reads (bindings.glsl, a dynamic offset of one block per pass).
constexpr VkDeviceSize kUniformLightBlock = ILLUM_UNIFORM_LIGHTS * sizeof(gpu::Light);

template <typename T>
Buffer upload(const VulkanContext& context, const std::vector<T>& data, VkBufferUsageFlags usage) {
    return uploadBuffer(context, data.data(), data.size() * sizeof(T), usage);
}

// DriverQuirks::maxLights: a driver that stops a shader's loops early.
void checkLightCount(const VulkanContext& context, size_t lights) {
    uint32_t most = context.quirks.maxLights;
    if (most && lights > most)
        throw Error(std::to_string(lights) + " lights: this device's driver stops a shader's loops after 65,535 "
                    "iterations, which allows at most " + std::to_string(most) + " lights (see 'illum devices')");
}

void checkBufferRange(const VulkanContext& context, uint64_t bytes, const std::string& what) {
    if (bytes > context.properties.limits.maxStorageBufferRange)
        throw Error(what + " need " + std::to_string(bytes) + " bytes, over the device's storage buffer limit of " +
                    std::to_string(context.properties.limits.maxStorageBufferRange));
}

// The per-pixel diffuse and specular sums that shading in several passes keeps.
uint64_t lightSumBytes(const RenderSettings& settings) {
    return uint64_t(settings.width) * settings.height * 2 * sizeof(glm::vec4);
}

}  // namespace

const char* shadingName(Shading shading) {
    switch (shading) {
        case Shading::Flat: return "flat";
        case Shading::Gouraud: return "gouraud";
        default: return "phong";
    }
}

const char* specularName(Specular specular) { return specular == Specular::Blinn ? "blinn" : "phong"; }

const char* cullingName(Culling culling) { return culling == Culling::Tiled ? "tiled" : "none"; }

// The uniform-buffer copy of the lights (shared_types.h), in whole blocks of
// ILLUM_UNIFORM_LIGHTS. Past one block it is made only for a frame that
// needs it (Phong without culling), and that frame shades in several passes.
void Renderer::uploadUniformLights(const std::vector<gpu::Light>& lights) {
    VkDeviceSize blocks = std::max<VkDeviceSize>(1, (lights.size() + ILLUM_UNIFORM_LIGHTS - 1) / ILLUM_UNIFORM_LIGHTS);
    if (uniformLights_.size() < blocks * kUniformLightBlock) {
        uniformLights_ = Buffer(context_, blocks * kUniformLightBlock,
                                VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::DeviceLocal);
        if (target_.width) writeDescriptors();
    }
    if (!lights.empty()) updateBuffer(context_, uniformLights_, lights.data(), lights.size() * sizeof(gpu::Light));
}

void Renderer::uploadLightGrid(const std::vector<Light>& lights) {
    LightGrid grid = buildLightGrid(lights);
    constexpr VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    checkBufferRange(context_, grid.lights.size() * 4ull, "the light grid's lists");
    gridCells_ = upload(context_, grid.cells, storage);
    gridLights_ = upload(context_, grid.lights, storage);
    globalLights_ = upload(context_, grid.global, storage);
    gridOrigin_ = grid.origin;
    gridCell_ = grid.cell;
    gridDims_ = grid.dims;
    globalLightCount_ = uint32_t(grid.global.size());
}

Renderer::TileStats Renderer::tileStats() const {
    TileStats stats;
    const auto* counts = static_cast<const glm::uvec4*>(tileCounts_.mapped());
    uint64_t pixels = 0;
    double weighted = 0.0;
    for (uint32_t t = 0; t < tilesX_ * tilesY_; ++t) {
        uint32_t listed = counts[t].x == ILLUM_TILE_OVERFLOW ? lightCount_ : counts[t].x;
        stats.overflowingTiles += counts[t].x == ILLUM_TILE_OVERFLOW;
        stats.maxLightsPerTile = std::max(stats.maxLightsPerTile, listed);
        weighted += double(listed) * counts[t].y;
        pixels += counts[t].y;
    }
    stats.meanLightsPerPixel = pixels ? weighted / double(pixels) : 0.0;
    return stats;
}

const char* viewName(View view) {
    switch (view) {
        case View::Normals: return "normals";
        case View::Positions: return "positions";
        case View::Ambient: return "ambient";
        case View::Diffuse: return "diffuse";
        case View::Specular: return "specular";
        default: return "shaded";
    }
}

// The lights as the GPU holds them: point lights, then spot lights, then
// directional ones, each in the scene's order. light_loops.glsl then loops
// over each type apart, with no branch on the type (frame.counts2.yz).
std::vector<Light> Renderer::sortLightsByType(const std::vector<Light>& lights, uint32_t& points, uint32_t& spots) {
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

void Renderer::setLights(const std::vector<Light>& unsorted) {
    uint32_t points = 0, spots = 0;  // kept only once the new lights are in place
    std::vector<Light> lights = sortLightsByType(unsorted, points, spots);
    std::vector<gpu::Light> data = gpuLights(lights);
    size_t bytes = data.size() * sizeof(gpu::Light);
    checkLightCount(context_, lights.size());
    checkBufferRange(context_, bytes, std::to_string(lights.size()) + " lights");
    vkDeviceWaitIdle(context_.device);  // the buffer may be in use by a frame in flight
    if (bytes > lights_.size())
        lights_ = upload(context_, data, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    else
        updateBuffer(context_, lights_, data.data(), bytes);
    lightsForGrid_ = lights;
    gridStale_ = true;  // rebuilt by the next frame that culls
    uniformLightsStale_ = lights.size() > ILLUM_UNIFORM_LIGHTS;  // uploaded by the next frame that needs them
    if (!uniformLightsStale_) uploadUniformLights(data);
    if (target_.width) writeDescriptors();
    lightCount_ = uint32_t(lights.size());
    pointLightCount_ = points;
    spotLightCount_ = spots;
}

void Renderer::setMaterials(const std::vector<Material>& materials) {
    std::vector<gpu::Material> data = gpuMaterials(materials);
    if (data.size() * sizeof(gpu::Material) > materials_.size())
        throw Error("setMaterials: more materials than the scene had");
    vkDeviceWaitIdle(context_.device);
    updateBuffer(context_, materials_, data.data(), data.size() * sizeof(gpu::Material));
}

Renderer::Renderer(const VulkanContext& context, const Scene& scene)
    : context_(context),
      camera_(scene.camera),
      ambient_(scene.ambient),
      background_(scene.background),
      bounds_(scene.bounds) {
    if (scene.vertices.size() >= (1u << 24))
        throw Error("the scene has " + std::to_string(scene.vertices.size()) + " vertices; illum takes at most 16,777,215");
    if (scene.materials.size() >= (1u << 24)) throw Error("the scene has too many materials");
    lightCount_ = uint32_t(scene.lights.size());
    hasTextures_ = !scene.textures.empty();
    vertexCount_ = uint32_t(scene.vertices.size());
    indexCount_ = uint32_t(scene.indices.size());
    checkLightCount(context, scene.lights.size());
    checkBufferRange(context, uint64_t(scene.lights.size()) * sizeof(gpu::Light), std::to_string(scene.lights.size()) + " lights");
    checkBufferRange(context, uint64_t(vertexCount_) * sizeof(gpu::Vertex), "the vertices");
    uint64_t points = std::max<uint64_t>(vertexCount_, indexCount_ / 3);
    checkBufferRange(context, points * 2 * sizeof(glm::vec4), "the per-vertex light sums");
    try {
        constexpr VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        vertices_ = upload(context, gpuVertices(scene), storage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        indices_ = upload(context, scene.indices, storage | VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
        materials_ = upload(context, gpuMaterials(scene.materials), storage);
        lightsForGrid_ = sortLightsByType(scene.lights, pointLightCount_, spotLightCount_);
        lights_ = upload(context, gpuLights(lightsForGrid_), storage);
        uniformLightsStale_ = lightsForGrid_.size() > ILLUM_UNIFORM_LIGHTS;
        uploadUniformLights(uniformLightsStale_ ? std::vector<gpu::Light>{} : gpuLights(lightsForGrid_));
        uploadLightGrid({});  // placeholders: every binding needs a buffer
        gridStale_ = true;
        GpuTextures textures = gpuTextures(scene.textures);
        checkBufferRange(context, textures.texels.size() * 4ull, "the textures");
        texels_ = upload(context, textures.texels, storage);
        textureInfos_ = upload(context, textures.infos, storage);
        pointLighting_ = Buffer(context, points * 2 * sizeof(glm::vec4), storage, MemoryUse::DeviceLocal);
        frame_ = Buffer(context, sizeof(gpu::Frame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload);
        createLayouts();
        createGbufferPipeline();
        if (context.timestampsSupported) {
            VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
            info.queryType = VK_QUERY_TYPE_TIMESTAMP;
            info.queryCount = kTimestampCount * kMaxPanels;
            VK_CHECK_CREATE(vkCreateQueryPool(context.device, &info, nullptr, &queries_));
        }
    } catch (...) {
        destroy();
        throw;
    }
}

Renderer::~Renderer() { destroy(); }

void Renderer::destroy() {
    VkDevice device = context_.device;
    vkDeviceWaitIdle(device);
    if (queries_) vkDestroyQueryPool(device, queries_, nullptr);
    std::set<VkPipeline> owned;  // a shading pipeline may serve two keys (computePipelines)
    for (auto& [_, p] : computePipelines_)
        for (VkPipeline pipeline : {p.lightPoints, p.shade})
            if (pipeline) owned.insert(pipeline);
    for (VkPipeline pipeline : owned) vkDestroyPipeline(device, pipeline, nullptr);
    computePipelines_.clear();
    if (gbufferPipeline_) vkDestroyPipeline(device, gbufferPipeline_, nullptr);
    if (cullPipeline_) vkDestroyPipeline(device, cullPipeline_, nullptr);
    cullPipeline_ = VK_NULL_HANDLE;
    if (gbufferLayout_) vkDestroyPipelineLayout(device, gbufferLayout_, nullptr);
    if (computeLayout_) vkDestroyPipelineLayout(device, computeLayout_, nullptr);
    if (descriptorPool_) vkDestroyDescriptorPool(device, descriptorPool_, nullptr);
    if (setLayout_) vkDestroyDescriptorSetLayout(device, setLayout_, nullptr);
    queries_ = VK_NULL_HANDLE;
    gbufferPipeline_ = VK_NULL_HANDLE;
    gbufferLayout_ = computeLayout_ = VK_NULL_HANDLE;
    descriptorPool_ = VK_NULL_HANDLE;
    setLayout_ = VK_NULL_HANDLE;
    target_ = Target{};
}

void Renderer::createLayouts() {
    std::array<VkDescriptorSetLayoutBinding, ILLUM_BINDING_COUNT> bindings{};
    for (size_t i = 0; i < kBindings.size(); ++i)
        bindings[i] = {kBindings[i].binding, kBindings[i].type, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    layoutInfo.bindingCount = ILLUM_BINDING_COUNT;
    layoutInfo.pBindings = bindings.data();
    VK_CHECK_CREATE(vkCreateDescriptorSetLayout(context_.device, &layoutInfo, nullptr, &setLayout_));

    VkDescriptorPoolSize sizes[] = {
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, bindingsOfType(VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)},
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, bindingsOfType(VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC)},
        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, bindingsOfType(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)},
        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, bindingsOfType(VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 4;
    poolInfo.pPoolSizes = sizes;
    VK_CHECK_CREATE(vkCreateDescriptorPool(context_.device, &poolInfo, nullptr, &descriptorPool_));
    VkDescriptorSetAllocateInfo allocInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocInfo.descriptorPool = descriptorPool_;
    allocInfo.descriptorSetCount = 1;
    allocInfo.pSetLayouts = &setLayout_;
    VK_CHECK_CREATE(vkAllocateDescriptorSets(context_.device, &allocInfo, &descriptorSet_));

    VkPushConstantRange lightPass{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(glm::uvec4)};  // bindings.glsl
    VkPipelineLayoutCreateInfo computeInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    computeInfo.setLayoutCount = 1;
    computeInfo.pSetLayouts = &setLayout_;
    computeInfo.pushConstantRangeCount = 1;
    computeInfo.pPushConstantRanges = &lightPass;
    VK_CHECK_CREATE(vkCreatePipelineLayout(context_.device, &computeInfo, nullptr, &computeLayout_));

    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4)};
    VkPipelineLayoutCreateInfo gbufferInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    gbufferInfo.pushConstantRangeCount = 1;
    gbufferInfo.pPushConstantRanges = &push;
    VK_CHECK_CREATE(vkCreatePipelineLayout(context_.device, &gbufferInfo, nullptr, &gbufferLayout_));
}

void Renderer::createGbufferPipeline() {
    VkShaderModule vert = loadShaderModule(context_.device, "gbuffer.vert");
    VkShaderModule frag = VK_NULL_HANDLE;
    try {
        frag = loadShaderModule(context_.device, "gbuffer.frag");
    } catch (...) {
        vkDestroyShaderModule(context_.device, vert, nullptr);
        throw;
    }
    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vert, "main"};
    stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, frag, "main"};

    VkVertexInputBindingDescription binding{0, sizeof(gpu::Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription position{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(gpu::Vertex, position)};
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertexInput.vertexBindingDescriptionCount = 1;
    vertexInput.pVertexBindingDescriptions = &binding;
    vertexInput.vertexAttributeDescriptionCount = 1;
    vertexInput.pVertexAttributeDescriptions = &position;
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;  // the model has no back-face rule; depth decides
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = VK_TRUE;
    depth.depthCompareOp = VK_COMPARE_OP_LESS;
    VkPipelineColorBlendAttachmentState attachment{};
    attachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT;
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &attachment;
    VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &kVisibilityFormat;
    rendering.depthAttachmentFormat = kDepthFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = gbufferLayout_;
    VkResult result = allocationFaultDue() ? VK_ERROR_OUT_OF_HOST_MEMORY : vkCreateGraphicsPipelines(context_.device, VK_NULL_HANDLE, 1, &info, nullptr, &gbufferPipeline_);
    vkDestroyShaderModule(context_.device, vert, nullptr);
    vkDestroyShaderModule(context_.device, frag, nullptr);
    if (result < 0) throwVulkanError(result, "vkCreateGraphicsPipelines", __FILE__, __LINE__);
}

// One pipeline per (shading, specular, view, culling), made from the same
// shader with different specialization constants, once, and kept.
const Renderer::Pipelines& Renderer::computePipelines(Shading shading, Specular specular, View view, Culling culling) {
    auto key = std::make_tuple(shading, specular, view, culling);
    if (auto it = computePipelines_.find(key); it != computePipelines_.end()) return it->second;

    struct Constants {
        int32_t shading;
        int32_t specular;
        VkBool32 textures;
        int32_t view;
        VkBool32 culling;
    } constants{int32_t(shading), int32_t(specular), hasTextures_ ? VK_TRUE : VK_FALSE, int32_t(view),
                culling == Culling::Tiled ? VK_TRUE : VK_FALSE};
    VkSpecializationMapEntry entries[] = {{ILLUM_CONST_SHADING, offsetof(Constants, shading), sizeof(int32_t)},
                                          {ILLUM_CONST_SPECULAR, offsetof(Constants, specular), sizeof(int32_t)},
                                          {ILLUM_CONST_TEXTURES, offsetof(Constants, textures), sizeof(VkBool32)},
                                          {ILLUM_CONST_VIEW, offsetof(Constants, view), sizeof(int32_t)},
                                          {ILLUM_CONST_CULLING, offsetof(Constants, culling), sizeof(VkBool32)}};
    VkSpecializationInfo specialization{5, entries, sizeof(constants), &constants};

    auto make = [&](const char* shaderName) {
        VkShaderModule module = loadShaderModule(context_.device, shaderName);
        VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT,
                      module, "main", &specialization};
        info.layout = computeLayout_;
        VkPipeline pipeline = VK_NULL_HANDLE;
        VkResult result = allocationFaultDue() ? VK_ERROR_OUT_OF_HOST_MEMORY : vkCreateComputePipelines(context_.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
        vkDestroyShaderModule(context_.device, module, nullptr);
        if (result < 0) throwVulkanError(result, "vkCreateComputePipelines", __FILE__, __LINE__);
        return pipeline;
    };
    Pipelines& pipelines = computePipelines_[key];
    if (shading != Shading::Phong) pipelines.lightPoints = make("light_points.comp");
    // Flat and Gouraud cull in their light pass only; their shading pass is
    // the same culled or not, so both keys share one pipeline (destroy() frees it once).
    if (shading != Shading::Phong && culling == Culling::Tiled)
        pipelines.shade = computePipelines(shading, specular, view, Culling::None).shade;
    else
        pipelines.shade = make("shade.comp");
    if (culling == Culling::Tiled && shading == Shading::Phong && !cullPipeline_) cullPipeline_ = make("cull.comp");
    return pipelines;
}

void Renderer::createAllPipelines(bool culling) {
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (Specular specular : {Specular::Blinn, Specular::Phong})
            for (View view : {View::Shaded, View::Normals, View::Positions, View::Ambient, View::Diffuse, View::Specular}) {
                computePipelines(shading, specular, view, Culling::None);
                if (culling) computePipelines(shading, specular, view, Culling::Tiled);
            }
}

uint32_t Renderer::triangleAt(uint32_t x, uint32_t y) {
    if (x >= target_.width || y >= target_.height) return 0;
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageOffset = {int32_t(x), int32_t(y), 0};
        region.imageExtent = {1, 1, 1};
        vkCmdCopyImageToBuffer(cmd, target_.visibility.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               target_.idReadback.handle(), 1, &region);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
    });
    uint32_t id;
    std::memcpy(&id, target_.idReadback.mapped(), sizeof(id));
    return id;
}

void Renderer::checkImageSize(const VulkanContext& context, uint32_t width, uint32_t height) {
    if (width == 0 || height == 0) throw Error("image size must be at least 1x1");
    uint32_t maxSide = context.properties.limits.maxImageDimension2D;
    if (width > maxSide || height > maxSide)
        throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                    " is over the device's limit of " + std::to_string(maxSide) + " per side");
    if (uint64_t(width) * height > kMaxPixels)
        throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) + " is over illum's limit of 67,108,864 pixels");
}

void Renderer::prepareTarget(uint32_t width, uint32_t height) {
    checkImageSize(context_, width, height);
    if (target_.width == width && target_.height == height) return;
    target_ = Target{};
    target_.visibility = Image(context_, width, height, kVisibilityFormat,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT);
    target_.depth = Image(context_, width, height, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                          VK_IMAGE_ASPECT_DEPTH_BIT);
    target_.colour = Image(context_, width, height, kColourFormat,
                           VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
    uint64_t pixels = uint64_t(width) * height;
    target_.colourReadback = Buffer(context_, pixels * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    target_.idReadback = Buffer(context_, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    tilesX_ = (width + ILLUM_TILE_SIZE - 1) / ILLUM_TILE_SIZE;
    tilesY_ = (height + ILLUM_TILE_SIZE - 1) / ILLUM_TILE_SIZE;
    uint64_t tiles = uint64_t(tilesX_) * tilesY_;
    // The lists themselves only once a frame culls (prepareFrame): they are large.
    tileLights_ = Buffer(context_, 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal);
    // Likewise the running light sums, only for a frame shaded in several passes.
    partialSums_ = Buffer(context_, 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal);
    // Read by tileStats() on the host.
    tileCounts_ = Buffer(context_, tiles * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Readback);
    std::memset(tileCounts_.mapped(), 0, tiles * 16);
    target_.width = width;
    target_.height = height;
    writeDescriptors();
}

// Every binding is written: the shaders use them all statically, which Vulkan
// requires to be valid on every driver (docs/design.md, "Driver quirks").
void Renderer::writeDescriptors() {
    // What each binding holds, by its number; the table gives the type.
    std::array<VkDescriptorBufferInfo, ILLUM_BINDING_COUNT> buffers{};
    auto whole = [](const Buffer& b) { return VkDescriptorBufferInfo{b.handle(), 0, VK_WHOLE_SIZE}; };
    buffers[ILLUM_BINDING_FRAME] = whole(frame_);
    buffers[ILLUM_BINDING_VERTICES] = whole(vertices_);
    buffers[ILLUM_BINDING_INDICES] = whole(indices_);
    buffers[ILLUM_BINDING_MATERIALS] = whole(materials_);
    buffers[ILLUM_BINDING_LIGHTS] = whole(lights_);
    buffers[ILLUM_BINDING_POINT_LIGHTING] = whole(pointLighting_);
    buffers[ILLUM_BINDING_TEXELS] = whole(texels_);
    buffers[ILLUM_BINDING_TEXTURE_INFOS] = whole(textureInfos_);
    buffers[ILLUM_BINDING_GRID_CELLS] = whole(gridCells_);
    buffers[ILLUM_BINDING_GRID_LIGHTS] = whole(gridLights_);
    buffers[ILLUM_BINDING_GLOBAL_LIGHTS] = whole(globalLights_);
    buffers[ILLUM_BINDING_TILE_LIGHTS] = whole(tileLights_);
    buffers[ILLUM_BINDING_TILE_COUNTS] = whole(tileCounts_);
    buffers[ILLUM_BINDING_UNIFORM_LIGHTS] = {uniformLights_.handle(), 0, kUniformLightBlock};  // one block a dispatch
    buffers[ILLUM_BINDING_PARTIAL_SUMS] = whole(partialSums_);
    std::array<VkDescriptorImageInfo, ILLUM_BINDING_COUNT> images{};
    images[ILLUM_BINDING_VISIBILITY] = {VK_NULL_HANDLE, target_.visibility.view(), VK_IMAGE_LAYOUT_GENERAL};
    images[ILLUM_BINDING_OUTPUT] = {VK_NULL_HANDLE, target_.colour.view(), VK_IMAGE_LAYOUT_GENERAL};

    std::array<VkWriteDescriptorSet, ILLUM_BINDING_COUNT> writes{};
    for (size_t i = 0; i < kBindings.size(); ++i) {
        uint32_t b = kBindings[i].binding;
        bool image = kBindings[i].type == VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = descriptorSet_;
        writes[i].dstBinding = b;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = kBindings[i].type;
        writes[i].pBufferInfo = image ? nullptr : &buffers[b];
        writes[i].pImageInfo = image ? &images[b] : nullptr;
    }
    vkUpdateDescriptorSets(context_.device, ILLUM_BINDING_COUNT, writes.data(), 0, nullptr);
}

uint32_t Renderer::shadePasses(const RenderSettings& settings) const {
    bool plainLoop = settings.shading == Shading::Phong && settings.culling == Culling::None &&
                     (settings.view == View::Shaded || settings.view == View::Diffuse || settings.view == View::Specular);
    if (!plainLoop || lightCount_ <= ILLUM_UNIFORM_LIGHTS) return 1;
    // Sums too large for one storage buffer (lavapipe: 128 MiB, about 2048x2048): one pass over the storage buffer.
    if (lightSumBytes(settings) > context_.properties.limits.maxStorageBufferRange) return 1;
    return (lightCount_ + ILLUM_UNIFORM_LIGHTS - 1) / ILLUM_UNIFORM_LIGHTS;
}

void Renderer::prepareFrame(const RenderSettings& settings) {
    prepareTarget(settings.width, settings.height);
    uint64_t listBytes = uint64_t(tilesX_) * tilesY_ * ILLUM_TILE_CAPACITY * 4;
    // Every method culls with the light grid; Phong's tiles also need their lists.
    const bool grid = settings.culling == Culling::Tiled;
    const bool culling = grid && settings.shading == Shading::Phong;
    if (grid && gridStale_) {
        vkDeviceWaitIdle(context_.device);
        uploadLightGrid(lightsForGrid_);
        gridStale_ = false;
        writeDescriptors();
    }
    if (shadePasses(settings) > 1) {
        uint64_t sumBytes = lightSumBytes(settings);
        if (uniformLightsStale_) {
            vkDeviceWaitIdle(context_.device);
            uploadUniformLights(gpuLights(lightsForGrid_));
            uniformLightsStale_ = false;
            writeDescriptors();
        }
        if (partialSums_.size() < sumBytes) {
            vkDeviceWaitIdle(context_.device);
            partialSums_ = Buffer(context_, sumBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal);
            writeDescriptors();
        }
    }
    if (culling && tileLights_.size() < listBytes) {
        checkBufferRange(context_, listBytes, "the tile light lists of " + std::to_string(settings.width) + "x" +
                                                  std::to_string(settings.height) + " (use a smaller --size to cull)");
        vkDeviceWaitIdle(context_.device);
        tileLights_ = Buffer(context_, listBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal);
        writeDescriptors();
    }
    CameraRays camera = cameraRays(camera_, settings.width, settings.height);
    gpu::Frame frame{};
    frame.viewProjection = glm::mat4(camera.viewProjection);
    frame.eye = glm::vec4(glm::vec3(camera.eye), camera.orthographic ? 1.0f : 0.0f);
    frame.forward = glm::vec4(glm::vec3(camera.forward), 0.0f);
    frame.right = glm::vec4(glm::vec3(camera.right), 0.0f);
    frame.up = glm::vec4(glm::vec3(camera.up), 0.0f);
    frame.ambient = glm::vec4(ambient_, 0.0f);
    frame.background = glm::vec4(background_, 1.0f);
    frame.boundsMin = glm::vec4(bounds_.min, 0.0f);
    frame.boundsMax = glm::vec4(bounds_.max, 0.0f);
    frame.counts = glm::uvec4(settings.width, settings.height, lightCount_, indexCount_ / 3);
    frame.counts2 = glm::uvec4(vertexCount_, pointLightCount_, spotLightCount_, 0);
    frame.gridMin = glm::vec4(gridOrigin_, 0.0f);
    frame.gridCell = glm::vec4(gridCell_, 0.0f);
    frame.gridDims = glm::uvec4(gridDims_, globalLightCount_);
    frame.tiles = glm::uvec4(tilesX_, tilesY_, 0, 0);
    std::memcpy(frame_.mapped(), &frame, sizeof(frame));
    viewProjection_ = frame.viewProjection;
}

RenderResult Renderer::render(const RenderSettings& settings) {
    prepareFrame(settings);
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        recordFrame(cmd, settings, 0);
        // Read back the image and the visibility buffer (both left in TRANSFER_SRC_OPTIMAL).
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {settings.width, settings.height, 1};
        vkCmdCopyImageToBuffer(cmd, target_.colour.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               target_.colourReadback.handle(), 1, &region);
        vkCmdCopyImageToBuffer(cmd, target_.visibility.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               target_.idReadback.handle(), 1, &region);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
    });

    RenderResult result;
    result.width = settings.width;
    result.height = settings.height;
    size_t pixels = size_t(settings.width) * settings.height;
    result.rgba.resize(pixels * 4);
    result.triangleIds.resize(pixels);
    std::memcpy(result.rgba.data(), target_.colourReadback.mapped(), pixels * 16);
    std::memcpy(result.triangleIds.data(), target_.idReadback.mapped(), pixels * 4);
    result.times = passTimes(0);
    return result;
}

PassTimes Renderer::passTimes(uint32_t panel) const {
    PassTimes times;
    if (!queries_) return times;
    std::array<uint64_t, kTimestampCount> ticks{};
    VK_CHECK(vkGetQueryPoolResults(context_.device, queries_, panel * kTimestampCount, kTimestampCount, sizeof(ticks),
                                   ticks.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    double msPerTick = context_.properties.limits.timestampPeriod * 1e-6;
    auto span = [&](Timestamp a, Timestamp b) { return double(ticks[b] - ticks[a]) * msPerTick; };
    times.gbuffer = span(kStart, kAfterGbuffer);
    // A pass that did not run is 0, not the few microseconds between its timestamps.
    times.lightPoints = passesRun_[panel].lightPoints ? span(kAfterGbuffer, kAfterLightPoints) : 0.0;
    times.cull = passesRun_[panel].cull ? span(kAfterLightPoints, kAfterCull) : 0.0;
    times.shade = span(kAfterCull, kAfterShade);
    times.total = span(kStart, kAfterShade);
    return times;
}

void Renderer::recordFrame(VkCommandBuffer cmd, const RenderSettings& settings, uint32_t panel) {
    if (panel >= kMaxPanels) throw Error("at most " + std::to_string(kMaxPanels) + " panels per frame");
    if (settings.width != target_.width || settings.height != target_.height)
        throw Error("recordFrame: prepareFrame was not called for this size");
    const Pipelines& pipelines = computePipelines(settings.shading, settings.specular, settings.view, settings.culling);
    const bool culling = settings.culling == Culling::Tiled && settings.shading == Shading::Phong;
    passesRun_[panel] = {pipelines.lightPoints != VK_NULL_HANDLE, culling};
    const glm::mat4& viewProjection = viewProjection_;
    const uint32_t width = settings.width, height = settings.height;
    const uint32_t firstQuery = panel * kTimestampCount;
    auto timestamp = [&](VkPipelineStageFlags2 stage, Timestamp which) {
        if (!queries_) return;
        vkCmdWriteTimestamp2(cmd, stage, queries_, firstQuery + which);
        // DriverQuirks::barrierAfterTimestamp: an execution dependency only, so
        // that lavapipe writes this timestamp before the next pass runs.
        if (context_.quirks.barrierAfterTimestamp)
            memoryBarrier(cmd, stage, 0, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0);
    };
    if (queries_) vkCmdResetQueryPool(cmd, queries_, firstQuery, kTimestampCount);
    // Orders this frame after everything an earlier frame (or panel) did with the same resources.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
    timestamp(VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, kStart);

    // G-buffer pass: the nearest triangle's id per pixel.
    imageBarrier(cmd, target_.visibility.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                 VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    imageBarrier(cmd, target_.depth.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                 VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    colour.imageView = target_.visibility.view();
    colour.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colour.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colour.clearValue.color.uint32[0] = 0;
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target_.depth.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil.depth = 1.0f;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {width, height}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &colour;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);
    if (indexCount_ > 0) {
        VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
        VkRect2D scissor{{0, 0}, {width, height}};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, gbufferPipeline_);
        vkCmdPushConstants(cmd, gbufferLayout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(viewProjection), &viewProjection);
        VkDeviceSize offset = 0;
        VkBuffer vertexBuffer = vertices_.handle();
        vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
        vkCmdBindIndexBuffer(cmd, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, indexCount_, 1, 0, 0, 0);
    }
    vkCmdEndRendering(cmd);
    timestamp(VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT, kAfterGbuffer);

    imageBarrier(cmd, target_.visibility.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                 VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL);
    imageBarrier(cmd, target_.colour.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                 VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                 VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL);
    // The uniform-buffer lights of pass p start at block p (a dynamic offset);
    // every pass but the shading ones reads block 0.
    auto bindLightBlock = [&](uint32_t pass) {
        uint32_t offset = uint32_t(pass * kUniformLightBlock);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, computeLayout_, 0, 1, &descriptorSet_, 1, &offset);
    };
    auto pushLightPass = [&](uint32_t pass, uint32_t passes) {
        uint32_t first = pass * ILLUM_UNIFORM_LIGHTS;
        uint32_t flags = (passes > 1 ? ILLUM_PASS_IN_BLOCKS : 0u) | (pass == 0 ? ILLUM_PASS_FIRST : 0u) |
                         (pass + 1 == passes ? ILLUM_PASS_LAST : 0u);
        glm::uvec4 lightPass(first, std::min(lightCount_, first + ILLUM_UNIFORM_LIGHTS), flags, 0u);
        vkCmdPushConstants(cmd, computeLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(lightPass), &lightPass);
    };
    bindLightBlock(0);
    pushLightPass(0, 1);

    // Lights per face (flat) or per vertex (Gouraud).
    if (pipelines.lightPoints) {
        uint32_t points = settings.shading == Shading::Flat ? indexCount_ / 3 : vertexCount_;
        uint32_t groups = (points + ILLUM_POINTS_GROUP - 1) / ILLUM_POINTS_GROUP;
        uint32_t maxX = context_.properties.limits.maxComputeWorkGroupCount[0];
        uint32_t groupsX = std::min(groups, maxX), groupsY = (groups + groupsX - 1) / std::max(groupsX, 1u);
        if (groups > 0) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines.lightPoints);
            vkCmdDispatch(cmd, groupsX, groupsY, 1);
        }
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    }
    timestamp(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, kAfterLightPoints);

    // Each screen tile's list of the lights that reach it.
    if (culling) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, cullPipeline_);
        vkCmdDispatch(cmd, tilesX_, tilesY_, 1);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_HOST_READ_BIT);
    }
    timestamp(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, kAfterCull);

    // Phong's plain loop reads its lights from the uniform buffer, one block a
    // pass, and passes the sums on to the next pass in partialSums_.
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines.shade);
    const uint32_t passes = shadePasses(settings);
    for (uint32_t pass = 0; pass < passes; ++pass) {
        if (pass > 0) {
            memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
            bindLightBlock(pass);
        }
        pushLightPass(pass, passes);
        vkCmdDispatch(cmd, (width + ILLUM_SHADE_GROUP_X - 1) / ILLUM_SHADE_GROUP_X,
                      (height + ILLUM_SHADE_GROUP_Y - 1) / ILLUM_SHADE_GROUP_Y, 1);
    }
    timestamp(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, kAfterShade);

    // Both images end ready to be copied or blitted: readback (render()) or the window (demo).
    imageBarrier(cmd, target_.colour.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                 VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    imageBarrier(cmd, target_.visibility.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                 VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
}

}  // namespace illum
