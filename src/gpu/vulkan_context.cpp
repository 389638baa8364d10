#include "vulkan_context.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <exception>

#include "device_report.h"
#include "errors.h"
#include "fault_injection.h"
#include "vk_check.h"

namespace illum {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
std::atomic<uint32_t> gValidationMessages{0};

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void*) {
    ++gValidationMessages;
    const char* level =
        (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
    std::fprintf(stderr, "illum: validation %s: %s\n", level, data->pMessage);
    return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo() {
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onDebugMessage;
    return info;
}

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
    uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    return devices;
}

}  // namespace

uint32_t validationMessageCount() { return gValidationMessages.load(); }

VulkanContext::VulkanContext(const ContextOptions& options) {
    createInstance(options.validation, options.instanceExtensions);
    if (options.createSurface) surface = OwnedSurface(instance, options.createSurface(instance));
    selectDevice(options.device);
    createDevice(resolveRays(options.rays, chosenDevice()));
    pipelineCache_ = std::make_unique<PipelineCacheFile>(device, properties, options.pipelineCache);
}

VulkanContext::~VulkanContext() {
    if (device) vkDeviceWaitIdle(device);  // then the members go, the command pool first
}

void VulkanContext::createInstance(bool validation, const std::vector<std::string>& windowExtensions) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "illum";
    app.pEngineName = "illum";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> layers, extensions;
    for (const std::string& e : windowExtensions) extensions.push_back(e.c_str());
    VkDebugUtilsMessengerCreateInfoEXT debugInfo = messengerInfo();
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    if (validation) {
        if (!hasLayer(kValidationLayer))
            throw Error(
                "--validation: the Khronos validation layer is not installed "
                "(Debian: apt-get install vulkan-validationlayers)");
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
        // Chained so that vkCreateInstance and vkDestroyInstance are covered too.
        debugInfo.pNext = &features;
    }

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = validation ? &debugInfo : nullptr;
    info.pApplicationInfo = &app;
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkInstance created;
    VkResult result = allocationFaultDue("vkCreateInstance", ILLUM_FAULT_SITE) ? VK_ERROR_OUT_OF_HOST_MEMORY : vkCreateInstance(&info, nullptr, &created);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw Error("no Vulkan driver found (Debian: apt-get install mesa-vulkan-drivers for lavapipe)");
    if (result < 0) throwVulkanError(result, "vkCreateInstance", __FILE__, __LINE__);
    instance = OwnedInstance(created);

    if (validation) {
        auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
        VkDebugUtilsMessengerCreateInfoEXT runtimeInfo = messengerInfo();
        VkDebugUtilsMessengerEXT messenger;
        VK_CHECK_CREATE(createMessenger(instance, &runtimeInfo, nullptr, &messenger));
        messenger_ = OwnedDebugMessenger(instance, messenger);
    }
}

void VulkanContext::selectDevice(const std::string& wanted) {
    std::vector<VkPhysicalDevice> devices = physicalDevices(instance);
    if (devices.empty()) throw Error("no Vulkan device found (Debian: apt-get install mesa-vulkan-drivers)");
    for (uint32_t i = 0; i < devices.size(); ++i) reports_.push_back(examineDevice(devices[i], i, surface));

    std::vector<size_t> candidates;
    if (wanted.empty()) {
        for (size_t i = 0; i < reports_.size(); ++i) candidates.push_back(i);
    } else {
        bool isIndex = std::all_of(wanted.begin(), wanted.end(), [](char c) { return c >= '0' && c <= '9'; });
        for (size_t i = 0; i < reports_.size(); ++i) {
            std::string name = reports_[i].name, needle = wanted;
            std::transform(name.begin(), name.end(), name.begin(), ::tolower);
            std::transform(needle.begin(), needle.end(), needle.begin(), ::tolower);
            if (isIndex ? std::to_string(i) == wanted : name.find(needle) != std::string::npos)
                candidates.push_back(i);
        }
        if (candidates.empty())
            throw Error("--device " + wanted + ": no such device (see 'illum devices')");
    }
    bool found = false;
    for (size_t i : candidates) {
        if (!reports_[i].usable) continue;
        if (!found || reports_[i].preference > reports_[chosen_].preference) chosen_ = i;
        found = true;
    }
    if (!found) {
        const DeviceReport& first = reports_[candidates.front()];
        throw Error((wanted.empty() ? std::string("no usable Vulkan device: ")
                                    : "--device " + wanted + ": ") +
                    first.name + " " + first.reason + " (see 'illum devices')");
    }
    physicalDevice = devices[chosen_];
    vkGetPhysicalDeviceProperties(physicalDevice, &properties);
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(physicalDevice, &props2);
    driverId = driver.driverID;
    quirks = driverQuirks(driverId, driver.driverInfo);
    vkGetPhysicalDeviceMemoryProperties(physicalDevice, &memoryProperties);
}

