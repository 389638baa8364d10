// Which quirks each driver gets (src/gpu/driver_quirks.cpp): the decisions of
// docs/design.md, "Driver quirks", from the driver strings the two Debian
// releases' lavapipes report.
#include <gtest/gtest.h>

#include "driver_quirks.h"

namespace illum::test {
namespace {

TEST(DriverQuirks, LavapipeGetsTheTimestampBarrierComputeRaysAndTheLoopLimitsOnlyBeforeMesa25) {
    DriverQuirks mesa22 = driverQuirks(VK_DRIVER_ID_MESA_LLVMPIPE, "Mesa 22.3.6 (LLVM 15.0.6)");
    EXPECT_TRUE(mesa22.barrierAfterTimestamp);
    EXPECT_FALSE(mesa22.computeRaysFaster);  // it has no ray queries to take instead
    EXPECT_EQ(mesa22.maxLights, 120000u);
    EXPECT_EQ(mesa22.maxShadowingLights, 512u);

    for (const char* info : {"Mesa 25.0.7-2~bpo12+1 (LLVM 15.0.6)", "Mesa 25.0.7-2+deb13u1 (LLVM 19.1.7)", "Mesa 26.1.0"}) {
        DriverQuirks mesa25 = driverQuirks(VK_DRIVER_ID_MESA_LLVMPIPE, info);
        EXPECT_TRUE(mesa25.barrierAfterTimestamp) << info;
        EXPECT_TRUE(mesa25.computeRaysFaster) << info;
        EXPECT_EQ(mesa25.maxLights, 0u) << info;
        EXPECT_EQ(mesa25.maxShadowingLights, 0u) << info;
    }
    // A release it cannot read keeps the limit: it is safe, its absence is not.
    EXPECT_EQ(driverQuirks(VK_DRIVER_ID_MESA_LLVMPIPE, "").maxLights, 120000u);
}

TEST(DriverQuirks, OtherDriversGetNone) {
    for (VkDriverId driver : {VK_DRIVER_ID_NVIDIA_PROPRIETARY, VK_DRIVER_ID_MESA_RADV, VK_DRIVER_ID_INTEL_OPEN_SOURCE_MESA}) {
        DriverQuirks quirks = driverQuirks(driver, "Mesa 22.3.6");
        EXPECT_FALSE(quirks.barrierAfterTimestamp);
        EXPECT_EQ(quirks.maxLights, 0u);
        EXPECT_EQ(quirks.maxShadowingLights, 0u);
        EXPECT_FALSE(quirks.computeRaysFaster);
        EXPECT_TRUE(describeQuirks(quirks).empty());
    }
    EXPECT_EQ(describeQuirks(driverQuirks(VK_DRIVER_ID_MESA_LLVMPIPE, "Mesa 22.3.6")).size(), 3u);
    EXPECT_EQ(describeQuirks(driverQuirks(VK_DRIVER_ID_MESA_LLVMPIPE, "Mesa 25.0.7")).size(), 2u);
}

}  // namespace
}  // namespace illum::test
