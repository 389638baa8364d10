// One frame: the views shaded and put into the swapchain's image (copied
// or blitted), the panel drawn over them, the image read back for a
// screenshot or the shared-memory presenter, submitted and presented.
#include <cstdio>
#include <cstring>

#include <unistd.h>

#include "demo_loop.h"
#include "fault_injection.h"
#include "gpu_barriers.h"
#include "image_output.h"
#include "vk_check.h"

namespace illum {

namespace {

void barrier(VkCommandBuffer cmd, VkImage image, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
             VkImageLayout oldLayout, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess, VkImageLayout newLayout) {
    imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, srcStage, srcAccess, oldLayout, dstStage, dstAccess, newLayout);
}

}  // namespace

FrameSync::FrameSync(const VulkanContext& c) : context(c) {
    acquired = semaphore();
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence;
    VK_CHECK_CREATE(vkCreateFence(c.device, &fi, nullptr, &fence));
    done = OwnedFence(c.device, fence);
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = c.commandPool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VkCommandBuffer allocated;
    VK_CHECK_CREATE(vkAllocateCommandBuffers(c.device, &ai, &allocated));
    cmd = OwnedCommandBuffer({c.device, c.commandPool}, allocated);
}

OwnedSemaphore FrameSync::semaphore() const {
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore s;
    VK_CHECK_CREATE(vkCreateSemaphore(context.device, &si, nullptr, &s));
    return OwnedSemaphore(context.device, s);
}

