// Loads the SPIR-V that the build compiled from shaders/ (into
// <build>/shaders, or $ILLUM_SHADER_DIR when set).
#pragma once

#include <vulkan/vulkan.h>

#include <string>

namespace illum {

// A shader module for `name` (e.g. "shade.comp"); throws Error when the
// .spv file is missing or not SPIR-V. The caller destroys it.
VkShaderModule loadShaderModule(VkDevice device, const std::string& name);

}  // namespace illum
