// The Vulkan instance, the debug messenger, device selection and the one
// queue illum uses. Created in the constructor; the handles are owned
// (vk_handle.h) and go in the reverse order of their declaration.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "device_report.h"
#include "driver_quirks.h"
#include "pipeline_cache.h"
#include "render_settings.h"
#include "vk_handle.h"

namespace illum {

struct ContextOptions {
    bool validation = false;  // VK_LAYER_KHRONOS_validation, synchronization validation included
    std::string device;       // "" picks the best; else an index or part of a device name
    RayPath rays = RayPath::Auto;  // how shadow rays are cast (render_settings.h)
    // For a window: the instance extensions the window system needs, and a
    // function that makes the surface once the instance exists. The device
    // must then present to that surface and have VK_KHR_swapchain.
    std::vector<std::string> instanceExtensions;
    std::function<VkSurfaceKHR(VkInstance)> createSurface;
    // The pipelines' cache on disk (pipeline_cache.h); false: --no-pipeline-cache.
    bool pipelineCache = true;
};

// Messages the debug messenger has reported (warnings and errors) in this
// process, for every context: tests assert it stays at zero.
uint32_t validationMessageCount();

class VulkanContext {
public:
    explicit VulkanContext(const ContextOptions& options);
    ~VulkanContext();
    VulkanContext(const VulkanContext&) = delete;
    VulkanContext& operator=(const VulkanContext&) = delete;

    // Every physical device with the reason it can or cannot run illum.
    const std::vector<DeviceReport>& deviceReports() const { return reports_; }
    const DeviceReport& chosenDevice() const { return reports_[chosen_]; }

    // Records commands with `record`, submits them and waits for them.
    void submitAndWait(const std::function<void(VkCommandBuffer)>& record) const;

    // In the order they are made; each converts to its Vulkan handle.
    OwnedInstance instance;
private:
    OwnedDebugMessenger messenger_;  // made right after the instance, gone right before it
public:
    OwnedSurface surface;  // only with ContextOptions::createSurface
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    OwnedDevice device;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    OwnedCommandPool commandPool;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memoryProperties{};
    bool timestampsSupported = false;
    // How shadow rays are cast, resolved from ContextOptions::rays: true,
    // by ray queries (VK_KHR_ray_query and VK_KHR_acceleration_structure are
    // enabled); false, through the scene's BVH in compute. Either way every
    // light can cast shadows.
    bool rayQueries = false;
    VkDriverId driverId = VkDriverId(0);
    DriverQuirks quirks;
    // What every pipeline is created through: the cache on disk, or an empty one in memory.
    VkPipelineCache pipelineCache() const { return pipelineCache_->handle(); }

private:
    void createInstance(bool validation, const std::vector<std::string>& extensions);
    void selectDevice(const std::string& wanted);
    void createDevice(RayPath rays);

    std::vector<DeviceReport> reports_;
    size_t chosen_ = 0;
    std::unique_ptr<PipelineCacheFile> pipelineCache_;  // declared after the device: it goes first
};

// Lists the devices without creating a logical device (for `illum devices`).
std::vector<DeviceReport> listDevices();

}  // namespace illum
