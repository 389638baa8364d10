// What illum does differently on a driver because that driver needs it. Each
// quirk was found by a test that fails without it, on the driver versions
// named; docs/design.md ("Driver quirks") has how each was found, and
// `illum devices` lists those it applies to each device. This is the one
// place that decides them.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

namespace illum {

struct DriverQuirks {
    // lavapipe records a timestamp when its rasterizer next runs, and a
    // compute dispatch does not make it run: each timestamp is followed by a
    // barrier (which lavapipe carries out at once), so that it is written
    // where it stands and not after the next pass. Mesa 22.3 hid this: it
    // flushed when a pass bound the G-buffer image; Mesa 25 does not.
    bool barrierAfterTimestamp = false;
    // Mesa 22.3's lavapipe ends a shader invocation's loops after 65,535
    // iterations in all, without a message: the light loops then fit about
    // 130,000 lights, and more are refused. 0: no limit. Mesa 25 has none.
    uint32_t maxLights = 0;
    // The same budget bounds the shadow rays a pixel casts through the BVH
    // in compute (each step of a traversal is an iteration): with that path,
    // at most this many lights may cast shadows. 0: no limit.
    uint32_t maxShadowingLights = 0;
    // Shadow rays through the BVH in compute are faster than the driver's
    // own ray queries: --rays auto takes the compute path though the device
    // has ray queries (lavapipe, docs/benchmarks.md "Rays").
    bool computeRaysFaster = false;
};

// The quirks of a device, from its driver's id and its driverInfo string
// (lavapipe's driverVersion is always 1; its driverInfo starts "Mesa 25.0.7").
DriverQuirks driverQuirks(VkDriverId driver, const std::string& driverInfo);

// One line per quirk that applies, for `illum devices`; empty where none does.
std::vector<std::string> describeQuirks(const DriverQuirks& quirks);

}  // namespace illum
