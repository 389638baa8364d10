#include "render_pipelines.h"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iterator>

#include "errors.h"
#include "fault_injection.h"
#include "parallel_for.h"
#include "shader_modules.h"
#include "startup_phases.h"
#include "vk_check.h"
#include "vulkan_context.h"

namespace illum {
namespace {

// The descriptor set's bindings and their types, one line each: the layout,
// the pool and the writes are all made from this table (the numbers are
// shared_types.h's, which bindings.glsl declares).
struct BindingSlot {
    uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages = VK_SHADER_STAGE_COMPUTE_BIT;
};
// The material bindings gbuffer.frag reads too (material_bindings.glsl).
constexpr VkShaderStageFlags kMaterialStages = VK_SHADER_STAGE_COMPUTE_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr std::array<BindingSlot, ILLUM_BINDING_COUNT> kBindings = {{
    {ILLUM_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
    {ILLUM_BINDING_VERTICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_INDICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_MATERIALS, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, kMaterialStages},
    {ILLUM_BINDING_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
    // The vertex stage too: Gouraud's colours, where the raster pass interpolates them.
    {ILLUM_BINDING_POINT_LIGHTING, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT | VK_SHADER_STAGE_VERTEX_BIT},
    {ILLUM_BINDING_VISIBILITY, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
    {ILLUM_BINDING_OUTPUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
    {ILLUM_BINDING_TEXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kMaterialStages},
    {ILLUM_BINDING_TEXTURE_INFOS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kMaterialStages},
    {ILLUM_BINDING_GRID_CELLS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_GRID_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_GLOBAL_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_TILE_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_TILE_COUNTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_UNIFORM_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC},
    {ILLUM_BINDING_PARTIAL_SUMS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_SHADOW_SCENE, VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR},  // with ray queries only
    {ILLUM_BINDING_POSITIONS, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
    {ILLUM_BINDING_NORMALS, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
    {ILLUM_BINDING_DISPLAY, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
    {ILLUM_BINDING_OVERFLOWING_TILES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_BVH_NODES, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
    {ILLUM_BINDING_BVH_TRIANGLES, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
    {ILLUM_BINDING_RAY_COUNTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {ILLUM_BINDING_ENVIRONMENT, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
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

// The acceleration structure's binding exists only where ray queries do.
bool inSet(const BindingSlot& slot, bool rayQueries) {
    return slot.type != VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR || rayQueries;
}

constexpr uint32_t bindingsOfType(VkDescriptorType type) {
    uint32_t count = 0;
    for (const BindingSlot& slot : kBindings) count += slot.type == type;
    return count;
}

// The C++ enums are the shaders' specialization-constant values.
static_assert(int(Shading::Flat) == ILLUM_SHADING_FLAT && int(Shading::Gouraud) == ILLUM_SHADING_GOURAUD &&
              int(Shading::Phong) == ILLUM_SHADING_PHONG && int(Shading::Whitted) == ILLUM_SHADING_WHITTED);
static_assert(kMaxDepth == ILLUM_MAX_DEPTH, "whitted.glsl's stack holds the deepest tree");
static_assert(int(Specular::Blinn) == ILLUM_SPECULAR_BLINN && int(Specular::Phong) == ILLUM_SPECULAR_PHONG);
static_assert(int(View::Shaded) == ILLUM_VIEW_SHADED && int(View::Normals) == ILLUM_VIEW_NORMALS &&
              int(View::Positions) == ILLUM_VIEW_POSITIONS && int(View::Ambient) == ILLUM_VIEW_AMBIENT &&
              int(View::Diffuse) == ILLUM_VIEW_DIFFUSE && int(View::Specular) == ILLUM_VIEW_SPECULAR);
static_assert(int(GBuffer::Visibility) == ILLUM_GBUFFER_VISIBILITY && int(GBuffer::Attributes) == ILLUM_GBUFFER_ATTRIBUTES);
static_assert(int(Output::Linear) == ILLUM_OUTPUT_LINEAR && int(Output::SrgbRgba) == ILLUM_OUTPUT_SRGB_RGBA &&
              int(Output::SrgbBgra) == ILLUM_OUTPUT_SRGB_BGRA);

// What the driver said of a pipeline's creation (VkPipelineCreationFeedback,
// core in Vulkan 1.3), for the startup log: its own time, and whether a
// pipeline cache held it. Empty where the driver gave no feedback.
std::string feedbackDetail(const VkPipelineCreationFeedback& feedback) {
    if (!(feedback.flags & VK_PIPELINE_CREATION_FEEDBACK_VALID_BIT)) return "";
    char text[96];
    std::snprintf(text, sizeof(text), "driver %.3f s%s", double(feedback.duration) * 1e-9,
                  feedback.flags & VK_PIPELINE_CREATION_FEEDBACK_APPLICATION_PIPELINE_CACHE_HIT_BIT
                      ? ", from the pipeline cache"
                      : "");
    return text;
}

}  // namespace

RenderPipelines::RenderPipelines(const VulkanContext& context, bool materialInputs, FaceRules faces,
                                 bool opaqueOccluders, bool environment, bool strokes)
    : context_(context),
      materialInputs_(materialInputs),
      opaqueOccluders_(opaqueOccluders),
      environment_(environment),
      strokes_(strokes),
      faces_(faces) {
    createLayouts();
}

size_t RenderPipelines::rasterSlot(GBuffer layout, bool rasterColours) {
    if (layout == GBuffer::Auto) throw Error("RenderPipelines: resolve the auto G-buffer with layoutOf first");
    if (rasterColours && layout != GBuffer::Attributes) throw Error("RenderPipelines: colours are rasterised in the attributes layout only");
    return rasterColours ? 2 : size_t(layout);
}

OwnedPipeline& RenderPipelines::gbufferSlot(GBuffer layout, bool rasterColours) {
    return gbuffer_[rasterSlot(layout, rasterColours)];
}

OwnedPipeline& RenderPipelines::strokeSlot(StrokeKind kind, GBuffer layout, bool rasterColours) {
    return (kind == StrokeKind::Points ? points_ : lines_)[rasterSlot(layout, rasterColours)];
}

VkPipeline RenderPipelines::gbuffer(GBuffer layout, bool rasterColours) {
    std::lock_guard<std::mutex> lock(mutex_);
    OwnedPipeline& pipeline = gbufferSlot(layout, rasterColours);
    if (!pipeline) pipeline = createGbufferPipeline(layout, rasterColours, std::nullopt, false);
    return pipeline;
}

VkPipeline RenderPipelines::strokes(StrokeKind kind, GBuffer layout, bool rasterColours) {
    std::lock_guard<std::mutex> lock(mutex_);
    OwnedPipeline& pipeline = strokeSlot(kind, layout, rasterColours);
    if (!pipeline) pipeline = createGbufferPipeline(layout, rasterColours, kind, false);
    return pipeline;
}

uint32_t gbufferTargets(GBuffer layout, bool rasterColours) {
    if (layout == GBuffer::Visibility) return 1;
    return rasterColours ? 2 : 3;
}

void RenderPipelines::createLayouts() {
    VkDevice device = context_.device;
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (const BindingSlot& slot : kBindings)
        if (inSet(slot, context_.rayQueries)) bindings.push_back({slot.binding, slot.type, 1, slot.stages, nullptr});
    VkDescriptorSetLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    layoutInfo.bindingCount = uint32_t(bindings.size());
    layoutInfo.pBindings = bindings.data();
    VkDescriptorSetLayout setLayout;
    VK_CHECK_CREATE(vkCreateDescriptorSetLayout(device, &layoutInfo, nullptr, &setLayout));
    setLayout_ = OwnedDescriptorSetLayout(device, setLayout);

    VkDescriptorPoolSize sizes[] = {
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, bindingsOfType(VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)},
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, bindingsOfType(VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC)},
        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, bindingsOfType(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)},
        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, bindingsOfType(VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)},
        {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, bindingsOfType(VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER)},
        {VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR, 1}};  // the last: left out without ray queries
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = uint32_t(std::size(sizes)) - (context_.rayQueries ? 0 : 1);
    poolInfo.pPoolSizes = sizes;
    VkDescriptorPool pool;
    VK_CHECK_CREATE(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
    descriptorPool_ = OwnedDescriptorPool(device, pool);
    VkDescriptorSetAllocateInfo allocInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocInfo.descriptorPool = descriptorPool_;
    allocInfo.descriptorSetCount = 1;
    allocInfo.pSetLayouts = setLayout_.address();
    VK_CHECK_CREATE(vkAllocateDescriptorSets(device, &allocInfo, &descriptorSet_));

    VkPushConstantRange lightPass{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(glm::uvec4)};  // bindings.glsl
    VkPipelineLayoutCreateInfo computeInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    computeInfo.setLayoutCount = 1;
    computeInfo.pSetLayouts = setLayout_.address();
    computeInfo.pushConstantRangeCount = 1;
    computeInfo.pPushConstantRanges = &lightPass;
    VkPipelineLayout layout;
    VK_CHECK_CREATE(vkCreatePipelineLayout(device, &computeInfo, nullptr, &layout));
    computeLayout_ = OwnedPipelineLayout(device, layout);

    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(GbufferPushConstants)};
    VkPipelineLayoutCreateInfo gbufferInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    gbufferInfo.setLayoutCount = 1;  // the material bindings, for FACE_TESTS
    gbufferInfo.pSetLayouts = setLayout_.address();
    gbufferInfo.pushConstantRangeCount = 1;
    gbufferInfo.pPushConstantRanges = &push;
    VK_CHECK_CREATE(vkCreatePipelineLayout(device, &gbufferInfo, nullptr, &layout));
    gbufferLayout_ = OwnedPipelineLayout(device, layout);
}

OwnedPipeline RenderPipelines::createGbufferPipeline(GBuffer layout, bool rasterColours,
                                                    std::optional<StrokeKind> strokes, bool concurrent) const {
    // The raster pass's three builds (shaders/CMakeLists.txt): the id alone, with the attributes, with Gouraud's colours.
    const bool attributes = layout == GBuffer::Attributes && !rasterColours;
    const std::string build = std::string(strokes ? "strokes" : "gbuffer") +
                              (rasterColours ? "_colours" : attributes ? "_attributes" : "");
    PhaseTimer phase("pipeline " + build + ".vert + .frag" +
                     (strokes ? *strokes == StrokeKind::Points ? " (points)" : " (lines)" : ""),
                     concurrent);
    OwnedShaderModule vert = loadShaderModule(context_.device, build + ".vert");
    OwnedShaderModule frag = loadShaderModule(context_.device, build + ".frag");
    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vert, "main"};
    VkBool32 faceTests = faces_.fragmentTests;
    VkSpecializationMapEntry faceTestsEntry{ILLUM_CONST_FACE_TESTS, 0, sizeof(VkBool32)};
    VkSpecializationInfo fragmentConstants{1, &faceTestsEntry, sizeof(faceTests), &faceTests};
    stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, frag, "main",
                 &fragmentConstants};

    VkVertexInputBindingDescription binding{0, sizeof(gpu::Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    const VkVertexInputAttributeDescription vertexAttributes[] = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(gpu::Vertex, position)},
        {1, 0, VK_FORMAT_R32_SFLOAT, offsetof(gpu::Vertex, normal) + 3 * sizeof(float)},  // the material
        {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::Vertex, texcoord)},
        {3, 0, VK_FORMAT_R32_SFLOAT, offsetof(gpu::Vertex, colour) + 3 * sizeof(float)},  // the alpha
        {4, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(gpu::Vertex, normal)},                // attributes only
    };
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertexInput.vertexBindingDescriptionCount = 1;
    vertexInput.pVertexBindingDescriptions = &binding;
    // strokes.vert reads the position alone.
    vertexInput.vertexAttributeDescriptionCount = strokes ? 1 : uint32_t(std::size(vertexAttributes)) - (attributes ? 0 : 1);
    vertexInput.pVertexAttributeDescriptions = vertexAttributes;
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = !strokes                         ? VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST
                        : *strokes == StrokeKind::Points ? VK_PRIMITIVE_TOPOLOGY_POINT_LIST
                                                         : VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    // glTF's rule (scene.h, Material::doubleSided); with both kinds of
    // material the fragment shader culls (FACE_TESTS). Front faces run
    // counter-clockwise as seen: the projection's flipped y (camera.cpp)
    // keeps the image upright in Vulkan's framebuffer, and so the winding.
    raster.cullMode = faces_.cullBackFaces && !strokes ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = VK_TRUE;
    depth.depthCompareOp = VK_COMPARE_OP_GREATER;  // reversed depth (camera.cpp): nearer is larger
    const VkColorComponentFlags rgba = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                       VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    // The triangle id; position (or Gouraud's colour) and material; normal and facing. All alike
    // (without independentBlend they must be): an R32 target ignores G, B, A.
    VkPipelineColorBlendAttachmentState targets[3]{};
    for (VkPipelineColorBlendAttachmentState& target : targets) target.colorWriteMask = rgba;
    const VkFormat formats[3] = {kVisibilityFormat, kAttributeFormat, kAttributeFormat};
    const uint32_t targetCount = gbufferTargets(layout, rasterColours);
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = targetCount;
    blend.pAttachments = targets;
    VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = targetCount;
    rendering.pColorAttachmentFormats = formats;
    rendering.depthAttachmentFormat = kDepthFormat;

    VkPipelineCreationFeedback feedback{};
    VkPipelineCreationFeedbackCreateInfo feedbackInfo{VK_STRUCTURE_TYPE_PIPELINE_CREATION_FEEDBACK_CREATE_INFO, &rendering};
    feedbackInfo.pPipelineCreationFeedback = &feedback;
    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &feedbackInfo};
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
    VkPipeline pipeline;
    VK_CHECK_CREATE(vkCreateGraphicsPipelines(context_.device, context_.pipelineCache(), 1, &info, nullptr, &pipeline));
    phase.setDetail(feedbackDetail(feedback));
    return OwnedPipeline(context_.device, pipeline);
}

namespace {

using Constants = RenderPipelines::ComputeConstants;
#define ILLUM_CONSTANT_ENTRY(ID, FIELD) VkSpecializationMapEntry{ID, offsetof(Constants, FIELD), 4}
// (An entry for a constant a shader does not have, SHADOWS in the plain SPIR-V, is ignored.)
const VkSpecializationMapEntry kConstantEntries[] = {
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_SHADING, shading),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_SPECULAR, specular),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_MATERIAL_INPUTS, materialInputs),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_VIEW, view),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_CULLING, culling),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_SHADOWS, shadows),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_LIGHT_SOURCE, source),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_GBUFFER, gbuffer),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_OUTPUT, output),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_LIGHT_TYPES, lightTypes),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_RASTER_COLOURS, rasterColours),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_OVERFLOWING_TILES, overflowingTiles),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_ENVIRONMENT, environment),
    ILLUM_CONSTANT_ENTRY(ILLUM_CONST_STROKES, strokes),
};
#undef ILLUM_CONSTANT_ENTRY
static_assert(sizeof(Constants) == std::size(kConstantEntries) * 4, "one 4-byte field per entry, no padding");

}  // namespace

