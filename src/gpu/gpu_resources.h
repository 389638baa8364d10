// Buffers and images with their memory. Each owns its Vulkan handles
// (vk_handle.h), so an exception half-way through a render leaves nothing
// allocated.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "vk_handle.h"

namespace illum {

class VulkanContext;

enum class MemoryUse {
    DeviceLocal,  // GPU only; filled through a staging copy
    Upload,       // host-visible, written by the CPU
    Readback,     // host-visible, read by the CPU
};

class Buffer {
public:
    Buffer() = default;
    // Size 0 is allowed and allocates a small buffer: every descriptor binding
    // needs a buffer, also for an empty list.
    Buffer(const VulkanContext& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);
    Buffer(Buffer&& other) noexcept { *this = std::move(other); }
    Buffer& operator=(Buffer&& other) noexcept {
        buffer_ = std::move(other.buffer_);  // before the memory it is bound to
        memory_ = std::move(other.memory_);
        size_ = std::exchange(other.size_, 0);
        mapped_ = std::exchange(other.mapped_, nullptr);
        address_ = std::exchange(other.address_, 0);
        return *this;
    }

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    // Host-visible buffers stay mapped; nullptr for device-local ones.
    void* mapped() const { return mapped_; }
    // Made with VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT: its device address; else 0.
    VkDeviceAddress address() const { return address_; }

private:
    // The buffer goes first, then its memory (which unmaps it).
    OwnedMemory memory_;
    OwnedBuffer buffer_;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
    VkDeviceAddress address_ = 0;
};

// A device-local buffer holding `bytes` (copied through a staging buffer
// unless the memory is host-visible anyway).
Buffer uploadBuffer(const VulkanContext& context, const void* data, size_t bytes,
                    VkBufferUsageFlags usage);

template <typename T>
Buffer uploadBuffer(const VulkanContext& context, const std::vector<T>& data, VkBufferUsageFlags usage) {
    return uploadBuffer(context, data.data(), data.size() * sizeof(T), usage);
}

// Throws Error "<what> need N bytes, over the device's storage buffer limit
// of M" when one storage buffer cannot hold `bytes`.
void checkStorageRange(const VulkanContext& context, uint64_t bytes, const std::string& what);
// Likewise "<what> need N texels, over the device's texel buffer limit of M"
// for a texel-buffer view of `texels` elements.
void checkTexelCount(const VulkanContext& context, uint64_t texels, const std::string& what);

// A view of all of `buffer` as texels of `format`, for a texel-buffer
// descriptor (the buffer must have the matching usage and outlive the view).
OwnedBufferView texelView(const VulkanContext& context, const Buffer& buffer, VkFormat format);

// Writes `bytes` into the start of `buffer`: directly when it is mapped, else
// through a staging copy (waits for it). The buffer must not be in use.
void updateBuffer(const VulkanContext& context, Buffer& buffer, const void* data, size_t bytes);
// The same, with `fill` writing the bytes where they go: into the buffer's
// own memory when it is mapped, else into the staging buffer's.
void fillBuffer(const VulkanContext& context, Buffer& buffer, size_t bytes,
                const std::function<void(void* destination)>& fill);

class Image {
public:
    Image() = default;
    Image(const VulkanContext& context, uint32_t width, uint32_t height, VkFormat format,
          VkImageUsageFlags usage, VkImageAspectFlags aspect);
    Image(Image&& other) noexcept { *this = std::move(other); }
    Image& operator=(Image&& other) noexcept {
        view_ = std::move(other.view_);  // the view, the image, then its memory
        image_ = std::move(other.image_);
        memory_ = std::move(other.memory_);
        format_ = other.format_;
        return *this;
    }

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    VkFormat format() const { return format_; }

private:
    OwnedMemory memory_;
    OwnedImage image_;
    OwnedImageView view_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
};

// A 2D view of one mip level and layer of `image` (ours or a swapchain's).
OwnedImageView createImageView(VkDevice device, VkImage image, VkFormat format, VkImageAspectFlags aspect);

}  // namespace illum
