#include "swapchain.h"

#include <algorithm>
#include <cstdio>

#include "demo_command.h"
#include "errors.h"
#include "gpu_resources.h"
#include "vk_check.h"
#include "vulkan_context.h"

namespace illum {

Swapchain::Swapchain(const VulkanContext& context, VkPresentModeKHR wantedMode, std::unique_ptr<X11ShmPresenter> shm)
    : context_(context), wantedMode_(wantedMode), shm_(std::move(shm)) {}

// The members go after this, and the last frame may still use them.
Swapchain::~Swapchain() { vkDeviceWaitIdle(context_.device); }

VkResult Swapchain::acquire(VkSemaphore acquired, uint32_t& image) {
    image = 0;
    if (shm_) return VK_SUCCESS;
    return vkAcquireNextImageKHR(context_.device, swapchain_, UINT64_MAX, acquired, VK_NULL_HANDLE, &image);
}

void Swapchain::recreate(uint32_t width, uint32_t height) {
    if (shm_) {
        // The window's own size; sRGB bytes, as the X server shows them. No
        // mode paces these frames, as none paces Mesa's software swapchain on such a server.
        VK_CHECK(vkDeviceWaitIdle(context_.device));
        extent_ = {width, height};
        format_ = VK_FORMAT_B8G8R8A8_SRGB;
        srgb_ = readable_ = true;
        mode_ = VK_PRESENT_MODE_IMMEDIATE_KHR;
        copiedImage_ = Image(context_, width, height, format_,
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT);
        images_ = {copiedImage_.handle()};
        shm_->resize(width, height);
        return;
    }
    VkPhysicalDevice gpu = context_.physicalDevice;
    VkSurfaceKHR surface = context_.surface;
    VK_CHECK(vkDeviceWaitIdle(context_.device));

    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, surface, &caps));
    uint32_t count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface, &count, formats.data()));
    if (formats.empty()) throw Error("the window offers no surface format");
    // sRGB where offered: the hardware encodes the linear image on the way in.
    VkSurfaceFormatKHR chosen = formats.front();
    srgb_ = false;
    for (const VkSurfaceFormatKHR& f : formats)
        if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
            chosen = f;
            srgb_ = true;
            break;
        }
    if (!srgb_ && swapchain_ == VK_NULL_HANDLE)
        std::fprintf(stderr, "illum: the window offers no sRGB format: colours are shown as linear values\n");
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(gpu, chosen.format, &props);
    if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT))
        throw Error("the window's format cannot be blitted to on this device");

    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface, &count, nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface, &count, modes.data()));
    mode_ = VK_PRESENT_MODE_FIFO_KHR;  // always supported
    if (std::find(modes.begin(), modes.end(), wantedMode_) != modes.end()) mode_ = wantedMode_;
    else if (swapchain_ == VK_NULL_HANDLE && wantedMode_ != mode_)
        std::fprintf(stderr, "illum: present mode %s is not offered here; using fifo\n", presentModeName(wantedMode_));

    if (caps.currentExtent.width != UINT32_MAX) {
        extent_ = caps.currentExtent;
    } else {
        extent_.width = std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent_.height = std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    minImageCount_ = caps.minImageCount + 1;
    if (caps.maxImageCount > 0) minImageCount_ = std::min(minImageCount_, caps.maxImageCount);
    readable_ = caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    info.minImageCount = minImageCount_;
    info.imageFormat = chosen.format;
    info.imageColorSpace = chosen.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                      (readable_ ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
    info.presentMode = mode_;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_;
    VkSwapchainKHR created;
    VK_CHECK_CREATE(vkCreateSwapchainKHR(context_.device, &info, nullptr, &created));
    views_.clear();
    swapchain_ = OwnedSwapchain(context_.device, created);  // the old one goes now
    format_ = chosen.format;

    VK_CHECK(vkGetSwapchainImagesKHR(context_.device, swapchain_, &count, nullptr));
    images_.resize(count);
    VK_CHECK(vkGetSwapchainImagesKHR(context_.device, swapchain_, &count, images_.data()));
    for (VkImage image : images_) views_.push_back(createImageView(context_.device, image, format_, VK_IMAGE_ASPECT_COLOR_BIT));
}

}  // namespace illum