bool RenderPipelines::ComputeRecipe::operator<(const ComputeRecipe& other) const {
    if (shader != other.shader) return shader < other.shader;
    return std::memcmp(&constants, &other.constants, sizeof(Constants)) < 0;
}

bool RenderPipelines::ComputeRecipe::operator==(const ComputeRecipe& other) const {
    return shader == other.shader && std::memcmp(&constants, &other.constants, sizeof(Constants)) == 0;
}

// What a frame of `key` runs: each pass's SPIR-V and constants.
RenderPipelines::ComputePlan RenderPipelines::plan(const ComputeKey& key) const {
    if (key.gbuffer == GBuffer::Auto) throw Error("RenderPipelines: resolve the auto G-buffer with layoutOf first");
    const auto [shading, specular, view, culling, gbuffer, shadows, source, output, lightTypes] = key;

    // RASTER_COLOURS from the one rule, which reads these three of a frame's settings.
    RenderSettings settings;
    settings.shading = shading;
    settings.view = view;
    settings.gbuffer = gbuffer;
    const bool rasterColours = rasterInterpolatesColours(settings, materialInputs_);
    Constants constants;
    constants.shading = int32_t(shading);
    constants.specular = int32_t(specular);
    constants.materialInputs = materialInputs_ ? VK_TRUE : VK_FALSE;
    constants.view = int32_t(view);
    constants.culling = culling == Culling::Tiled ? VK_TRUE : VK_FALSE;
    constants.shadows = shadows ? VK_TRUE : VK_FALSE;
    constants.source = int32_t(source);
    constants.gbuffer = int32_t(gbuffer);
    constants.output = int32_t(output);
    constants.lightTypes = int32_t(lightTypes);
    constants.rasterColours = rasterColours ? VK_TRUE : VK_FALSE;
    constants.environment = environment_ ? VK_TRUE : VK_FALSE;
    constants.strokes = strokes_ ? VK_TRUE : VK_FALSE;

    // The shaders' builds (shaders/CMakeLists.txt): no rays, ray queries, the
    // BVH in compute; Whitted's shading pass, by either ray path, whose
    // SHADOWS (a constant) may still be off; each ray build again as _alpha
    // where a material's alpha can let a shadow ray through.
    const bool rays = shadows || shading == Shading::Whitted;
    const std::string alpha = opaqueOccluders_ ? "" : "_alpha";
    const std::string build = !rays ? "" : (context_.rayQueries ? "_shadows" : "_bvh_shadows") + alpha;
    const std::string shadeBuild =
        shading != Shading::Whitted ? build : (context_.rayQueries ? "_whitted" : "_bvh_whitted") + alpha;
    ComputePlan result;
    if (!perPixel(shading)) result.lightPoints = ComputeRecipe{"light_points" + build + ".comp", constants};
    // Flat and Gouraud cull, cast shadows and loop over the lights in their
    // light pass only; their shading pass is the same whatever the lights,
    // so those keys share one pipeline: the constants of no lights at all.
    if (!perPixel(shading)) {
        ComputeKey anyLights{shading, specular, view, Culling::None, gbuffer};
        anyLights.output = output;
        if (key.tied() != anyLights.tied()) {
            result.shade = plan(anyLights).shade;
            return result;
        }
    }
    result.shade = ComputeRecipe{"shade" + shadeBuild + ".comp", constants};
    if (culling == Culling::Tiled && perPixel(shading)) {
        // cull.comp reads GBUFFER and STROKES alone: one pipeline for every other part of the key.
        Constants cull;
        cull.gbuffer = constants.gbuffer;
        cull.strokes = constants.strokes;
        result.cull = ComputeRecipe{"cull.comp", cull};
        constants.overflowingTiles = VK_TRUE;
        result.shadeOverflowing = ComputeRecipe{result.shade->shader, constants};
    }
    return result;
}

