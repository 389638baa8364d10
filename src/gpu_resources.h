// Buffers and images with their memory. Each owns its Vulkan handles and
// frees them when it goes, so an exception half-way through a render leaves
// nothing allocated.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>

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
    ~Buffer();
    Buffer(Buffer&& other) noexcept { *this = static_cast<Buffer&&>(other); }
    Buffer& operator=(Buffer&& other) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    // Host-visible buffers stay mapped; nullptr for device-local ones.
    void* mapped() const { return mapped_; }

private:
    void release();
    VkDevice device_ = VK_NULL_HANDLE;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
};

// A device-local buffer holding `bytes` (copied through a staging buffer
// unless the memory is host-visible anyway).
Buffer uploadBuffer(const VulkanContext& context, const void* data, size_t bytes,
                    VkBufferUsageFlags usage);

// Writes `bytes` into the start of `buffer`: directly when it is mapped, else
// through a staging copy (waits for it). The buffer must not be in use.
void updateBuffer(const VulkanContext& context, Buffer& buffer, const void* data, size_t bytes);

class Image {
public:
    Image() = default;
    Image(const VulkanContext& context, uint32_t width, uint32_t height, VkFormat format,
          VkImageUsageFlags usage, VkImageAspectFlags aspect);
    ~Image();
    Image(Image&& other) noexcept { *this = static_cast<Image&&>(other); }
    Image& operator=(Image&& other) noexcept;
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    VkFormat format() const { return format_; }

private:
    void release();
    VkDevice device_ = VK_NULL_HANDLE;
    VkImage image_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
};

}  // namespace illum
