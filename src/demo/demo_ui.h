// The demo's Dear ImGui panel (Debian's libimgui-dev 1.86, its GLFW and
// Vulkan backends compiled from the sources the package ships). It draws
// over the frame in a render pass of its own.
#pragma once

#include <vulkan/vulkan.h>

#include <optional>
#include <vector>

#include "demo_state.h"
#include "vk_handle.h"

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

    // The panel's width in screen units; docked, it takes that much of the
    // window's right side, and panelPixels() of the framebuffer (HiDPI).
    static constexpr float kPanelWidth = 380.0f;
    uint32_t panelPixels() const;

    // Lays out the panel for this frame (CPU only); edits go into `state`.
    // `docked`: fixed at the window's right, full height, beside the views;
    // else it floats over them (a window too narrow for both).
    void build(DemoState& state, const char* deviceName, bool docked);
    // Draws it onto swapchain image `image`, which must be in
    // TRANSFER_DST_OPTIMAL after transfer writes; leaves it in COLOR_ATTACHMENT_OPTIMAL.
    void record(VkCommandBuffer cmd, uint32_t image, VkExtent2D extent);

private:
    // Dear ImGui's context and its two backends, each started by its
    // constructor and shut down by its destructor.
    struct ImguiContext {
        ImguiContext();
        ~ImguiContext();
    };
    struct ImguiGlfwBackend {
        explicit ImguiGlfwBackend(Window& window);
        ~ImguiGlfwBackend();
    };
    struct ImguiVulkanBackend {
        ImguiVulkanBackend(const VulkanContext& context, const Swapchain& swapchain, VkDescriptorPool pool,
                           VkRenderPass renderPass);
        ~ImguiVulkanBackend();
    };

    void createFramebuffers(const Swapchain& swapchain);

    // Declared in the order they are made, so that they go in reverse.
    const VulkanContext& context_;
    OwnedRenderPass renderPass_;
    OwnedDescriptorPool pool_;
    std::vector<OwnedFramebuffer> framebuffers_;
    std::optional<ImguiContext> imgui_;
    std::optional<ImguiGlfwBackend> glfw_;
    std::optional<ImguiVulkanBackend> vulkan_;
};

}  // namespace illum
