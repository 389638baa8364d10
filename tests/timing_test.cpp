// The per-pass GPU times that `illum render`, `illum bench` and the demo
// print (all from Renderer::passTimes) must account for the frame: the passes
// add up to the total. This checks the sum, never a time. It caught Mesa 25's
// lavapipe writing a timestamp only after the next pass had run
// (DriverQuirks::barrierAfterTimestamp): Phong's shading pass read almost
// nothing of its frame (docs/design.md, "Driver quirks", has the numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "builtin_scenes.h"
#include "gpu_test.h"
#include "scene_builder.h"

namespace illum::test {
namespace {

// The bound: the passes within 10% of the total, on every driver.
constexpr double kSumTolerance = 0.10;

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

class PassTimesTest : public GpuTest {};

TEST_F(PassTimesTest, PassesAddUpToTheTotalForEveryMethodAndCullingMode) {
    if (!context_->timestampsSupported) GTEST_SKIP() << "this device has no timestamps";
    struct Case {
        Shading shading;
        Culling culling;
        uint32_t lights;  // over ILLUM_UNIFORM_LIGHTS: Phong's plain loop shades in several dispatches
    };
    const std::vector<Case> cases = {
        {Shading::Flat, Culling::None, 256},    {Shading::Flat, Culling::Tiled, 256},
        {Shading::Gouraud, Culling::None, 256}, {Shading::Gouraud, Culling::Tiled, 256},
        {Shading::Phong, Culling::None, 256},   {Shading::Phong, Culling::Tiled, 256},
        {Shading::Phong, Culling::None, 2048},
    };
    Scene base = builtinScene("builtin:city?blocks=4&detail=12");
    base.lights.clear();
    for (const Case& c : cases) {
        Scene scene = base;
        addProceduralLights(scene, c.lights, 3);
        Renderer renderer(*context_, scene);
        RenderSettings settings{240, 136, c.shading, Specular::Blinn};
        settings.culling = c.culling;
        renderer.render(settings);  // warm-up: lavapipe compiles its shaders on first use
        std::vector<double> sums, totals;
        for (int frame = 0; frame < 5; ++frame) {
            PassTimes t = renderer.render(settings).times;
            sums.push_back(t.gbuffer + t.lightPoints + t.cull + t.shade);
            totals.push_back(t.total);
        }
        double sum = median(sums), total = median(totals);
        ASSERT_GT(total, 0.0);
        EXPECT_LE(std::abs(sum - total), kSumTolerance * total)
            << shadingName(c.shading) << ", " << cullingName(c.culling) << ", " << c.lights << " lights: passes add up to "
            << sum << " ms of a " << total << " ms frame";
    }
}

}  // namespace
}  // namespace illum::test
