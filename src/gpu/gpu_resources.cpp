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

// `site`: the caller's (ILLUM_FAULT_SITE), so that the fault census tells a
// buffer's memory from an image's.
OwnedMemory allocate(const VulkanContext& context, const VkMemoryRequirements& req, MemoryUse use, const char* site,
                     uint32_t* typeOut = nullptr, bool deviceAddress = false) {
    VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, deviceAddress ? &flags : nullptr};
    info.allocationSize = req.size;
    info.memoryTypeIndex = findMemoryType(context, req.memoryTypeBits, use);
    if (typeOut) *typeOut = info.memoryTypeIndex;
    VkDeviceMemory memory;
    VkResult result = allocationFaultDue("vkAllocateMemory", site) ? VK_ERROR_OUT_OF_DEVICE_MEMORY : vkAllocateMemory(context.device, &info, nullptr, &memory);
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        throw Error("out of " + std::string(result == VK_ERROR_OUT_OF_DEVICE_MEMORY ? "GPU" : "host") +
                    " memory allocating " + std::to_string(req.size) + " bytes (try a smaller --size or fewer lights)" +
                    (*injectedFaultName() ? std::string(" [injected: ") + injectedFaultName() + "]" : ""));
    VK_CHECK(result);
    return OwnedMemory(context.device, memory);
}

}  // namespace

Buffer::Buffer(const VulkanContext& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use)
    : size_(std::max<VkDeviceSize>(size, 16)) {
    VkDevice device = context.device;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size_;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer buffer;
    VK_CHECK_CREATE(vkCreateBuffer(device, &info, nullptr, &buffer));
    buffer_ = OwnedBuffer(device, buffer);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, buffer_, &req);
    uint32_t type = 0;
    bool deviceAddress = (usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT) != 0;
    memory_ = allocate(context, req, use, ILLUM_FAULT_SITE, &type, deviceAddress);
    VK_CHECK(vkBindBufferMemory(device, buffer_, memory_, 0));
    if (deviceAddress) {
        VkBufferDeviceAddressInfo address{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
        address.buffer = buffer_;
        address_ = vkGetBufferDeviceAddress(device, &address);
    }
    if (isHostVisible(context, type)) VK_CHECK(vkMapMemory(device, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

Buffer uploadBuffer(const VulkanContext& context, const void* data, size_t bytes,
                    VkBufferUsageFlags usage) {
    Buffer buffer(context, bytes, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::DeviceLocal);
    updateBuffer(context, buffer, data, bytes);
    return buffer;
}

void checkStorageRange(const VulkanContext& context, uint64_t bytes, const std::string& what) {
    if (bytes > context.properties.limits.maxStorageBufferRange)
        throw Error(what + " need " + std::to_string(bytes) + " bytes, over the device's storage buffer limit of " +
                    std::to_string(context.properties.limits.maxStorageBufferRange));
}

void checkTexelCount(const VulkanContext& context, uint64_t texels, const std::string& what) {
    if (texels > context.properties.limits.maxTexelBufferElements)
        throw Error(what + " need " + std::to_string(texels) + " texels, over the device's texel buffer limit of " +
                    std::to_string(context.properties.limits.maxTexelBufferElements));
}

OwnedBufferView texelView(const VulkanContext& context, const Buffer& buffer, VkFormat format) {
    VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    info.buffer = buffer.handle();
    info.format = format;
    info.range = VK_WHOLE_SIZE;
    VkBufferView view;
    VK_CHECK_CREATE(vkCreateBufferView(context.device, &info, nullptr, &view));
    return OwnedBufferView(context.device, view);
}

void updateBuffer(const VulkanContext& context, Buffer& buffer, const void* data, size_t bytes) {
    fillBuffer(context, buffer, bytes, [&](void* destination) { std::memcpy(destination, data, bytes); });
}

void fillBuffer(const VulkanContext& context, Buffer& buffer, size_t bytes,
                const std::function<void(void* destination)>& fill) {
    if (bytes == 0) return;
    if (bytes > buffer.size())
        throw Error("a buffer write of " + std::to_string(bytes) + " bytes into " + std::to_string(buffer.size()));
    if (buffer.mapped()) {  // unified memory (lavapipe, integrated GPUs): no copy needed
        fill(buffer.mapped());
        return;
    }
    Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
    fill(staging.mapped());
    context.submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, staging.handle(), buffer.handle(), 1, &region);
    });
}

Image::Image(const VulkanContext& context, uint32_t width, uint32_t height, VkFormat format,
             VkImageUsageFlags usage, VkImageAspectFlags aspect)
    : format_(format) {
    VkDevice device = context.device;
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
    VkImage image;
    VK_CHECK_CREATE(vkCreateImage(device, &info, nullptr, &image));
    image_ = OwnedImage(device, image);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device, image_, &req);
    memory_ = allocate(context, req, MemoryUse::DeviceLocal, ILLUM_FAULT_SITE);
    VK_CHECK(vkBindImageMemory(device, image_, memory_, 0));
    view_ = createImageView(device, image_, format, aspect);
}

OwnedImageView createImageView(VkDevice device, VkImage image, VkFormat format, VkImageAspectFlags aspect) {
    VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    info.image = image;
    info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    info.format = format;
    info.subresourceRange = {aspect, 0, 1, 0, 1};
    VkImageView view;
    VK_CHECK_CREATE(vkCreateImageView(device, &info, nullptr, &view));
    return OwnedImageView(device, view);
}

}  // namespace illum
