// Which Vulkan devices illum can run on, and why: each need checked in
// turn, the first unmet one the reason (what `illum devices` prints and
// VulkanContext chooses by), and what else the device offers.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "render_settings.h"

namespace illum {

// One physical device as `illum devices` reports it.
struct DeviceReport {
    uint32_t index = 0;
    std::string name;
    std::string type;        // "discrete GPU", "cpu", ...
    std::string apiVersion;  // "1.3.230"
    std::string driver;      // driver name and info
    bool usable = false;
    std::string reason;      // why it is usable or not
    int preference = 0;      // higher is preferred among usable devices
    std::vector<std::string> quirks;  // what illum does differently on this driver (driver_quirks.h)
    // Ray queries: "" when the device has them, else what it lacks ("no VK_KHR_ray_query").
    std::string rayQueriesLack;
    // How --rays auto casts shadow rays here (Query or Compute), and why.
    RayPath autoRays = RayPath::Compute;
    std::string autoRaysReason;
};

// The path `wanted` takes on `device`: Query or Compute. --rays query on a
// device without ray queries is an error that says what it lacks.
RayPath resolveRays(RayPath wanted, const DeviceReport& device);

DeviceReport examineDevice(VkPhysicalDevice device, uint32_t index, VkSurfaceKHR surface);

// A queue family that does everything illum asks: graphics, compute, and
// presenting to `surface` if there is one.
bool findQueueFamily(VkPhysicalDevice device, VkSurfaceKHR surface, uint32_t& family);

// The extensions the ray-query path needs (shaders/shadows.glsl): ray queries, and the
// acceleration structures they trace, which need deferred host operations.
inline constexpr const char* kRayQueryExtensions[] = {VK_KHR_RAY_QUERY_EXTENSION_NAME,
                                                      VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME,
                                                      VK_KHR_DEFERRED_HOST_OPERATIONS_EXTENSION_NAME};

}  // namespace illum
