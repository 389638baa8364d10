// The one place that knows which Dear ImGui Vulkan backend a Debian release
// ships: 1.86 on Debian 12 records the font upload into the caller's command
// buffer and leaves its staging buffer for the caller to free; 1.90 on
// Debian 13 records, submits and frees the upload itself.
#pragma once

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include "errors.h"
#include "vulkan_context.h"

namespace illum {

inline void uploadImguiFonts(const VulkanContext& context) {
#if IMGUI_VERSION_NUM >= 19000
    (void)context;
    if (!ImGui_ImplVulkan_CreateFontsTexture()) throw Error("ImGui's Vulkan backend could not upload its font");
#else
    context.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
#endif
}

}  // namespace illum
