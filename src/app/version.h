// `illum --version`: one line naming the build and the Vulkan it would run on.
#pragma once

#include <string>

namespace illum {

// "illum VERSION (commit C), Vulkan loader L, device: NAME (driver D)": the
// version (CMake's project()), the commit it was built from, the loader's
// Vulkan version, and the device `illum render` would choose, with its
// driver, or why there is none. Asks the loader, and creates no device.
std::string versionLine();

// The version alone, as CMake's project() has it ("0.1.0").
std::string versionNumber();

}  // namespace illum