void VulkanContext::createDevice(RayPath rays) {
    findQueueFamily(physicalDevice, surface, queueFamily);
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice, &count, families.data());
    timestampsSupported = families[queueFamily].timestampValidBits > 0 &&
                          properties.limits.timestampPeriod > 0.0f;

    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    f13.maintenance4 = VK_TRUE;  // glslang's Vulkan 1.3 SPIR-V sizes workgroups with LocalSizeId
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    features.features.geometryShader = VK_TRUE;
    // The ray-query path's extensions only where it was chosen (resolveRays).
    std::vector<const char*> extensions;
    if (surface) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    rayQueries = rays == RayPath::Query;
    VkPhysicalDeviceRayQueryFeaturesKHR rayQuery{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_QUERY_FEATURES_KHR};
    VkPhysicalDeviceAccelerationStructureFeaturesKHR structures{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_FEATURES_KHR, &rayQuery};
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &structures};
    if (rayQueries) {
        rayQuery.rayQuery = VK_TRUE;
        structures.accelerationStructure = VK_TRUE;
        f12.bufferDeviceAddress = VK_TRUE;
        f13.pNext = &f12;
        for (const char* extension : kRayQueryExtensions) extensions.push_back(extension);
    }

    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkDevice created;
    VK_CHECK_CREATE(vkCreateDevice(physicalDevice, &info, nullptr, &created));
    device = OwnedDevice(created);
    vkGetDeviceQueue(device, queueFamily, 0, &queue);

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = queueFamily;
    VkCommandPool pool;
    VK_CHECK_CREATE(vkCreateCommandPool(device, &poolInfo, nullptr, &pool));
    commandPool = OwnedCommandPool(device, pool);
}

void VulkanContext::submitAndWait(const std::function<void(VkCommandBuffer)>& record) const {
    VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocInfo.commandPool = commandPool;
    allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocInfo.commandBufferCount = 1;
    VkCommandBuffer allocated;
    VK_CHECK_CREATE(vkAllocateCommandBuffers(device, &allocInfo, &allocated));
    OwnedCommandBuffer cmd({device, commandPool}, allocated);
    // On any failure below the device is idle before the command buffer and
    // the fence go (declared after them, this goes first).
    struct WaitIdleOnThrow {
        VkDevice device;
        ~WaitIdleOnThrow() {
            if (std::uncaught_exceptions()) vkDeviceWaitIdle(device);
        }
    };
    OwnedFence fence;
    WaitIdleOnThrow waitIdle{device};
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    record(cmd);
    VK_CHECK(vkEndCommandBuffer(cmd));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence created;
    VK_CHECK_CREATE(vkCreateFence(device, &fenceInfo, nullptr, &created));
    fence = OwnedFence(device, created);
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    VK_CHECK_SUBMIT(vkQueueSubmit2(queue, 1, &submit, fence));
    VK_CHECK(vkWaitForFences(device, 1, fence.address(), VK_TRUE, UINT64_MAX));
}

std::vector<DeviceReport> listDevices() {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "illum";
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    VkInstance created;
    VkResult result = vkCreateInstance(&info, nullptr, &created);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw Error("no Vulkan driver found (Debian: apt-get install mesa-vulkan-drivers for lavapipe)");
    VK_CHECK(result);
    OwnedInstance instance(created);
    std::vector<DeviceReport> reports;
    std::vector<VkPhysicalDevice> devices = physicalDevices(instance);
    for (uint32_t i = 0; i < devices.size(); ++i) reports.push_back(examineDevice(devices[i], i, VK_NULL_HANDLE));
    return reports;
}

}  // namespace illum
