// Loads the SPIR-V that the build compiled from shaders/ (into
// <build>/shaders, or $ILLUM_SHADER_DIR when set).
#pragma once

#include <vulkan/vulkan.h>

#include <string>

#include "vk_handle.h"

namespace illum {

// A shader module for `name` (e.g. "shade.comp"); throws Error when the
// .spv file is missing or not SPIR-V.
OwnedShaderModule loadShaderModule(VkDevice device, const std::string& name);
// The same checks and module for a .spv file at `path` (the tests' own shaders).
OwnedShaderModule loadShaderModuleFile(VkDevice device, const std::string& path);

}  // namespace illum
