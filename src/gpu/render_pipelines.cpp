#include "render_pipelines.h"

#include <cstddef>
#include <iterator>

#include "errors.h"
#include "shader_modules.h"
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

VkPipeline RenderPipelines::gbuffer(GBuffer layout, bool rasterColours) {
    if (layout == GBuffer::Auto) throw Error("RenderPipelines: resolve the auto G-buffer with layoutOf first");
    if (rasterColours && layout != GBuffer::Attributes) throw Error("RenderPipelines: colours are rasterised in the attributes layout only");
    OwnedPipeline& pipeline = gbuffer_[rasterColours ? 2 : size_t(layout)];
    if (!pipeline) pipeline = createGbufferPipeline(layout, rasterColours, std::nullopt);
    return pipeline;
}

VkPipeline RenderPipelines::strokes(StrokeKind kind, GBuffer layout, bool rasterColours) {
    gbuffer(layout, rasterColours);  // the same checks
    OwnedPipeline& pipeline = (kind == StrokeKind::Points ? points_ : lines_)[rasterColours ? 2 : size_t(layout)];
    if (!pipeline) pipeline = createGbufferPipeline(layout, rasterColours, kind);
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
                                                    std::optional<StrokeKind> strokes) const {
    // The raster pass's three builds (shaders/CMakeLists.txt): the id alone, with the attributes, with Gouraud's colours.
    const bool attributes = layout == GBuffer::Attributes && !rasterColours;
    const std::string build = std::string(strokes ? "strokes" : "gbuffer") +
                              (rasterColours ? "_colours" : attributes ? "_attributes" : "");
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
    VkPipeline pipeline;
    VK_CHECK_CREATE(vkCreateGraphicsPipelines(context_.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    return OwnedPipeline(context_.device, pipeline);
}

VkPipeline RenderPipelines::createComputePipeline(const char* shader, const VkSpecializationInfo& specialization) {
    OwnedShaderModule module = loadShaderModule(context_.device, shader);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT,
                  module, "main", &specialization};
    info.layout = computeLayout_;
    VkPipeline pipeline;
    VK_CHECK_CREATE(vkCreateComputePipelines(context_.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    computePipelines_.emplace_back(context_.device, pipeline);
    return pipeline;
}

// One set per key, made from the same shaders with different specialization
// constants, once, and kept. With shadows, the passes that evaluate lights
// are the *_shadows SPIR-V (ray queries) or the *_bvh_shadows (the BVH in compute).
const RenderPipelines::Compute& RenderPipelines::compute(const ComputeKey& key) {
    if (key.gbuffer == GBuffer::Auto) throw Error("RenderPipelines: resolve the auto G-buffer with layoutOf first");
    if (auto it = byKey_.find(key); it != byKey_.end()) return it->second;
    const auto [shading, specular, view, culling, gbuffer, shadows, source, output, lightTypes] = key;

    // RASTER_COLOURS from the one rule, which reads these three of a frame's settings.
    RenderSettings settings;
    settings.shading = shading;
    settings.view = view;
    settings.gbuffer = gbuffer;
    const bool rasterColours = rasterInterpolatesColours(settings, materialInputs_);
    struct Constants {
        int32_t shading;
        int32_t specular;
        VkBool32 materialInputs;
        int32_t view;
        VkBool32 culling;
        VkBool32 shadows;
        int32_t source;
        int32_t gbuffer;
        int32_t output;
        int32_t lightTypes;
        VkBool32 rasterColours;
        VkBool32 overflowingTiles;
        VkBool32 opaqueOccluders;
        VkBool32 environment;
        VkBool32 strokes;
    } constants{int32_t(shading),   int32_t(specular), materialInputs_ ? VK_TRUE : VK_FALSE,
                int32_t(view),      culling == Culling::Tiled ? VK_TRUE : VK_FALSE,
                shadows ? VK_TRUE : VK_FALSE, int32_t(source), int32_t(gbuffer), int32_t(output), int32_t(lightTypes),
                rasterColours ? VK_TRUE : VK_FALSE, VK_FALSE, opaqueOccluders_ ? VK_TRUE : VK_FALSE,
                environment_ ? VK_TRUE : VK_FALSE, strokes_ ? VK_TRUE : VK_FALSE};
    VkSpecializationMapEntry entries[] = {{ILLUM_CONST_SHADING, offsetof(Constants, shading), sizeof(int32_t)},
                                          {ILLUM_CONST_SPECULAR, offsetof(Constants, specular), sizeof(int32_t)},
                                          {ILLUM_CONST_MATERIAL_INPUTS, offsetof(Constants, materialInputs), sizeof(VkBool32)},
                                          {ILLUM_CONST_VIEW, offsetof(Constants, view), sizeof(int32_t)},
                                          {ILLUM_CONST_CULLING, offsetof(Constants, culling), sizeof(VkBool32)},
                                          {ILLUM_CONST_SHADOWS, offsetof(Constants, shadows), sizeof(VkBool32)},
                                          {ILLUM_CONST_LIGHT_SOURCE, offsetof(Constants, source), sizeof(int32_t)},
                                          {ILLUM_CONST_GBUFFER, offsetof(Constants, gbuffer), sizeof(int32_t)},
                                          {ILLUM_CONST_OUTPUT, offsetof(Constants, output), sizeof(int32_t)},
                                          {ILLUM_CONST_LIGHT_TYPES, offsetof(Constants, lightTypes), sizeof(int32_t)},
                                          {ILLUM_CONST_RASTER_COLOURS, offsetof(Constants, rasterColours), sizeof(VkBool32)},
                                          {ILLUM_CONST_OVERFLOWING_TILES, offsetof(Constants, overflowingTiles), sizeof(VkBool32)},
                                          {ILLUM_CONST_OPAQUE_OCCLUDERS, offsetof(Constants, opaqueOccluders), sizeof(VkBool32)},
                                          {ILLUM_CONST_ENVIRONMENT, offsetof(Constants, environment), sizeof(VkBool32)},
                                          {ILLUM_CONST_STROKES, offsetof(Constants, strokes), sizeof(VkBool32)}};
    // (An entry for a constant a shader does not have, SHADOWS in the plain SPIR-V, is ignored.)
    VkSpecializationInfo specialization{uint32_t(std::size(entries)), entries, sizeof(constants), &constants};

    // The shaders' three builds (shaders/CMakeLists.txt): no rays, ray queries,
    // the BVH in compute. Whitted's rays are in the last two, whose SHADOWS
    // (a constant) may still be off.
    const bool rays = shadows || shading == Shading::Whitted;
    const std::string build = !rays ? "" : context_.rayQueries ? "_shadows" : "_bvh_shadows";
    Compute pipelines;
    if (!perPixel(shading))
        pipelines.lightPoints = createComputePipeline(("light_points" + build + ".comp").c_str(), specialization);
    // Flat and Gouraud cull, cast shadows and loop over the lights in their
    // light pass only; their shading pass is the same whatever the lights,
    // so those keys share one pipeline.
    ComputeKey anyLights{shading, specular, view, Culling::None, gbuffer};
    anyLights.output = output;
    const std::string shadeShader = "shade" + build + ".comp";
    if (!perPixel(shading) && key.tied() != anyLights.tied())
        pipelines.shade = compute(anyLights).shade;
    else
        pipelines.shade = createComputePipeline(shadeShader.c_str(), specialization);
    if (culling == Culling::Tiled && perPixel(shading)) {
        VkPipeline& cull = cull_[size_t(gbuffer)];
        if (!cull) cull = createComputePipeline("cull.comp", specialization);
        pipelines.cull = cull;
        constants.overflowingTiles = VK_TRUE;
        pipelines.shadeOverflowing = createComputePipeline(shadeShader.c_str(), specialization);
    }
    return byKey_[key] = pipelines;
}

void RenderPipelines::createAll(bool culling, GBuffer gbuffer, Output output, uint32_t lightTypes) {
    for (const auto& shading : kShadingNames) {
        // Not Whitted's: its shaders (the rays' builds) take seconds each to
        // compile on lavapipe, which every start of the demo would pay; its
        // first frame compiles them.
        if (shading.value == Shading::Whitted) continue;
        RenderSettings settings;
        settings.shading = shading.value;
        settings.gbuffer = gbuffer;
        const GBuffer layout = layoutOf(settings, materialInputs_);
        this->gbuffer(layout);
        if (rasterInterpolatesColours(settings, materialInputs_)) this->gbuffer(layout, true);
        for (const auto& specular : kSpecularNames)
            for (const auto& view : kViewNames) {
                // The loops over one uniform block of lights: past 1,024 lights (the demo's + key)
                // the first frame compiles the others (made here, they would slow every start).
                ComputeKey key{shading.value, specular.value, view.value, Culling::None, layout};
                key.output = output;
                key.lightTypes = lightTypes;
                compute(key);
                if (culling) {
                    key.culling = Culling::Tiled;
                    compute(key);
                }
            }
    }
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