// A name for the startup log: the SPIR-V, and the method and view where it shades.
std::string RenderPipelines::ComputeRecipe::describe() const {
    std::string name = shader + " (" + shadingName(Shading(constants.shading)) + ", " +
                       specularName(Specular(constants.specular)) + ", " + viewName(View(constants.view));
    if (constants.culling) name += ", tiled";
    if (constants.overflowingTiles) name += ", overflowing tiles";
    return name + ")";
}

OwnedPipeline RenderPipelines::createComputePipeline(const ComputeRecipe& recipe, bool concurrent) const {
    PhaseTimer phase("pipeline " + recipe.describe(), concurrent);
    OwnedShaderModule module = loadShaderModule(context_.device, recipe.shader);
    VkSpecializationInfo specialization{uint32_t(std::size(kConstantEntries)), kConstantEntries, sizeof(Constants),
                                        &recipe.constants};
    VkPipelineCreationFeedback feedback{};
    VkPipelineCreationFeedbackCreateInfo feedbackInfo{VK_STRUCTURE_TYPE_PIPELINE_CREATION_FEEDBACK_CREATE_INFO};
    feedbackInfo.pPipelineCreationFeedback = &feedback;
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO, &feedbackInfo};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT,
                  module, "main", &specialization};
    info.layout = computeLayout_;
    VkPipeline pipeline;
    VK_CHECK_CREATE(vkCreateComputePipelines(context_.device, context_.pipelineCache(), 1, &info, nullptr, &pipeline));
    phase.setDetail(feedbackDetail(feedback));
    return OwnedPipeline(context_.device, pipeline);
}

