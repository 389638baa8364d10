#include "gpu_resources.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "errors.h"
#include "fault_injection.h"
#include "vk_check.h"
#include "vulkan_context.h"

namespace illum {
namespace {

uint32_t findMemoryType(const VulkanContext& context, uint32_t allowedTypes, MemoryUse use) {
    const VkPhysicalDeviceMemoryProperties& props = context.memoryProperties;
    auto find = [&](VkMemoryPropertyFlags wanted) -> int {
        for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
            if ((allowedTypes & (1u << i)) && (props.memoryTypes[i].propertyFlags & wanted) == wanted)
                return int(i);
        return -1;
    };
    constexpr VkMemoryPropertyFlags host =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    int type = -1;
    switch (use) {
        case MemoryUse::DeviceLocal: type = find(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT); break;
        case MemoryUse::Upload: type = find(host); break;
        case MemoryUse::Readback:
            type = find(host | VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
            if (type < 0) type = find(host);
            break;
    }
    if (type < 0) type = find(0);
    if (type < 0) throw Error("no suitable Vulkan memory type");
    return uint32_t(type);
}

bool isHostVisible(const VulkanContext& context, uint32_t type) {
    return context.memoryProperties.memoryTypes[type].propertyFlags &
           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
}

VkDeviceMemory allocate(const VulkanContext& context, const VkMemoryRequirements& req, MemoryUse use,
                        uint32_t* typeOut = nullptr) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = req.size;
    info.memoryTypeIndex = findMemoryType(context, req.memoryTypeBits, use);
    if (typeOut) *typeOut = info.memoryTypeIndex;
    VkDeviceMemory memory;
    VkResult result = allocationFaultDue() ? VK_ERROR_OUT_OF_DEVICE_MEMORY : vkAllocateMemory(context.device, &info, nullptr, &memory);
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        throw Error("out of " + std::string(result == VK_ERROR_OUT_OF_DEVICE_MEMORY ? "GPU" : "host") +
                    " memory allocating " + std::to_string(req.size) + " bytes (try a smaller --size or fewer lights)" +
                    (*injectedFaultName() ? std::string(" [injected: ") + injectedFaultName() + "]" : ""));
    VK_CHECK(result);
    return memory;
}

}  // namespace

Buffer::Buffer(const VulkanContext& context, VkDeviceSize size, VkBufferUsageFlags usage,
               MemoryUse use)
    : device_(context.device), size_(std::max<VkDeviceSize>(size, 16)) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size_;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK_CREATE(vkCreateBuffer(device_, &info, nullptr, &buffer_));
    try {
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device_, buffer_, &req);
        uint32_t type = 0;
        memory_ = allocate(context, req, use, &type);
        VK_CHECK(vkBindBufferMemory(device_, buffer_, memory_, 0));
        if (isHostVisible(context, type)) VK_CHECK(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
    } catch (...) {
        release();
        throw;
    }
}

Buffer::~Buffer() { release(); }

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        release();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        size_ = std::exchange(other.size_, 0);
        mapped_ = std::exchange(other.mapped_, nullptr);
    }
    return *this;
}

void Buffer::release() {
    if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
    if (memory_) vkFreeMemory(device_, memory_, nullptr);  // unmaps too
    buffer_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
    mapped_ = nullptr;
}

Buffer uploadBuffer(const VulkanContext& context, const void* data, size_t bytes,
                    VkBufferUsageFlags usage) {
    Buffer buffer(context, bytes, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::DeviceLocal);
    updateBuffer(context, buffer, data, bytes);
    return buffer;
}

void updateBuffer(const VulkanContext& context, Buffer& buffer, const void* data, size_t bytes) {
    if (bytes == 0) return;
    if (bytes > buffer.size()) throw Error("updateBuffer: " + std::to_string(bytes) + " bytes do not fit");
    if (buffer.mapped()) {  // unified memory (lavapipe, integrated GPUs): no copy needed
        std::memcpy(buffer.mapped(), data, bytes);
        return;
    }
    Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
    std::memcpy(staging.mapped(), data, bytes);
    context.submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, staging.handle(), buffer.handle(), 1, &region);
    });
}

Image::Image(const VulkanContext& context, uint32_t width, uint32_t height, VkFormat format,
             VkImageUsageFlags usage, VkImageAspectFlags aspect)
    : device_(context.device), format_(format) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VK_CHECK_CREATE(vkCreateImage(device_, &info, nullptr, &image_));
    try {
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(device_, image_, &req);
        memory_ = allocate(context, req, MemoryUse::DeviceLocal);
        VK_CHECK(vkBindImageMemory(device_, image_, memory_, 0));
        VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        viewInfo.image = image_;
        viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
        viewInfo.format = format;
        viewInfo.subresourceRange = {aspect, 0, 1, 0, 1};
        VK_CHECK_CREATE(vkCreateImageView(device_, &viewInfo, nullptr, &view_));
    } catch (...) {
        release();
        throw;
    }
}

Image::~Image() { release(); }

Image& Image::operator=(Image&& other) noexcept {
    if (this != &other) {
        release();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        image_ = std::exchange(other.image_, VK_NULL_HANDLE);
        view_ = std::exchange(other.view_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        format_ = other.format_;
    }
    return *this;
}

void Image::release() {
    if (view_) vkDestroyImageView(device_, view_, nullptr);
    if (image_) vkDestroyImage(device_, image_, nullptr);
    if (memory_) vkFreeMemory(device_, memory_, nullptr);
    view_ = VK_NULL_HANDLE;
    image_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
}

}  // namespace illum
