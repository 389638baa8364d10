// VK_CHECK stays in every build type: a failed call throws illum::Error with
// the file, the line, the call and the VkResult by name.
#pragma once

#include <vulkan/vulkan.h>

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
