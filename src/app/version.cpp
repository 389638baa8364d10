#include "version.h"

#include <vulkan/vulkan.h>

#include <vector>

#include "device_report.h"
#include "errors.h"
#include "illum_version.h"
#include "vulkan_context.h"

namespace illum {
namespace {

std::string versionText(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

// The device `illum render` would choose (VulkanContext's rule: the usable
// one of highest preference), or why there is none.
std::string deviceText() {
    std::vector<DeviceReport> reports;
    try {
        reports = listDevices();
    } catch (const Error& e) {
        return std::string("none (") + e.what() + ")";
    }
    const DeviceReport* chosen = nullptr;
    for (const DeviceReport& r : reports)
        if (r.usable && (!chosen || r.preference > chosen->preference)) chosen = &r;
    if (!chosen) return reports.empty() ? "none (no Vulkan device)" : "none usable (see 'illum devices')";
    return chosen->name + " (driver " + chosen->driver + ")";
}

}  // namespace

std::string versionNumber() { return ILLUM_VERSION; }

std::string versionLine() {
    uint32_t loader = VK_API_VERSION_1_0;
    vkEnumerateInstanceVersion(&loader);
    return std::string("illum ") + ILLUM_VERSION + " (commit " + ILLUM_COMMIT + "), Vulkan loader " +
           versionText(loader) + ", device: " + deviceText();
}

}  // namespace illum
