// The window's swapchain: chosen format (sRGB where offered), present mode,
// images and views, recreated on resize or when the surface says so. Or,
// with an X11ShmPresenter, one image of illum's own, which the demo copies
// into a buffer that the presenter shows (copiedToWindow()).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "gpu_resources.h"
#include "named_values.h"
#include "vk_handle.h"
#include "x11_shm_presenter.h"

namespace illum {

class VulkanContext;

class Swapchain {
public:
    // `shm`: null for the Vulkan swapchain.
    Swapchain(const VulkanContext& context, VkPresentModeKHR wantedMode, std::unique_ptr<X11ShmPresenter> shm);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // (Re)creates it for a framebuffer of width x height (the surface may
    // insist on its own extent). Waits for the device first.
    void recreate(uint32_t width, uint32_t height);

    VkSwapchainKHR handle() const { return swapchain_; }
    VkFormat format() const { return format_; }
    bool srgb() const { return srgb_; }
    VkExtent2D extent() const { return extent_; }
    VkPresentModeKHR presentMode() const { return mode_; }
    bool canBeRead() const { return readable_; }  // TRANSFER_SRC usage (screenshots)
    const std::vector<VkImage>& images() const { return images_; }
    VkImageView view(size_t image) const { return shm_ ? copiedImage_.view() : VkImageView(views_[image]); }
    uint32_t minImageCount() const { return minImageCount_; }

    // True where frames reach the window through shared memory: the frame
    // ends with its image copied into a host buffer (no present layout, no
    // semaphores), and showCopied() sends that buffer after the frame's fence.
    bool copiedToWindow() const { return shm_ != nullptr; }
    // The image to draw this frame into; for the Vulkan swapchain, `acquired`
    // is signalled when it may be written.
    VkResult acquire(VkSemaphore acquired, uint32_t& image);
    void showCopied(const uint8_t* pixels) { shm_->show(pixels); }

private:
    const VulkanContext& context_;
    VkPresentModeKHR wantedMode_;
    OwnedSwapchain swapchain_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    bool srgb_ = false;
    bool readable_ = false;
    VkExtent2D extent_{0, 0};
    VkPresentModeKHR mode_ = VK_PRESENT_MODE_FIFO_KHR;
    uint32_t minImageCount_ = 2;
    std::vector<VkImage> images_;
    std::vector<OwnedImageView> views_;  // declared last: they go before the swapchain
    std::unique_ptr<X11ShmPresenter> shm_;
    Image copiedImage_;  // with shm_: the one image
};

}  // namespace illum
