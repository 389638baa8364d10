// Test switches that make one Vulkan call fail the way a real fault would,
// so that the tests can show every failure path ends in a clean error with
// nothing leaked. Read once from the environment:
//   ILLUM_FAIL_ALLOCATION=N  the Nth object creation or memory allocation of
//                            the process (counting from 1) returns
//                            VK_ERROR_OUT_OF_DEVICE_MEMORY for memory and
//                            VK_ERROR_OUT_OF_HOST_MEMORY for any other object
//   ILLUM_FAIL_SUBMIT=N      the Nth queue submission returns VK_ERROR_DEVICE_LOST
// Unset (the normal case), each check is one relaxed atomic increment.
#pragma once

#include <vulkan/vulkan.h>

#include "vk_check.h"

namespace illum {

// Counts one creation or allocation; true when it is the one to fail.
bool allocationFaultDue();
// Counts one queue submission; true when it is the one to fail.
bool submitFaultDue();
// "ILLUM_FAIL_ALLOCATION=7" when the last failure was injected, else "".
const char* injectedFaultName();

}  // namespace illum

// VK_CHECK for a call that creates or allocates: the injected failure
// replaces the call, so nothing is created that a later cleanup would miss.
#define VK_CHECK_CREATE(call)                                                                       \
    do {                                                                                            \
        VkResult illum_result_ = ::illum::allocationFaultDue() ? VK_ERROR_OUT_OF_HOST_MEMORY : (call); \
        if (illum_result_ < 0) ::illum::throwVulkanError(illum_result_, #call, __FILE__, __LINE__); \
    } while (0)

#define VK_CHECK_SUBMIT(call)                                                                 \
    do {                                                                                      \
        VkResult illum_result_ = ::illum::submitFaultDue() ? VK_ERROR_DEVICE_LOST : (call);   \
        if (illum_result_ < 0) ::illum::throwVulkanError(illum_result_, #call, __FILE__, __LINE__); \
    } while (0)
