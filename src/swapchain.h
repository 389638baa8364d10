// The window's swapchain: chosen format (sRGB where offered), present mode,
// images and views, recreated on resize or when the surface says so.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "named_values.h"
#include "vk_handle.h"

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
    VkImageView view(size_t image) const { return views_[image]; }
    uint32_t minImageCount() const { return minImageCount_; }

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
};

// The present modes the demo can ask for, by name.
inline constexpr NameTable<VkPresentModeKHR, 3> kPresentModeNames{{{VK_PRESENT_MODE_FIFO_KHR, "fifo"},
                                                                    {VK_PRESENT_MODE_MAILBOX_KHR, "mailbox"},
                                                                    {VK_PRESENT_MODE_IMMEDIATE_KHR, "immediate"}}};
const char* presentModeName(VkPresentModeKHR mode);

}  // namespace illum
