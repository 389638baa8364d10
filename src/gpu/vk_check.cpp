#include "vk_check.h"

#include <string>

#include "errors.h"

namespace illum {

const char* vkResultName(VkResult result) {
    switch (result) {
#define ILLUM_RESULT(name) \
    case name:             \
        return #name;
        ILLUM_RESULT(VK_SUCCESS)
        ILLUM_RESULT(VK_NOT_READY)
        ILLUM_RESULT(VK_TIMEOUT)
        ILLUM_RESULT(VK_INCOMPLETE)
        ILLUM_RESULT(VK_SUBOPTIMAL_KHR)
        ILLUM_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        ILLUM_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        ILLUM_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        ILLUM_RESULT(VK_ERROR_DEVICE_LOST)
        ILLUM_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        ILLUM_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        ILLUM_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        ILLUM_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        ILLUM_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        ILLUM_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        ILLUM_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        ILLUM_RESULT(VK_ERROR_FRAGMENTED_POOL)
        ILLUM_RESULT(VK_ERROR_UNKNOWN)
        ILLUM_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        ILLUM_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        ILLUM_RESULT(VK_ERROR_FRAGMENTATION)
        ILLUM_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        ILLUM_RESULT(VK_ERROR_SURFACE_LOST_KHR)
        ILLUM_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        ILLUM_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
#undef ILLUM_RESULT
        default:
            return "VkResult(unknown)";
    }
}

void throwVulkanError(VkResult result, const char* call, const char* file, int line) {
    std::string hint;
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        hint = " (try a smaller --size or fewer lights)";
    else if (result == VK_ERROR_DEVICE_LOST)
        hint = " (the GPU stopped answering)";
    if (*injectedFaultName()) hint += std::string(" [injected: ") + injectedFaultName() + "]";
    // The function's name, without the arguments that VK_CHECK's #call spells out.
    std::string function(call);
    function = function.substr(0, function.find('('));
    throw Error("Vulkan call failed: " + function + " returned " + vkResultName(result) +
                hint + " at " + file + ":" + std::to_string(line));
}

}  // namespace illum
