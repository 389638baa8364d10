// VK_CHECK stays in every build type: a failed call throws illum::Error with
// the file, the line, the call and the VkResult by name.
#pragma once

#include <vulkan/vulkan.h>

#include "fault_injection.h"

namespace illum {

const char* vkResultName(VkResult result);
[[noreturn]] void throwVulkanError(VkResult result, const char* call, const char* file, int line);

}  // namespace illum

#define VK_CHECK(call)                                                            \
    do {                                                                          \
        VkResult illum_result_ = (call);                                          \
        if (illum_result_ < 0)                                                    \
            ::illum::throwVulkanError(illum_result_, #call, __FILE__, __LINE__);  \
    } while (0)

// VK_CHECK for a call that creates or allocates: the injected failure
// replaces the call, so nothing is created that a later cleanup would miss.
#define VK_CHECK_CREATE(call)                                                                       \
    do {                                                                                            \
        VkResult illum_result_ = ::illum::allocationFaultDue(#call, ILLUM_FAULT_SITE) ? VK_ERROR_OUT_OF_HOST_MEMORY : (call); \
        if (illum_result_ < 0) ::illum::throwVulkanError(illum_result_, #call, __FILE__, __LINE__); \
    } while (0)

#define VK_CHECK_SUBMIT(call)                                                                 \
    do {                                                                                      \
        VkResult illum_result_ = ::illum::submitFaultDue(#call, ILLUM_FAULT_SITE) ? VK_ERROR_DEVICE_LOST : (call);   \
        if (illum_result_ < 0) ::illum::throwVulkanError(illum_result_, #call, __FILE__, __LINE__); \
    } while (0)
