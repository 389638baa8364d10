#include "device_report.h"

#include <algorithm>
#include <cstring>

#include "driver_quirks.h"
#include "errors.h"

namespace illum {
namespace {

std::string versionString(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
           "." + std::to_string(VK_API_VERSION_PATCH(v));
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
        default: return "other";
    }
}

int typePreference(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
        default: return 0;
    }
}

bool hasDeviceExtension(VkPhysicalDevice device, const char* name) {
    uint32_t count = 0;
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data());
    return std::any_of(extensions.begin(), extensions.end(),
                       [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

bool formatSupports(VkPhysicalDevice device, VkFormat format, VkFormatFeatureFlags features) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(device, format, &props);
    return (props.optimalTilingFeatures & features) == features;
}

// What a device lacks for ray queries, or "" (DeviceReport::rayQueriesLack).
std::string rayQueriesLack(VkPhysicalDevice device) {
    for (const char* extension : kRayQueryExtensions)
        if (!hasDeviceExtension(device, extension)) return std::string("no ") + extension;
    VkPhysicalDeviceRayQueryFeaturesKHR rayQuery{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_QUERY_FEATURES_KHR};
    VkPhysicalDeviceAccelerationStructureFeaturesKHR structures{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_FEATURES_KHR, &rayQuery};
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &structures};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
    vkGetPhysicalDeviceFeatures2(device, &features);
    if (!rayQuery.rayQuery) return "no rayQuery feature";
    if (!structures.accelerationStructure) return "no accelerationStructure feature";
    if (!f12.bufferDeviceAddress) return "no bufferDeviceAddress feature";
    return "";
}

}  // namespace

bool findQueueFamily(VkPhysicalDevice device, VkSurfaceKHR surface, uint32_t& family) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (uint32_t i = 0; i < count; ++i) {
        VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        VkBool32 present = VK_TRUE;
        if (surface) vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &present);
        if ((families[i].queueFlags & need) == need && present) {
            family = i;
            return true;
        }
    }
    return false;
}


DeviceReport examineDevice(VkPhysicalDevice device, uint32_t index, VkSurfaceKHR surface) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES, &subgroup};
    VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    if (props.apiVersion >= VK_API_VERSION_1_2) vkGetPhysicalDeviceProperties2(device, &props2);

    DeviceReport report;
    report.index = index;
    report.name = props.deviceName;
    report.type = deviceTypeName(props.deviceType);
    report.apiVersion = versionString(props.apiVersion);
    report.driver = std::string(driver.driverName) + " " + driver.driverInfo;
    report.preference = typePreference(props.deviceType);
    const DriverQuirks quirks = driverQuirks(driver.driverID, driver.driverInfo);
    report.quirks = describeQuirks(quirks);

    auto refuse = [&](std::string why) {
        report.usable = false;
        report.reason = std::move(why);
        return report;
    };
    if (props.apiVersion < VK_API_VERSION_1_3) return refuse("needs Vulkan 1.3, has " + report.apiVersion);
    uint32_t family;
    if (!findQueueFamily(device, VK_NULL_HANDLE, family)) return refuse("no queue family with graphics and compute");
    if (surface && !hasDeviceExtension(device, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) return refuse("no VK_KHR_swapchain");
    if (surface && !findQueueFamily(device, surface, family))
        return refuse("cannot present to the window (no queue family with graphics, compute and present)");

    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    vkGetPhysicalDeviceFeatures2(device, &features);
    if (!features.features.geometryShader)
        return refuse("no geometryShader feature (the G-buffer pass reads gl_PrimitiveID)");
    if (!f13.dynamicRendering) return refuse("no dynamicRendering feature");
    if (!f13.synchronization2) return refuse("no synchronization2 feature");
    if (!f13.maintenance4) return refuse("no maintenance4 feature");
    if (props.limits.maxUniformBufferRange < 65536)
        return refuse("uniform buffers smaller than 64 KiB (the lights' fast path needs one)");
    if (!(subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) ||
        !(subgroup.supportedOperations & VK_SUBGROUP_FEATURE_ARITHMETIC_BIT))
        return refuse("no subgroup arithmetic in compute shaders (tiled culling reduces with it)");
    if (!(subgroup.supportedOperations & VK_SUBGROUP_FEATURE_BALLOT_BIT) ||
        !(subgroup.supportedOperations & VK_SUBGROUP_FEATURE_SHUFFLE_BIT))
        return refuse("no subgroup ballots and shuffles in compute shaders (the tiled light loop shares its "
                      "lights with them)");
    if (!formatSupports(device, VK_FORMAT_R32_UINT,
                        VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT))
        return refuse("R32_UINT is not a storage colour attachment");
    if (!formatSupports(device, VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT))
        return refuse("R32G32B32A32_SFLOAT is not a storage image");
    if (!formatSupports(device, VK_FORMAT_D32_SFLOAT, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
        return refuse("D32_SFLOAT is not a depth attachment");
    report.usable = true;
    report.reason = "meets every need";
    report.rayQueriesLack = rayQueriesLack(device);
    if (!report.rayQueriesLack.empty()) {
        report.autoRaysReason = report.rayQueriesLack;
    } else if (quirks.computeRaysFaster) {
        report.autoRaysReason = "measured faster than this driver's ray queries: docs/benchmarks.md, \"Rays\"";
    } else {
        report.autoRays = RayPath::Query;
        report.autoRaysReason = "VK_KHR_ray_query";
    }
    return report;
}

RayPath resolveRays(RayPath wanted, const DeviceReport& device) {
    if (wanted == RayPath::Auto) return device.autoRays;
    if (wanted == RayPath::Query && !device.rayQueriesLack.empty())
        throw Error("--rays query: " + device.name + " has " + device.rayQueriesLack +
                    "; use --rays compute or auto (see 'illum devices')");
    return wanted;
}

}  // namespace illum