VkPipeline RenderPipelines::pipelineFor(const std::optional<ComputeRecipe>& recipe) {
    if (!recipe) return VK_NULL_HANDLE;
    OwnedPipeline& pipeline = byRecipe_[*recipe];
    if (!pipeline) pipeline = createComputePipeline(*recipe, false);
    return pipeline;
}

// One set per key, made from the same shaders with different specialization
// constants, once, and kept.
const RenderPipelines::Compute& RenderPipelines::compute(const ComputeKey& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    return computeLocked(key);
}

const RenderPipelines::Compute& RenderPipelines::computeLocked(const ComputeKey& key) {
    if (auto it = byKey_.find(key); it != byKey_.end()) return it->second;
    const ComputePlan recipes = plan(key);
    Compute pipelines;
    pipelines.lightPoints = pipelineFor(recipes.lightPoints);
    pipelines.shade = pipelineFor(recipes.shade);
    pipelines.cull = pipelineFor(recipes.cull);
    pipelines.shadeOverflowing = pipelineFor(recipes.shadeOverflowing);
    return byKey_[key] = pipelines;
}

bool RenderPipelines::ready(const std::vector<ComputeKey>& keys, const std::vector<RasterKey>& rasters) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const ComputeKey& key : keys)
        if (!byKey_.count(key)) {
            const ComputePlan plan = this->plan(key);
            for (const std::optional<ComputeRecipe>* r : {&plan.lightPoints, &plan.shade, &plan.cull, &plan.shadeOverflowing})
                if (*r && !byRecipe_.count(**r)) return false;
        }
    for (const RasterKey& r : rasters) {
        const size_t slot = rasterSlot(r.layout, r.rasterColours);
        if (!gbuffer_[slot] || (r.points && !points_[slot]) || (r.lines && !lines_[slot])) return false;
    }
    return true;
}

