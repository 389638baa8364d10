#include "driver_quirks.h"

#include <cstdio>

namespace illum {
namespace {

// The light loops take two lights an iteration in chunks (light_loops.glsl),
// which fits about 130,000 lights in 65,535 iterations; this leaves a margin.
constexpr uint32_t kLoopBudgetLights = 120000;
// A shadow ray through the BVH takes a few dozen iterations (a step a node,
// one a triangle of each leaf): 512 rays a pixel leave room for rays 100
// steps long in the budget's 65,535.
constexpr uint32_t kLoopBudgetShadowingLights = 512;

// The oldest Mesa release whose lavapipe was seen to run loops past 65,535
// iterations (ShadingTest.ManyMoreLightsThanOneLoopMayRun with the limit
// lifted passes on 25.0.7 and fails on 22.3.6; nothing between was tried).
constexpr int kMesaWithoutLoopBudget = 25;

// "Mesa 25.0.7-2~bpo12+1 (LLVM 15.0.6)" -> 25; 0 where it names no release.
int mesaMajorVersion(const std::string& driverInfo) {
    int major = 0;
    return std::sscanf(driverInfo.c_str(), "Mesa %d.", &major) == 1 ? major : 0;
}

}  // namespace

DriverQuirks driverQuirks(VkDriverId driver, const std::string& driverInfo) {
    DriverQuirks quirks;
    if (driver == VK_DRIVER_ID_MESA_LLVMPIPE) {
        quirks.barrierAfterTimestamp = true;
        // An unknown release is taken as the old one: the limit is safe, its absence is not.
        if (mesaMajorVersion(driverInfo) < kMesaWithoutLoopBudget) {
            quirks.maxLights = kLoopBudgetLights;
            quirks.maxShadowingLights = kLoopBudgetShadowingLights;
        } else {
            // Mesa 25.0's ray queries are slower than the compute path (Mesa 22.3 has none to compare).
            quirks.computeRaysFaster = true;
        }
    }
    return quirks;
}

std::vector<std::string> describeQuirks(const DriverQuirks& quirks) {
    std::vector<std::string> lines;
    if (quirks.barrierAfterTimestamp)
        lines.push_back("a barrier after each timestamp (lavapipe writes it only when its rasterizer next runs)");
    if (quirks.maxLights)
        lines.push_back("at most " + std::to_string(quirks.maxLights) +
                        " lights (shader loops stop after 65,535 iterations)");
    if (quirks.maxShadowingLights)
        lines.push_back("at most " + std::to_string(quirks.maxShadowingLights) +
                        " lights casting shadows through the BVH in compute (the same loop budget)");
    if (quirks.computeRaysFaster)
        lines.push_back("--rays auto takes the compute path: faster than this driver's ray queries");
    return lines;
}

}  // namespace illum
