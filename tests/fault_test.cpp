// Faults a user cannot cause on purpose but illum must survive: each Vulkan
// allocation failing in turn, a lost device, missing and corrupt shaders, no
// Vulkan driver. Every one must end in one line on stderr, exit status 1 and
// no output file (fault_sweep.h; the demo's sweeps are in demo_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fault_sweep.h"
#include "run_illum.h"

namespace illum::test {
namespace {

namespace fs = std::filesystem;

// A render with --validation, swept (fault_sweep.h).
SweepResult sweep(Sweep kind, const std::string& variable, std::vector<std::string> render, const std::string& dir) {
    std::string output = dir + "/out.png";
    render.insert(render.begin(), "render");
    render.insert(render.end(), {"--validation", "--output", output});
    return sweepFaults(kind, variable, render, output, dir);
}

// Each test below is a sweep: its `Every` form is in the full tier, its
// `Sample` form in the quick one (tests/README.md, "Tiers").
// With shadows through the BVH in compute (--rays compute, on any device):
// its buffers, views and pipelines are swept too.
void allocationsOfARenderFailCleanly(Sweep kind) {
    std::string dir = freshTestDirectory("fault_");
    SweepResult sweep1 = sweep(kind, "ILLUM_FAIL_ALLOCATION",
                               {"builtin:default", "--size", "64x48", "--shadows", "on", "--rays", "compute"}, dir);
    // Instance, device, buffers, images, views, descriptors, pipelines: dozens.
    EXPECT_GE(sweep1.faultPoints, 30);
    EXPECT_TRUE(anyContains(sweep1.errors, "vkCreateInstance returned VK_ERROR_OUT_OF_HOST_MEMORY"));
    EXPECT_TRUE(anyContains(sweep1.errors, "vkCreateComputePipelines returned"));
    // Device memory failures say how much was asked for.
    EXPECT_TRUE(anyContains(sweep1.errors, "out of GPU memory allocating "));
}

TEST(Faults, EveryAllocationOfARenderCanFailCleanly) { allocationsOfARenderFailCleanly(Sweep::Every); }
TEST(Faults, SampledAllocationsOfARenderFailCleanly) { allocationsOfARenderFailCleanly(Sweep::Sample); }

void allocationsOfASplitViewRenderWithLightPassesFailCleanly(Sweep kind) {
    std::string dir = freshTestDirectory("fault_");
    SweepResult result = sweep(kind, "ILLUM_FAIL_ALLOCATION",
                               {"builtin:shapes", "--shading", "flat,gouraud,phong,whitted", "--lights", "4", "--size", "48x32"}, dir);
    EXPECT_GE(result.faultPoints, 30);
}

TEST(Faults, EveryAllocationOfASplitViewRenderWithLightPassesCanFailCleanly) {
    allocationsOfASplitViewRenderWithLightPassesFailCleanly(Sweep::Every);
}
TEST(Faults, SampledAllocationsOfASplitViewRenderWithLightPassesFailCleanly) {
    allocationsOfASplitViewRenderWithLightPassesFailCleanly(Sweep::Sample);
}

void aLostDeviceEndsTheRenderWithoutAHang(Sweep kind) {
    std::string dir = freshTestDirectory("fault_");
    SweepResult result = sweep(kind, "ILLUM_FAIL_SUBMIT",
                               {"builtin:shapes", "--shading", "flat,gouraud,phong,whitted", "--lights", "4", "--size", "48x32"}, dir);
    EXPECT_GE(result.faultPoints, 2);  // the uploads, then the frame
    for (const std::string& e : result.errors) EXPECT_NE(e.find("VK_ERROR_DEVICE_LOST (the GPU stopped answering)"), std::string::npos) << e;
}

TEST(Faults, ALostDeviceAtAnySubmissionEndsTheRenderWithoutAHang) { aLostDeviceEndsTheRenderWithoutAHang(Sweep::Every); }
TEST(Faults, ALostDeviceAtSampledSubmissionsEndsTheRenderWithoutAHang) {
    aLostDeviceEndsTheRenderWithoutAHang(Sweep::Sample);
}

TEST(Faults, MissingOrCorruptShadersAreReportedByFile) {
    std::string dir = freshTestDirectory("fault_");
    std::string shaders = dir + "/shaders";
    fs::create_directories(shaders);
    // Exactly what the build made, then one file at a time damaged.
    for (const auto& entry : fs::directory_iterator(fs::path(ILLUM_SHADER_BUILD_DIR)))
        if (entry.path().extension() == ".spv") fs::copy_file(entry.path(), shaders / entry.path().filename());
    std::string shade = shaders + "/shade.comp.spv";
    std::string original = slurp(shade);
    ASSERT_GT(original.size(), 100u);
    auto render = [&] { return runIllum({"render", "--size", "16x16", "--output", dir + "/out.png"}, dir, {"ILLUM_SHADER_DIR=" + shaders}); };
    ASSERT_EQ(render().status, 0) << "the copied shaders must work";
    fs::remove(dir + "/out.png");

    struct Damage {
        std::string name, contents, expected;
    };
    std::string cutAtHalf = original.substr(0, original.size() / 2 / 4 * 4);
    std::string lastWordGone = original.substr(0, original.size() - 4);
    std::string noisy = original;
    for (size_t i = 20; i < noisy.size(); i += 7) noisy[i] = char(0xff);
    std::vector<Damage> damages = {
        {"missing", "", "shade.comp.spv: shader not found"},
        {"empty", "", "shade.comp.spv: not a SPIR-V file"},
        {"not SPIR-V", std::string(64, 'x'), "shade.comp.spv: not a SPIR-V file"},
        {"cut in half", cutAtHalf, "shade.comp.spv: corrupt SPIR-V"},
        {"last word gone", lastWordGone, "shade.comp.spv: corrupt SPIR-V"},
        {"overwritten", noisy, "shade.comp.spv: corrupt SPIR-V"},
    };
    for (const Damage& d : damages) {
        fs::remove(shade);
        if (d.name != "missing") std::ofstream(shade, std::ios::binary) << d.contents;
        Outcome run = render();
        EXPECT_EQ(run.status, 1) << d.name << ": " << run.err;
        EXPECT_EQ(lineCount(run.err), 1u) << d.name << ": " << run.err;
        EXPECT_NE(run.err.find(d.expected), std::string::npos) << d.name << ": " << run.err;
        EXPECT_FALSE(fs::exists(dir + "/out.png")) << d.name;
    }
}

TEST(Faults, NoVulkanDriverIsExplained) {
    std::string dir = freshTestDirectory("fault_");
    std::vector<std::string> noDriver = {"VK_DRIVER_FILES=/nonexistent/icd.json", "VK_ICD_FILENAMES=/nonexistent/icd.json"};
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"devices"}, std::vector<std::string>{"render", "--output", dir + "/out.png"}}) {
        Outcome run = runIllum(args, dir, noDriver);
        EXPECT_EQ(run.status, 1) << args[0] << ": " << run.err;
        EXPECT_EQ(lineCount(run.err), 1u) << args[0] << ": " << run.err;
        EXPECT_NE(run.err.find("no Vulkan driver found (Debian: apt-get install mesa-vulkan-drivers"), std::string::npos)
            << args[0] << ": " << run.err;
    }
    EXPECT_FALSE(fs::exists(dir + "/out.png"));
}

}  // namespace
}  // namespace illum::test