void RenderPipelines::prepare(const std::vector<ComputeKey>& keys, const std::vector<RasterKey>& rasters,
                              const std::atomic<bool>* cancel, const Progress& madeOne, size_t workers) {
    // What is missing, looked up under the lock; made without it, so that
    // frames go on meanwhile where prepare runs on a thread of its own.
    std::vector<ComputeRecipe> recipes;
    struct Raster {
        GBuffer layout;
        bool rasterColours;
        std::optional<StrokeKind> strokes;
        OwnedPipeline* slot;
    };
    std::vector<Raster> missingRasters;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const ComputeKey& key : keys) {
            if (byKey_.count(key)) continue;
            const ComputePlan plan = this->plan(key);
            for (const std::optional<ComputeRecipe>* r : {&plan.lightPoints, &plan.shade, &plan.cull, &plan.shadeOverflowing})
                if (*r && !byRecipe_.count(**r) && std::find(recipes.begin(), recipes.end(), **r) == recipes.end())
                    recipes.push_back(**r);
        }
        auto raster = [&](OwnedPipeline& slot, GBuffer layout, bool rasterColours, std::optional<StrokeKind> strokes) {
            if (slot || std::any_of(missingRasters.begin(), missingRasters.end(), [&](const Raster& m) { return m.slot == &slot; }))
                return;
            missingRasters.push_back({layout, rasterColours, strokes, &slot});
        };
        for (const RasterKey& r : rasters) {
            raster(gbufferSlot(r.layout, r.rasterColours), r.layout, r.rasterColours, std::nullopt);
            if (r.points) raster(strokeSlot(StrokeKind::Points, r.layout, r.rasterColours), r.layout, r.rasterColours, StrokeKind::Points);
            if (r.lines) raster(strokeSlot(StrokeKind::Lines, r.layout, r.rasterColours), r.layout, r.rasterColours, StrokeKind::Lines);
        }
    }
    // The dearest first, so that none starts last beside idle workers: Whitted's, then the other ray builds'.
    auto cost = [](const ComputeRecipe& r) {
        return r.shader.find("whitted") != std::string::npos ? 0 : r.shader.find("shadows") != std::string::npos ? 1 : 2;
    };
    std::stable_sort(recipes.begin(), recipes.end(),
                     [&](const ComputeRecipe& a, const ComputeRecipe& b) { return cost(a) < cost(b); });

    // A driver compiles a pipeline on the thread that asks for it (lavapipe
    // all of it), and Vulkan lets any thread create pipelines.
    std::vector<OwnedPipeline> made(recipes.size() + missingRasters.size());
    std::mutex progressMutex;
    size_t done = 0;
    if (!made.empty()) {
        PhaseTimer phase("pipelines: " + std::to_string(made.size()) + ", on worker threads");
        parallelFor(
            made.size(),
            [&](size_t i) {
                if (cancel && *cancel) return;
                if (i < recipes.size()) {
                    made[i] = createComputePipeline(recipes[i], true);
                } else {
                    const Raster& r = missingRasters[i - recipes.size()];
                    made[i] = createGbufferPipeline(r.layout, r.rasterColours, r.strokes, true);
                }
                if (madeOne) {
                    std::lock_guard<std::mutex> lock(progressMutex);
                    madeOne(++done, made.size());
                }
            },
            faultPointsCounted() ? 1 : workers);  // the fault sweeps' points in one order
    }
    std::lock_guard<std::mutex> lock(mutex_);
    // (A frame may have made one meanwhile: the first made is kept.)
    for (size_t i = 0; i < recipes.size(); ++i)
        if (made[i] && !byRecipe_.count(recipes[i])) byRecipe_[recipes[i]] = std::move(made[i]);
    for (size_t i = 0; i < missingRasters.size(); ++i)
        if (OwnedPipeline& m = made[recipes.size() + i]; m && !*missingRasters[i].slot) *missingRasters[i].slot = std::move(m);
    if (cancel && *cancel) return;
    for (const ComputeKey& key : keys) computeLocked(key);
}

void RenderPipelines::writeDescriptorSet(const DescriptorContents& contents) {
    std::vector<VkWriteDescriptorSet> writes;
    VkWriteDescriptorSetAccelerationStructureKHR structure{
        VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET_ACCELERATION_STRUCTURE_KHR};
    structure.accelerationStructureCount = 1;
    structure.pAccelerationStructures = &contents.shadowScene;
    for (const BindingSlot& slot : kBindings) {
        if (!inSet(slot, context_.rayQueries)) continue;
        uint32_t b = slot.binding;
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = descriptorSet_;
        write.dstBinding = b;
        write.descriptorCount = 1;
        write.descriptorType = slot.type;
        if (slot.type == VK_DESCRIPTOR_TYPE_STORAGE_IMAGE) {
            write.pImageInfo = &contents.images[b];
        } else if (slot.type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER) {
            write.pTexelBufferView = &contents.texelViews[b];
        } else if (slot.type == VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR) {
            // Only the shadow passes read it, and they run only once it is built.
            if (!contents.shadowScene) continue;
            write.pNext = &structure;
        } else {
            write.pBufferInfo = &contents.buffers[b];
        }
        writes.push_back(write);
    }
    vkUpdateDescriptorSets(context_.device, uint32_t(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace illum
