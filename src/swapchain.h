// The window's swapchain: chosen format (sRGB where offered), present mode,
// images and views, recreated on resize or when the surface says so.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace illum {

class VulkanContext;

class Swapchain {
public:
    Swapchain(const VulkanContext& context, VkPresentModeKHR wantedMode);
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
    const std::vector<VkImageView>& views() const { return views_; }
    uint32_t minImageCount() const { return minImageCount_; }

private:
    void destroyViews();
    const VulkanContext& context_;
    VkPresentModeKHR wantedMode_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    bool srgb_ = false;
    bool readable_ = false;
    VkExtent2D extent_{0, 0};
    VkPresentModeKHR mode_ = VK_PRESENT_MODE_FIFO_KHR;
    uint32_t minImageCount_ = 2;
    std::vector<VkImage> images_;
    std::vector<VkImageView> views_;
};

const char* presentModeName(VkPresentModeKHR mode);

}  // namespace illum
