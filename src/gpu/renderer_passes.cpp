// Renderer::recordFrame: the frame's passes as commands, one function per
// pass, with the barriers between them and a timestamp after each.
#include <algorithm>
#include <string>

#include "errors.h"
#include "gpu_barriers.h"
#include "renderer.h"
#include "vk_check.h"

namespace illum {
namespace {

// Which lights a dispatch visits (bindings.glsl's push constant).
void pushLightPass(VkCommandBuffer cmd, VkPipelineLayout layout, uint32_t lights, uint32_t pass, uint32_t passes) {
    uint32_t first = pass * ILLUM_UNIFORM_LIGHTS;
    uint32_t flags = (pass == 0 ? ILLUM_PASS_FIRST : 0u) | (pass + 1 == passes ? ILLUM_PASS_LAST : 0u);
    glm::uvec4 lightPass(first, std::min(lights, first + ILLUM_UNIFORM_LIGHTS), flags, 0u);
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(lightPass), &lightPass);
}

}  // namespace

void Renderer::recordFrame(VkCommandBuffer cmd, const RenderSettings& settings, uint32_t panel) {
    if (panel >= kMaxPanels) throw Error("at most " + std::to_string(kMaxPanels) + " panels per frame");
    if (settings.width != target_.width || settings.height != target_.height)
        throw Error("recordFrame: prepareFrame was not called for this size");
    const GBuffer layout = gbufferLayout(settings);
    const RenderPipelines::Compute& pipelines = pipelines_.compute(computeKey(settings));
    if (settings.output != Output::Linear && !target_.displayed)
        throw Error("recordFrame: prepareFrame was not called for a display output");
    const bool attributes = layout == GBuffer::Attributes;
    if (attributes && !target_.attributes) throw Error("recordFrame: prepareFrame was not called for the attributes layout");
    const bool rasterColours = rasterInterpolatesColours(settings, pipelines_.materialInputs());
    VkPipeline gbuffer = pipelines_.gbuffer(layout, rasterColours);
    passesRun_[panel] = {pipelines.lightPoints != VK_NULL_HANDLE, pipelines.cull != VK_NULL_HANDLE};
    if (queries_) vkCmdResetQueryPool(cmd, queries_, panel * kTimestampCount, kTimestampCount);
    // Orders this frame after everything an earlier frame (or panel) did with the same resources.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
    timestamp(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, panel, kStart);
    const bool whitted = settings.shading == Shading::Whitted;
    if (panel == 0) raysCounted_ = false;
    if (whitted) {
        raysCounted_ = true;
        vkCmdFillBuffer(cmd, rayCounts_.handle(), 0, VK_WHOLE_SIZE, 0);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    }

    // The light points first: they read no G-buffer, and the raster pass may
    // interpolate what they make (rasterColours).
    bindLightBlock(cmd, 0);
    pushLightPass(cmd, pipelines_.computeLayout(), lights_.count(), 0, 1);
    if (pipelines.lightPoints) recordLightPointsPass(cmd, settings, pipelines.lightPoints);
    timestamp(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, panel, kAfterLightPoints);

    const uint32_t targets = gbufferTargets(layout, rasterColours);
    // The points' and the lines' pipelines, where the scene has them.
    const std::array<VkPipeline, 2> strokes = {
        pointCount_ ? pipelines_.strokes(StrokeKind::Points, layout, rasterColours) : VK_NULL_HANDLE,
        lineCount_ ? pipelines_.strokes(StrokeKind::Lines, layout, rasterColours) : VK_NULL_HANDLE};
    recordGbufferPass(cmd, settings, gbuffer, strokes, targets);

    const std::array<const Image*, 3> images = target_.gbufferImages();
    for (uint32_t i = 0; i < images.size(); ++i) {
        const Image* image = images[i];
        // The targets this layout does not write are bound but neither written nor read.
        const bool written = i < targets;
        imageBarrier(cmd, image->handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                     written ? VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT : VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                     written ? VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT : 0,
                     written ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL);
    }
    // The output images: the one settings.output names is written, the other only bound.
    for (const Image* image : {&target_.colour, &target_.display})
        imageBarrier(cmd, image->handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                     VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL);
    // After the barriers: lavapipe may finish rasterising only there, which
    // belongs to the G-buffer's time, not to the cull pass's (0 where none runs).
    timestamp(cmd, VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT, panel, kAfterGbuffer);
    if (pipelines.cull) recordCullPass(cmd, pipelines.cull);
    timestamp(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, panel, kAfterCull);
    recordShadePasses(cmd, settings, pipelines);
    timestamp(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, panel, kAfterShade);
    if (whitted)
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);

    // The images end ready to be copied or blitted: readback (render()) or the window (demo).
    for (const Image* image : {&target_.colour, &target_.display})
        imageBarrier(cmd, image->handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    imageBarrier(cmd, target_.visibility.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                 VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
}

void Renderer::timestamp(VkCommandBuffer cmd, VkPipelineStageFlags2 stage, uint32_t panel, Timestamp which) const {
    if (!queries_) return;
    vkCmdWriteTimestamp2(cmd, stage, queries_, panel * kTimestampCount + which);
    // DriverQuirks::barrierAfterTimestamp: an execution dependency only, so
    // that lavapipe writes this timestamp before the next pass runs.
    if (context_.quirks.barrierAfterTimestamp) memoryBarrier(cmd, stage, 0, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0);
}

// The nearest triangle's id per pixel; under the attributes layout, also its
// position and normal, or Gouraud's colour (gbufferTargets).
void Renderer::recordGbufferPass(VkCommandBuffer cmd, const RenderSettings& settings, VkPipeline pipeline,
                                 const std::array<VkPipeline, 2>& strokes, uint32_t targets) const {
    const uint32_t width = settings.width, height = settings.height;
    const std::array<const Image*, 3> images = target_.gbufferImages();
    std::array<VkRenderingAttachmentInfo, 3> colour{};
    for (uint32_t i = 0; i < targets; ++i) {
        imageBarrier(cmd, images[i]->handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                     VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        colour[i] = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        colour[i].imageView = images[i]->view();
        colour[i].imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        // Only the id's 0 (background) is read where nothing was drawn; the attributes need no clear.
        colour[i].loadOp = i == 0 ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        colour[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    }
    imageBarrier(cmd, target_.depth.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                 VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target_.depth.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil.depth = 0.0f;  // the far plane, under reversed depth
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {width, height}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = targets;
    rendering.pColorAttachments = colour.data();
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);
    if (indexCount_ + pointCount_ + lineCount_ > 0) {
        VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
        VkRect2D scissor{{0, 0}, {width, height}};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        // The material bindings, for the fragments' alpha and side tests; the
        // dynamic offset of the uniform lights, which this pass does not read, is 0.
        VkDescriptorSet set = pipelines_.descriptorSet();
        uint32_t noOffset = 0;
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.gbufferLayout(), 0, 1, &set, 1, &noOffset);
        GbufferPushConstants push;
        push.viewProjection = viewProjection_;
        push.backColours = backFaceSums_ ? 2u * vertexCount_ : 0u;
        vkCmdPushConstants(cmd, pipelines_.gbufferLayout(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
        VkDeviceSize offset = 0;
        VkBuffer vertexBuffer = scene_.vertices.handle();
        vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
        vkCmdBindIndexBuffer(cmd, scene_.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
        if (indexCount_ > 0) vkCmdDrawIndexed(cmd, indexCount_, 1, 0, 0, 0);
        // The points, then the lines, after the triangles in the index buffer (scene_buffers.cpp).
        uint32_t first = indexCount_;
        for (StrokeKind kind : {StrokeKind::Points, StrokeKind::Lines}) {
            const bool points = kind == StrokeKind::Points;
            const uint32_t count = points ? pointCount_ : 2 * lineCount_;
            if (count == 0) continue;
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, strokes[points ? 0 : 1]);
            push.strokeId = points ? ILLUM_ID_POINT : ILLUM_ID_LINE;
            vkCmdPushConstants(cmd, pipelines_.gbufferLayout(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
            vkCmdDrawIndexed(cmd, count, 1, first, 0, 0);
            first += count;
        }
    }
    vkCmdEndRendering(cmd);
}

// The uniform-buffer lights of shading pass p start at block p (a dynamic
// offset); every pass but the shading ones reads block 0.
void Renderer::bindLightBlock(VkCommandBuffer cmd, uint32_t pass) const {
    uint32_t offset = uint32_t(pass * LightBuffers::kUniformBlockBytes);
    VkDescriptorSet set = pipelines_.descriptorSet();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines_.computeLayout(), 0, 1, &set, 1, &offset);
}

// The lights per face (flat) or per vertex (Gouraud).
void Renderer::recordLightPointsPass(VkCommandBuffer cmd, const RenderSettings& settings, VkPipeline pipeline) const {
    uint32_t points = settings.shading == Shading::Flat ? indexCount_ / 3 : vertexCount_;
    uint32_t groups = (points + ILLUM_POINTS_GROUP - 1) / ILLUM_POINTS_GROUP;
    uint32_t maxX = context_.properties.limits.maxComputeWorkGroupCount[0];
    uint32_t groupsX = std::min(groups, maxX), groupsY = (groups + groupsX - 1) / std::max(groupsX, 1u);
    if (groups > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        vkCmdDispatch(cmd, groupsX, groupsY, 1);
        if (settings.shading == Shading::Gouraud && backFaceSums_) {
            // The same vertices' flipped normals, into pointLighting's second half
            // (a barrier: both dispatches write the one buffer).
            memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
            glm::uvec4 lightPass(0u, lights_.count(), ILLUM_PASS_BACK_FACES, 0u);
            vkCmdPushConstants(cmd, pipelines_.computeLayout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(lightPass), &lightPass);
            vkCmdDispatch(cmd, groupsX, groupsY, 1);
        }
    }
    // Read by the shading pass, or by the raster pass's vertices (rasterColours).
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

// Each screen tile's list of the lights that reach it, and the list of the
// tiles whose lists overflowed, with the dispatch over them (shared_types.h).
void Renderer::recordCullPass(VkCommandBuffer cmd, VkPipeline pipeline) const {
    // No overflowing tile yet: a dispatch of ILLUM_SHADE_GROUPS_PER_TILE x 0 x 0 groups.
    const glm::uvec4 noTiles(ILLUM_SHADE_GROUPS_PER_TILE, 0u, 0u, 0u);
    vkCmdUpdateBuffer(cmd, overflowingTiles_.handle(), 0, sizeof(noTiles), &noTiles);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    vkCmdDispatch(cmd, tilesX_, tilesY_, 1);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_HOST_READ_BIT);
}

// Per pixel. Phong's plain loop reads its lights from the uniform buffer, one
// block a pass, and passes the sums on to the next pass in partialSums_.
// Tiled Phong shades the overflowing tiles in a dispatch of their own.
void Renderer::recordShadePasses(VkCommandBuffer cmd, const RenderSettings& settings,
                                 const RenderPipelines::Compute& pipelines) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines.shade);
    const uint32_t passes = shadePasses(settings);
    for (uint32_t pass = 0; pass < passes; ++pass) {
        if (pass > 0) {
            memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
            bindLightBlock(cmd, pass);
        }
        pushLightPass(cmd, pipelines_.computeLayout(), lights_.count(), pass, passes);
        vkCmdDispatch(cmd, (settings.width + ILLUM_SHADE_GROUP_X - 1) / ILLUM_SHADE_GROUP_X,
                      (settings.height + ILLUM_SHADE_GROUP_Y - 1) / ILLUM_SHADE_GROUP_Y, 1);
    }
    if (!pipelines.shadeOverflowing) return;
    // The two write other pixels of one image, which a barrier tells synchronization validation.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines.shadeOverflowing);
    vkCmdDispatchIndirect(cmd, overflowingTiles_.handle(), 0);
}

PassTimes Renderer::passTimes(uint32_t panel) const {
    PassTimes times;
    if (!queries_) return times;
    std::array<uint64_t, kTimestampCount> ticks{};
    VK_CHECK(vkGetQueryPoolResults(context_.device, queries_, panel * kTimestampCount, kTimestampCount, sizeof(ticks),
                                   ticks.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    double msPerTick = context_.properties.limits.timestampPeriod * 1e-6;
    auto span = [&](Timestamp a, Timestamp b) { return double(ticks[b] - ticks[a]) * msPerTick; };
    // A pass that did not run is 0, not the few microseconds between its timestamps.
    times.lightPoints = passesRun_[panel].lightPoints ? span(kStart, kAfterLightPoints) : 0.0;
    times.gbuffer = span(kAfterLightPoints, kAfterGbuffer);
    times.cull = passesRun_[panel].cull ? span(kAfterGbuffer, kAfterCull) : 0.0;
    times.shade = span(kAfterCull, kAfterShade);
    times.total = span(kStart, kAfterShade);
    return times;
}

}  // namespace illum
