// One owning wrapper for every Vulkan handle illum makes. It destroys what it
// holds when it goes or is given another, so an object whose constructor
// throws half-way leaves nothing behind without cleanup code of its own, and
// members go in the reverse order of their declaration.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <type_traits>
#include <utility>

namespace illum {

// Handle: what is owned. Destroy: how it goes, Destroy(parent, handle,
// allocator), or Destroy(handle, allocator) for the roots (instance,
// device), whose Parent is std::nullptr_t. Parent is what it was made from:
// a device, an instance, or a device and a pool (CommandPoolOf).
template <typename Handle, auto Destroy, typename Parent = VkDevice>
class Owned {
    static constexpr bool kRoot = std::is_same_v<Parent, std::nullptr_t>;

public:
    Owned() = default;
    Owned(Parent parent, Handle handle) noexcept : parent_(parent), handle_(handle) {}
    explicit Owned(Handle handle) noexcept
        requires kRoot
        : handle_(handle) {}
    ~Owned() { reset(); }
    Owned(Owned&& other) noexcept : parent_(other.parent_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
    Owned& operator=(Owned&& other) noexcept {
        if (this != &other) {
            reset();
            parent_ = other.parent_;
            handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
        }
        return *this;
    }
    Owned(const Owned&) = delete;
    Owned& operator=(const Owned&) = delete;

    Handle get() const { return handle_; }
    operator Handle() const { return handle_; }
    // For a Vulkan call that takes an array of one.
    const Handle* address() const { return &handle_; }

    void reset() noexcept {
        if (!handle_) return;
        Handle handle = std::exchange(handle_, VK_NULL_HANDLE);
        if constexpr (kRoot)
            Destroy(handle, nullptr);
        else
            Destroy(parent_, handle, nullptr);
    }

private:
    Parent parent_{};
    Handle handle_ = VK_NULL_HANDLE;
};

// The debug messenger's destroy function belongs to an extension, which the
// loader does not export: it is looked up on the instance.
inline void destroyDebugMessenger(VkInstance instance, VkDebugUtilsMessengerEXT messenger,
                                  const VkAllocationCallbacks* allocator) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance, messenger, allocator);
}

// An extension function, found through the device (VK_KHR_acceleration_structure).
inline void destroyAccelerationStructure(VkDevice device, VkAccelerationStructureKHR structure,
                                         const VkAllocationCallbacks* allocator) {
    auto destroy = reinterpret_cast<PFN_vkDestroyAccelerationStructureKHR>(
        vkGetDeviceProcAddr(device, "vkDestroyAccelerationStructureKHR"));
    if (destroy) destroy(device, structure, allocator);
}

using OwnedInstance = Owned<VkInstance, vkDestroyInstance, std::nullptr_t>;
using OwnedDevice = Owned<VkDevice, vkDestroyDevice, std::nullptr_t>;
using OwnedSurface = Owned<VkSurfaceKHR, vkDestroySurfaceKHR, VkInstance>;
using OwnedDebugMessenger = Owned<VkDebugUtilsMessengerEXT, destroyDebugMessenger, VkInstance>;

using OwnedBuffer = Owned<VkBuffer, vkDestroyBuffer>;
using OwnedBufferView = Owned<VkBufferView, vkDestroyBufferView>;
using OwnedImage = Owned<VkImage, vkDestroyImage>;
using OwnedImageView = Owned<VkImageView, vkDestroyImageView>;
using OwnedMemory = Owned<VkDeviceMemory, vkFreeMemory>;
using OwnedCommandPool = Owned<VkCommandPool, vkDestroyCommandPool>;
using OwnedDescriptorPool = Owned<VkDescriptorPool, vkDestroyDescriptorPool>;
using OwnedDescriptorSetLayout = Owned<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using OwnedPipelineLayout = Owned<VkPipelineLayout, vkDestroyPipelineLayout>;
using OwnedPipeline = Owned<VkPipeline, vkDestroyPipeline>;
using OwnedPipelineCache = Owned<VkPipelineCache, vkDestroyPipelineCache>;
using OwnedShaderModule = Owned<VkShaderModule, vkDestroyShaderModule>;
using OwnedQueryPool = Owned<VkQueryPool, vkDestroyQueryPool>;
using OwnedFence = Owned<VkFence, vkDestroyFence>;
using OwnedSemaphore = Owned<VkSemaphore, vkDestroySemaphore>;
using OwnedSwapchain = Owned<VkSwapchainKHR, vkDestroySwapchainKHR>;
using OwnedRenderPass = Owned<VkRenderPass, vkDestroyRenderPass>;
using OwnedFramebuffer = Owned<VkFramebuffer, vkDestroyFramebuffer>;
using OwnedAccelerationStructure = Owned<VkAccelerationStructureKHR, destroyAccelerationStructure>;

// A command buffer goes back to its pool: its "parent" is both.
struct CommandPoolOf {
    VkDevice device = VK_NULL_HANDLE;
    VkCommandPool pool = VK_NULL_HANDLE;
};
inline void freeCommandBuffer(CommandPoolOf owner, VkCommandBuffer cmd, const VkAllocationCallbacks*) {
    vkFreeCommandBuffers(owner.device, owner.pool, 1, &cmd);
}
using OwnedCommandBuffer = Owned<VkCommandBuffer, freeCommandBuffer, CommandPoolOf>;

}  // namespace illum