bool Demo::drawFrame(const std::string& screenshot) {
    auto started = std::chrono::steady_clock::now();
    // Before this frame's choice (shownChoice), so that a failure stops the frame.
    if (compiler_) compiler_->frameStarts();
    update();
    const uint32_t docked = dockedPanelPixels();
    if (ui_ && state_.showUi) ui_->build(state_, context_.chosenDevice().name.c_str(), docked > 0);

    uint32_t image = 0;
    VkResult acquired = swapchain_.acquire(sync_.acquired, image);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        sync_.renewAcquired();
        recreateSwapchain();
        return false;
    }
    if (acquired != VK_SUBOPTIMAL_KHR) VK_CHECK(acquired);

    VkExtent2D extent = swapchain_.extent(), shaded = shadedSize();
    const uint32_t panels = this->panels();
    RenderSettings settings{shaded.width,  shaded.height,  state_.shading,           state_.specular,
                            state_.view,   state_.culling, command_.settings.gbuffer, frameOutput()};
    settings.depth = state_.depth;
    settings.tone = state_.tone;
    const Choice shown = shownChoice(settings, !screenshot.empty());
    settings.shading = shown.shading;
    settings.specular = shown.specular;
    settings.view = shown.view;
    settings.culling = shown.culling;
    if (!compiler_) prepareFirstFrame(settings);
    // Split, the frame is prepared for every method's panel: Whitted's needs
    // all that Phong's does, and its rays.
    if (state_.split) settings.shading = Shading::Whitted;
    state_.shadedWidth = shaded.width;
    state_.shadedHeight = shaded.height;
    renderer_.prepareFrame(settings);

    VkCommandBuffer cmd = sync_.cmd;
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    VkImage target = swapchain_.images()[image];
    barrier(cmd, target, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0, VK_IMAGE_LAYOUT_UNDEFINED,
            VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
            VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    if (docked) {  // the docked panel's strip: no view is blitted there, the panel draws over it
        VkClearColorValue black{};
        VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &all);
        barrier(cmd, target, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    }
    for (uint32_t p = 0; p < panels; ++p) {
        if (state_.split) settings.shading = kSplitMethods[p];
        renderer_.recordFrame(cmd, settings, p);
        const uint32_t views = viewsWidth();
        if (settings.output != Output::Linear) {  // the window's bytes, at its size (frameOutput)
            VkImageCopy region{};
            region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.dstSubresource = region.srcSubresource;
            region.dstOffset = {int32_t(views * p / panels), 0, 0};
            region.extent = {settings.width, settings.height, 1};
            vkCmdCopyImage(cmd, renderer_.displayImage(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
            continue;
        }
        // Panels tile the width exactly; a full-size panel is copied as is (NEAREST), a
        // scaled one filtered (LINEAR, in linear light, where the device can).
        VkImageBlit region{};
        region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.srcOffsets[1] = {int32_t(settings.width), int32_t(settings.height), 1};
        region.dstSubresource = region.srcSubresource;
        region.dstOffsets[0] = {int32_t(views * p / panels), 0, 0};
        region.dstOffsets[1] = {int32_t(views * (p + 1) / panels), int32_t(extent.height), 1};
        bool filtered = linearUpscale_ && (shaded.width != viewSize().width || shaded.height != viewSize().height);
        vkCmdBlitImage(cmd, renderer_.colourImage(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region,
                       filtered ? VK_FILTER_LINEAR : VK_FILTER_NEAREST);
    }
    VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    VkPipelineStageFlags2 lastStage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    VkAccessFlags2 lastAccess = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    if (ui_ && state_.showUi) {
        ui_->record(cmd, image, extent);
        layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        lastStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
        lastAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    }
    bool capture = !screenshot.empty();
    if (capture && !swapchain_.canBeRead()) {
        std::fprintf(stderr, "illum: this window's images cannot be read back; no screenshot\n");
        capture = false;
    }
    const bool copied = swapchain_.copiedToWindow();  // then the frame's bytes go to the window from readback_
    if (capture || copied) {
        size_t bytes = size_t(extent.width) * extent.height * 4;
        if (!readback_ || readback_->size() < bytes)
            readback_ = std::make_unique<Buffer>(context_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
        barrier(cmd, target, lastStage, lastAccess, layout, VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        VkBufferImageCopy copy{};
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        copy.imageExtent = {extent.width, extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_->handle(), 1, &copy);
        layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        lastStage = VK_PIPELINE_STAGE_2_COPY_BIT;
        lastAccess = 0;
    }
    if (!copied)
        barrier(cmd, target, lastStage, lastAccess, layout, VK_PIPELINE_STAGE_2_NONE, 0, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    VK_CHECK(vkEndCommandBuffer(cmd));

    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = sync_.acquired;
    wait.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = sync_.rendered[image];
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = copied ? 0 : 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    submit.signalSemaphoreInfoCount = copied ? 0 : 1;
    submit.pSignalSemaphoreInfos = &signal;
    VK_CHECK(vkResetFences(context_.device, 1, sync_.done.address()));
    VK_CHECK_SUBMIT(vkQueueSubmit2(context_.queue, 1, &submit, sync_.done));

    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = sync_.rendered[image].address();
    VkSwapchainKHR swapchain = swapchain_.handle();
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain;
    present.pImageIndices = &image;
    VkResult presented = copied ? VK_SUCCESS : vkQueuePresentKHR(context_.queue, &present);
    VK_CHECK(vkWaitForFences(context_.device, 1, sync_.done.address(), VK_TRUE, UINT64_MAX));
    if (copied) swapchain_.showCopied(static_cast<const uint8_t*>(readback_->mapped()));
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR || acquired == VK_SUBOPTIMAL_KHR)
        recreateSwapchain();
    else
        VK_CHECK(presented);

    if (capture) saveScreenshot(screenshot, extent);
    recordStatistics(panels, started);
    adjustScale();
    if (!compiler_) {
        // After the first frame, the other polygon methods', terms' and views',
        // a set each, so that a choice a frame asks for waits for one at most.
        compiler_ = std::make_unique<BackgroundCompiler>(renderer_, faultPointsCounted()
                                                                        ? BackgroundCompiler::Where::FramesThread
                                                                        : BackgroundCompiler::Where::OwnThread);
        for (RenderSettings frame : Renderer::everyPolygonMethod(false, command_.settings.gbuffer, frameOutput())) {
            frame.width = shaded.width;
            frame.height = shaded.height;
            compiler_->request(renderer_.pipelinesFor({frame}));
        }
    }
    return true;
}

std::vector<RenderSettings> Demo::panelSettings(const RenderSettings& frame) const {
    if (!state_.split) return {frame};
    std::vector<RenderSettings> panels;
    for (Shading method : kSplitMethods) {
        panels.push_back(frame);
        panels.back().shading = method;
    }
    return panels;
}

void Demo::prepareFirstFrame(const RenderSettings& frame) {
    const bool terminal = isatty(fileno(stderr));
    const auto start = std::chrono::steady_clock::now();
    bool shown = false;
    renderer_.preparePipelines(renderer_.pipelinesFor(panelSettings(frame)), nullptr, [&](size_t done, size_t total) {
        if (!terminal || std::chrono::steady_clock::now() - start < std::chrono::milliseconds(500)) return;
        std::fprintf(stderr, "\r\033[Killum: compiling %zu/%zu pipelines for the first frame", done, total);
        shown = true;
    });
    if (shown) std::fputc('\n', stderr);
}

Demo::Choice Demo::shownChoice(const RenderSettings& frame, bool screenshot) {
    const Choice wanted{frame.shading, frame.specular, frame.view, frame.culling};
    if (compiler_) compiler_->rethrowFailure();
    if (compiler_ && shown_ && !screenshot && !state_.split) {
        const Renderer::PipelineSet set = renderer_.pipelinesFor(panelSettings(frame));
        if (!renderer_.pipelinesReady(set)) {
            if (requested_ != wanted) {
                compiler_->request(set, true);
                requested_ = wanted;
            }
            state_.compiling = std::string("compiling ") + shadingName(wanted.shading) + ", " +
                               specularName(wanted.specular) + " specular, " + viewName(wanted.view) +
                               (wanted.culling == Culling::Tiled ? ", tiled" : "") + "...";
            return *shown_;
        }
    }
    state_.compiling.clear();
    shown_ = wanted;
    return wanted;
}

void Demo::saveScreenshot(const std::string& path, VkExtent2D extent) {
    size_t pixels = size_t(extent.width) * extent.height;
    std::vector<uint8_t> rgba(pixels * 4);
    std::memcpy(rgba.data(), readback_->mapped(), rgba.size());
    VkFormat f = swapchain_.format();
    if (f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_B8G8R8A8_UNORM)
        for (size_t i = 0; i < pixels; ++i) std::swap(rgba[4 * i], rgba[4 * i + 2]);
    for (size_t i = 0; i < pixels; ++i) rgba[4 * i + 3] = 255;
    writePng(path, extent.width, extent.height, rgba);
    std::fprintf(stderr, "illum: saved %s\n", path.c_str());
}

}  // namespace illum
