// The demo's Dear ImGui panel (Debian's libimgui-dev 1.86, its GLFW and
// Vulkan backends compiled from the sources the package ships). It draws
// over the frame in a render pass of its own.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "demo_state.h"

namespace illum {

class VulkanContext;
class Window;
class Swapchain;

class DemoUi {
public:
    DemoUi(const VulkanContext& context, Window& window, const Swapchain& swapchain);
    ~DemoUi();
    DemoUi(const DemoUi&) = delete;
    DemoUi& operator=(const DemoUi&) = delete;

    void swapchainRecreated(const Swapchain& swapchain);
    bool wantsMouse() const;
    bool wantsKeyboard() const;

    // Lays out the panel for this frame (CPU only); edits go into `state`.
    void build(DemoState& state, const char* deviceName);
    // Draws it onto swapchain image `image`, which must be in
    // TRANSFER_DST_OPTIMAL after transfer writes; leaves it in COLOR_ATTACHMENT_OPTIMAL.
    void record(VkCommandBuffer cmd, uint32_t image, VkExtent2D extent);

private:
    void release();
    void createFramebuffers(const Swapchain& swapchain);
    void destroyFramebuffers();

    const VulkanContext& context_;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    std::vector<VkFramebuffer> framebuffers_;
    bool glfwReady_ = false, vulkanReady_ = false;
};

}  // namespace illum
