// Loads the SPIR-V that the build compiled from shaders/, from the first of
// these folders (shaderFolder): $ILLUM_SHADER_DIR where it is set; else
// ../share/illum/shaders beside the executable, where `cmake --install` and
// the .deb put it; else the build tree's <build>/shaders.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

#include "vk_handle.h"

namespace illum {

// The folder the shaders load from: $ILLUM_SHADER_DIR where set, else the
// first of the installed and the build tree's folders that exists; throws
// Error naming every place it looked where none does.
std::string shaderFolder();
// A shader module for `name` (e.g. "shade.comp"); throws Error when the
// .spv file is missing or not SPIR-V.
OwnedShaderModule loadShaderModule(VkDevice device, const std::string& name);
// The same checks and module for a .spv file at `path` (the tests' own shaders).
OwnedShaderModule loadShaderModuleFile(VkDevice device, const std::string& path);

}  // namespace illum
