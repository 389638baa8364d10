// The window demo, driven without a person: under a private Xvfb, with
// --frames, --screenshot and scripted --at input, its frames are compared
// with headless renders of the same scene, camera and size.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fault_sweep.h"
#include "image_output.h"
#include "light_animation.h"
#include "orbit_camera.h"
#include "run_illum.h"
#include "x11_window_grab.h"
#include "xvfb.h"

namespace illum::test {
namespace {

namespace fs = std::filesystem;

// The demo's sRGB swapchain encodes in hardware, the PNG writer in software:
// they may round differently by one step.
constexpr int kTolerance = 2;  // of 255

struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
};

Image load(const std::string& path) {
    Image image;
    int channels;
    unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
    if (data) {
        image.rgb.assign(data, data + size_t(image.width) * image.height * 3);
        stbi_image_free(data);
    }
    return image;
}

int maxDifference(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.rgb.empty()) return 256;
    int worst = 0;
    for (size_t i = 0; i < a.rgb.size(); ++i) worst = std::max(worst, std::abs(int(a.rgb[i]) - int(b.rgb[i])));
    return worst;
}

// Exit status; stdout and stderr together in `err`.
int run(const std::vector<std::string>& args, std::string* err = nullptr, const std::vector<std::string>& env = {}) {
    Outcome outcome = runIllum(args, testing::TempDir(), env);
    if (err) *err = outcome.err + outcome.out;
    return outcome.status;
}

class Demo : public testing::Test {
protected:
    void SetUp() override {
        dir_ = freshTestDirectory("demo_");
    }
    std::string path(const std::string& name) const { return dir_ + "/" + name; }
    // A headless render with the same scene and size, for comparison.
    Image reference(const std::vector<std::string>& extra) {
        std::string out = path("reference_" + std::to_string(++references_) + ".png");
        std::vector<std::string> args = {"render", "--output", out, "--validation"};
        args.insert(args.end(), extra.begin(), extra.end());
        std::string err;
        EXPECT_EQ(run(args, &err), 0) << err;
        return load(out);
    }
    // data/FILE with `from` (which must be there) replaced by `to`, written into this test's directory.
    std::string editedScene(const std::string& file, const std::string& from, const std::string& to) {
        std::string text = slurp(std::string(ILLUM_SOURCE_DIR) + "/data/" + file);
        size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << file << " no longer has " << from;
        std::string edited = path("edited_" + std::to_string(++edits_) + "_" + file);
        if (at != std::string::npos) std::ofstream(edited) << text.replace(at, from.size(), to);
        return edited;
    }
    // data/three-lights.json less its camera: a fitted one, fitted to each view.
    std::string fittedScene() {
        return editedScene("three-lights.json",
                           "\"camera\": {\"eye\": [0, 2.5, 6], \"target\": [0, 0.5, 0], \"fov_y_deg\": 45},", "");
    }
    std::string dir_;
    int references_ = 0, edits_ = 0;
};

TEST_F(Demo, ScreenshotMatchesTheHeadlessRender) {
    std::string shot = path("demo.png"), err;
    ASSERT_EQ(run({"demo", "builtin:default", "--frames", "60", "--screenshot", shot, "--no-ui", "--paused",
                   "--size", "160x90", "--validation"}, &err), 0) << err;
    Image demo = load(shot);
    ASSERT_EQ(demo.width, 160);
    EXPECT_LE(maxDifference(demo, reference({"builtin:default", "--size", "160x90"})), kTolerance);
}

// The demo maps tones on the GPU (shade.comp), a render when it writes the
// PNG (colour_encoding.cpp): the same frame either way.
TEST_F(Demo, ToneMapAndExposureGiveTheHeadlessRender) {
    std::string shot = path("toned.png"), err;
    const std::vector<std::string> tone = {"--tonemap", "neutral", "--exposure", "1.5"};
    std::vector<std::string> args = {"demo", "builtin:default", "--frames", "3", "--screenshot", shot, "--no-ui",
                                     "--paused", "--size", "160x90", "--validation"};
    args.insert(args.end(), tone.begin(), tone.end());
    ASSERT_EQ(run(args, &err), 0) << err;
    std::vector<std::string> scene = {"builtin:default", "--size", "160x90"};
    Image demo = load(shot), plain = reference(scene);
    scene.insert(scene.end(), tone.begin(), tone.end());
    EXPECT_LE(maxDifference(demo, reference(scene)), kTolerance);
    EXPECT_GT(maxDifference(demo, plain), 40) << "the tone made no visible difference to test";
}

// On lavapipe under Xvfb (no DRI3) the frames go through X shared memory
// unless --shared-memory off; either way the frame is the headless render,
// with the panel and a resize in between, and the validation layer quiet.
TEST_F(Demo, SharedMemoryAndTheSwapchainShowTheSameFrames) {
    const std::string shared = "shown through X shared memory";
    Image expected = reference({"builtin:default", "--size", "150x100"});
    for (const char* mode : {"auto", "off"}) {
        std::string shot = path(std::string("demo_") + mode + ".png"), err;
        ASSERT_EQ(run({"demo", "builtin:default", "--device", "llvmpipe", "--shared-memory", mode, "--frames", "8",
                       "--paused", "--size", "120x80", "--at", "2:resize:150x100", "--at", "4:key:u", "--screenshot",
                       shot, "--validation"},
                      &err),
                  0)
            << err;
        EXPECT_EQ(err.find(shared) != std::string::npos, std::string(mode) == "auto") << mode << ": " << err;
        EXPECT_LE(maxDifference(load(shot), expected), kTolerance) << mode;
    }
}

// What the X server shows, read from the window while the demo runs: on
// both paths, the headless render. The demo prints a line at frame 8, by
// when the (identical, paused) frames before it have reached the server.
TEST_F(Demo, TheWindowShowsTheFrameOnBothPaths) {
    Image expected = reference({"builtin:default", "--size", "120x80"});
    for (const char* mode : {"auto", "off"}) {
        int out[2];
        ASSERT_EQ(pipe(out), 0);
        pid_t pid = fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            dup2(out[1], STDOUT_FILENO);
            close(out[0]);
            execl(ILLUM_EXECUTABLE, ILLUM_EXECUTABLE, "demo", "builtin:default", "--device", "llvmpipe",
                  "--shared-memory", mode, "--frames", "5000", "--paused", "--no-ui", "--size", "120x80", "--at",
                  "8:memory:shown", static_cast<char*>(nullptr));
            _exit(127);
        }
        close(out[1]);
        std::string printed;
        char c;
        while (printed.find("(shown)") == std::string::npos && read(out[0], &c, 1) == 1) printed += c;
        Image shown{120, 80, {}};
        std::string why;
        bool grabbed = printed.find("(shown)") != std::string::npos && grabWindow(120, 80, shown.rgb, why);
        kill(pid, SIGTERM);
        waitpid(pid, nullptr, 0);
        close(out[0]);
        ASSERT_TRUE(grabbed) << mode << ": " << (why.empty() ? "the demo ended first: " + printed : why);
        EXPECT_LE(maxDifference(shown, expected), kTolerance) << mode;
    }
}

TEST_F(Demo, AnimatedLightsMatchRenderAtTheSameTime) {
    std::string shot = path("demo.png"), err;
    ASSERT_EQ(run({"demo", "builtin:shapes", "--frames", "60", "--screenshot", shot, "--no-ui", "--size", "120x80",
                   "--validation"}, &err), 0) << err;
    // The last of 60 frames is drawn at t = 59/60 s.
    std::ostringstream time;
    time.precision(17);
    time << 59.0 * kAnimationStep;
    Image demo = load(shot);
    EXPECT_LE(maxDifference(demo, reference({"builtin:shapes", "--size", "120x80", "--time", time.str()})), kTolerance);
    // And the lights did move: the frame differs from t = 0.
    EXPECT_GT(maxDifference(demo, reference({"builtin:shapes", "--size", "120x80"})), 10);
}

TEST_F(Demo, ResizeGivesACorrectFrameAfterIt) {
    std::string before = path("before.png"), after = path("after.png"), err;
    ASSERT_EQ(run({"demo", "--frames", "12", "--no-ui", "--paused", "--size", "128x72", "--at", "3:screenshot:" + before,
                   "--at", "5:resize:150x100", "--at", "11:screenshot:" + after, "--validation"}, &err), 0) << err;
    Image a = load(before), b = load(after);
    EXPECT_EQ(a.width, 128);
    ASSERT_EQ(b.width, 150);
    ASSERT_EQ(b.height, 100);
    EXPECT_LE(maxDifference(a, reference({"--size", "128x72"})), kTolerance);
    EXPECT_LE(maxDifference(b, reference({"--size", "150x100"})), kTolerance);
}

// H cycles the shadows: scene (builtin:default marks none), on, off; each
// frame is the headless render with the same --shadows (and --rays auto).
TEST_F(Demo, ShadowsKeyGivesTheHeadlessImages) {
    std::string err;
    ASSERT_EQ(run({"demo", "--no-ui", "--paused", "--size", "96x64", "--validation", "--at", "2:key:h", "--at",
                   "2:screenshot:" + path("on.png"), "--at", "4:key:h", "--at", "4:screenshot:" + path("off.png"),
                   "--frames", "5"},
                  &err),
              0)
        << err;
    Image on = load(path("on.png")), off = load(path("off.png"));
    EXPECT_LE(maxDifference(on, reference({"--size", "96x64", "--shadows", "on"})), kTolerance);
    EXPECT_LE(maxDifference(off, reference({"--size", "96x64"})), kTolerance);
    EXPECT_GT(maxDifference(on, off), 20);  // the shadows show (in 1/255)
}

// A switch to a method whose pipelines are not made yet (Whitted's, the
// dearest) keeps the last choice up while a thread of its own compiles them:
// the frames meanwhile wait for no compile. (lavapipe compiles a pipeline's
// LLVM at its first dispatch, so the first Whitted frame after them may
// take long with a cold Mesa cache: docs/design.md.)
TEST_F(Demo, ASwitchToAMethodNotCompiledYetNeverBlocksAFrame) {
    std::string err;
    ASSERT_EQ(run({"demo", "--no-ui", "--paused", "--size", "96x64", "--validation", "--at", "2:key:4", "--frames", "30"},
                  &err),
              0)
        << err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(err, m, std::regex("([0-9]+) frames showed the last choice while the one asked for "
                                                     "compiled, the longest ([0-9.]+) ms")))
        << err;
    EXPECT_GT(std::stoi(m[1].str()), 0) << err;  // the switch came before Whitted's pipelines were made
    EXPECT_LT(std::stod(m[2].str()), 500.0) << err;
}

TEST_F(Demo, SwitchingMethodsAndTermsGivesTheHeadlessImages) {
    struct Step {
        const char* key;
        const char* shading;
        const char* specular;
    } steps[] = {{"1", "flat", "blinn"}, {"2", "gouraud", "blinn"}, {"b", "gouraud", "phong"},
                 {"3", "phong", "phong"}, {"1", "flat", "phong"}, {"b", "flat", "blinn"}};
    std::vector<std::string> args = {"demo", "builtin:default", "--no-ui", "--paused", "--size", "96x64", "--validation"};
    uint32_t frame = 2;
    for (size_t i = 0; i < std::size(steps); ++i, frame += 2) {
        args.push_back("--at");
        args.push_back(std::to_string(frame) + ":key:" + steps[i].key);
        args.push_back("--at");
        args.push_back(std::to_string(frame) + ":screenshot:" + path("step" + std::to_string(i) + ".png"));
    }
    args.push_back("--frames");
    args.push_back(std::to_string(frame));
    std::string err;
    ASSERT_EQ(run(args, &err), 0) << err;
    for (size_t i = 0; i < std::size(steps); ++i) {
        Image shot = load(path("step" + std::to_string(i) + ".png"));
        Image expected = reference({"builtin:default", "--size", "96x64", "--shading", steps[i].shading, "--specular",
                                    steps[i].specular});
        EXPECT_LE(maxDifference(shot, expected), kTolerance) << "step " << i << ": " << steps[i].shading << "/"
                                                              << steps[i].specular;
    }
}

// A fitted camera is fitted to each panel. Then with more lights than one
// uniform block holds: the frame, prepared once for all four panels, gives
// Phong's panel its light blocks too.
TEST_F(Demo, SplitViewShowsTheFourMethodsSideBySide) {
    const std::string fitted = fittedScene();
    for (const char* lights : {"0", "1100"}) {
        std::string shot = path(std::string("split_") + lights + ".png"), err;
        ASSERT_EQ(run({"demo", fitted, "--split", "--frames", "3", "--screenshot", shot, "--no-ui", "--paused", "--size",
                       "256x64", "--lights", lights, "--validation"}, &err), 0) << err;
        EXPECT_LE(maxDifference(load(shot), reference({fitted, "--shading", "flat,gouraud,phong,whitted", "--size", "64x64",
                                                       "--lights", lights})),
                  kTolerance) << lights << " lights";
    }
}

// A scene's own camera is not fitted to a split panel: it is widened, so that
// each panel (a quarter of the width) shows the whole of what the camera shows
// across the four, as a headless render with that wider field does, and not
// the second quarter of it. The perspective camera's tan(fovY/2) and the
// orthographic one's height grow fourfold.
TEST_F(Demo, SplitViewWidensASceneCameraRatherThanCropping) {
    std::ostringstream fov;
    fov.precision(17);
    fov << glm::degrees(2.0 * std::atan(4.0 * std::tan(glm::radians(45.0) * 0.5)));
    const struct {
        const char* file;
        std::string own, widened;
    } cases[] = {{"three-lights.json", "\"fov_y_deg\": 45", "\"fov_y_deg\": " + fov.str()},
                 {"orthographic.json", "\"ortho_height\": 5", "\"ortho_height\": 20"}};
    for (const auto& c : cases) {
        const std::string scene = std::string(ILLUM_SOURCE_DIR) + "/data/" + c.file;
        const std::string widened = editedScene(c.file, c.own, c.widened);
        std::string shot = path(std::string("split_") + c.file + ".png"), err;
        ASSERT_EQ(run({"demo", scene, "--split", "--frames", "3", "--screenshot", shot, "--no-ui", "--paused", "--size",
                       "256x64", "--validation"}, &err), 0) << err;
        Image split = load(shot);
        const std::vector<std::string> methods = {"--shading", "flat,gouraud,phong,whitted", "--size", "64x64"};
        std::vector<std::string> wide = {widened}, own = {scene};
        wide.insert(wide.end(), methods.begin(), methods.end());
        own.insert(own.end(), methods.begin(), methods.end());
        EXPECT_LE(maxDifference(split, reference(wide)), kTolerance) << c.file;
        EXPECT_GT(maxDifference(split, reference(own)), 20) << c.file << ": the panels are the camera's crop";
    }
}

// Ctrl+click (scripted: --at F:explain:X,Y) explains the pixel in the
// panel: the same text as 'illum explain' of that pixel, less the GPU's
// line; in the split view, as the clicked panel's method. The panel and the
// marks over the view change the frame.
TEST_F(Demo, CtrlClickExplainsThePixelAsIllumExplainDoes) {
    auto explained = [](const std::vector<std::string>& args) {
        Outcome run = runIllum(args, testing::TempDir());
        EXPECT_EQ(run.status, 0) << run.err;
        return run.out.substr(0, run.out.find("  GPU "));
    };
    std::string marked = path("marked.png"), plain = path("plain.png"), err;
    Outcome demo = runIllum({"demo", "--paused", "--size", "320x180", "--validation", "--frames", "4", "--at",
                             "1:explain:170,150", "--screenshot", marked},
                            testing::TempDir());
    ASSERT_EQ(demo.status, 0) << demo.err;
    std::string expected = explained({"explain", "--size", "320x180", "--pixel", "170,150"});
    ASSERT_NE(expected.find("Phong shading"), std::string::npos) << expected;
    EXPECT_NE(demo.out.find(expected), std::string::npos) << demo.out << "\n--- expected:\n" << expected;
    ASSERT_EQ(run({"demo", "--paused", "--size", "320x180", "--frames", "4", "--screenshot", plain}, &err), 0) << err;
    EXPECT_GT(maxDifference(load(marked), load(plain)), 20);

    const std::string fitted = fittedScene();
    Outcome split = runIllum({"demo", fitted, "--split", "--paused", "--size", "256x64", "--frames", "3", "--no-ui",
                              "--at", "1:explain:88,32", "--validation"},
                             testing::TempDir());
    ASSERT_EQ(split.status, 0) << split.err;
    std::string gouraud = explained({"explain", fitted, "--size", "64x64", "--pixel", "24,32", "--shading", "gouraud"});
    ASSERT_NE(gouraud.find("Gouraud shading"), std::string::npos) << gouraud;
    EXPECT_NE(split.out.find(gouraud), std::string::npos) << split.out << "\n--- expected:\n" << gouraud;
}

// --scale 0.5 shades each view at half its size on screen and upscales it:
// the frame is the headless render at half the size, upscaled bilinearly in
// linear light (as the blit filters on lavapipe), and a Ctrl+click explains
// the shaded pixel under the cursor.
TEST_F(Demo, ScaleShadesAFractionOfTheViewAndUpscalesIt) {
    std::string shot = path("scaled.png"), pfm = path("half.pfm"), err;
    Outcome demo = runIllum({"demo", "--scale", "0.5", "--size", "320x180", "--no-ui", "--paused", "--frames", "3",
                             "--screenshot", shot, "--validation", "--at", "1:explain:171,151"},
                            testing::TempDir());
    ASSERT_EQ(demo.status, 0) << demo.err;
    EXPECT_NE(demo.err.find("shaded each view at 160x90 (scale 0.5)"), std::string::npos) << demo.err;
    ASSERT_EQ(run({"render", "--size", "160x90", "--output", pfm}, &err), 0) << err;
    uint32_t w = 0, h = 0;
    std::vector<float> half;
    ASSERT_TRUE(readPfm(pfm, w, h, half));
    Image expected{320, 180, std::vector<unsigned char>(320 * 180 * 3)};
    auto at = [&](int x, int y, int c) {
        return half[(size_t(std::clamp(y, 0, int(h) - 1)) * w + size_t(std::clamp(x, 0, int(w) - 1))) * 3 + c];
    };
    for (int y = 0; y < 180; ++y)
        for (int x = 0; x < 320; ++x) {
            // The blit samples the half-size image at the centre of each window pixel.
            double u = (x + 0.5) * 0.5 - 0.5, v = (y + 0.5) * 0.5 - 0.5;
            int x0 = int(std::floor(u)), y0 = int(std::floor(v));
            double fx = u - x0, fy = v - y0;
            for (int c = 0; c < 3; ++c) {
                double top = (1 - fx) * at(x0, y0, c) + fx * at(x0 + 1, y0, c);
                double bottom = (1 - fx) * at(x0, y0 + 1, c) + fx * at(x0 + 1, y0 + 1, c);
                expected.rgb[(size_t(y) * 320 + x) * 3 + c] = encodeChannel(float((1 - fy) * top + fy * bottom), Encoding::Srgb);
            }
        }
    EXPECT_LE(maxDifference(load(shot), expected), kTolerance + 1);
    Outcome explain = runIllum({"explain", "--size", "160x90", "--pixel", "85,75"}, testing::TempDir());
    ASSERT_EQ(explain.status, 0) << explain.err;
    std::string text = explain.out.substr(0, explain.out.find("  GPU "));
    EXPECT_NE(demo.out.find(text), std::string::npos) << demo.out << "\n--- expected:\n" << text;
}

// The panel docks at the right: the view is the space left beside it, the
// headless render of that size, uncovered, at two window sizes; a window
// too narrow for both floats the panel over a full-size view.
TEST_F(Demo, DockedPanelLeavesTheViewUncovered) {
    const int panel = 380;  // DemoUi::kPanelWidth, without HiDPI scaling (Xvfb)
    for (auto [w, h] : {std::pair{960, 540}, std::pair{1280, 720}}) {
        std::string shot = path("docked_" + std::to_string(w) + ".png"), err;
        std::string size = std::to_string(w) + "x" + std::to_string(h);
        ASSERT_EQ(run({"demo", "--paused", "--size", size, "--frames", "3", "--screenshot", shot, "--validation"}, &err),
                  0) << err;
        Image docked = load(shot);
        ASSERT_EQ(docked.width, w);
        Image view{w - panel, h, {}};
        for (int y = 0; y < h; ++y)
            view.rgb.insert(view.rgb.end(), docked.rgb.begin() + ptrdiff_t(y) * w * 3,
                            docked.rgb.begin() + (ptrdiff_t(y) * w + view.width) * 3);
        EXPECT_LE(maxDifference(view, reference({"--size", std::to_string(w - panel) + "x" + std::to_string(h)})),
                  kTolerance) << size;
    }
}

// C turns tiled culling on: the same pixels (the procedural lights have a range).
TEST_F(Demo, CullingKeyChangesNoPixel) {
    std::string shot = path("culled.png"), err;
    ASSERT_EQ(run({"demo", "--lights", "32", "--no-ui", "--paused", "--size", "160x90", "--frames", "3", "--at",
                   "1:key:c", "--screenshot", shot, "--validation"}, &err), 0) << err;
    EXPECT_LE(maxDifference(load(shot), reference({"--lights", "32", "--size", "160x90"})), kTolerance);
}

// --target-ms moves the scale toward the frame time: down for one that no
// frame meets, and no higher than --scale for one that every frame meets.
TEST_F(Demo, TargetMsAdjustsTheScale) {
    auto lastScale = [&](const std::vector<std::string>& extra) {
        std::vector<std::string> args = {"demo", "--size", "160x90", "--no-ui", "--paused", "--frames", "95"};
        args.insert(args.end(), extra.begin(), extra.end());
        std::string err;
        EXPECT_EQ(run(args, &err), 0) << err;
        size_t at = err.find("(scale ");
        return at == std::string::npos ? -1.0 : std::strtod(err.c_str() + at + 7, nullptr);
    };
    double unreachable = lastScale({"--target-ms", "0.001"});
    EXPECT_GT(unreachable, 0.0);
    EXPECT_LE(unreachable, 0.5);  // three adjustments of at most a quarter each
    EXPECT_EQ(lastScale({"--target-ms", "100000", "--scale", "0.75"}), 0.75);
}

TEST_F(Demo, DebugViewsAndThePanelRunWithoutValidationMessages) {
    std::string shot = path("ui.png"), err;
    std::vector<std::string> args = {"demo", "builtin:shapes", "--frames", "16", "--screenshot", shot,
                                     "--size", "480x320", "--lights", "8", "--validation"};
    for (int f = 2; f < 14; f += 2) {  // every debug view, then back to shaded; more lights; the split view
        args.push_back("--at");
        args.push_back(std::to_string(f) + ":key:v");
    }
    for (const char* a : {"3:key:plus", "5:key:minus", "7:key:s", "9:key:space", "11:key:r", "13:key:s"}) {
        args.push_back("--at");
        args.push_back(a);
    }
    ASSERT_EQ(run(args, &err), 0) << err;
    Image ui = load(shot);
    EXPECT_EQ(ui.width, 480);
    // The panel is drawn: the frame differs from the headless render there.
    EXPECT_GT(maxDifference(ui, reference({"builtin:shapes", "--size", "480x320", "--lights", "8"})), 20);
}

// Resident memory printed by --at FRAME:memory:LABEL, in KiB; 0 if absent.
uint64_t residentKiB(const std::string& output, const std::string& label) {
    std::string marker = "(" + label + "): resident memory ";
    size_t at = output.find(marker);
    return at == std::string::npos ? 0 : std::strtoull(output.c_str() + at + marker.size(), nullptr, 10);
}

// 2,000 frames with the lights animated, the panel drawn and the window
// resized every 100 frames (each a new swapchain, views and framebuffers).
// Memory is read after the first two resizes, when every size has been seen
// once, and at the end. It grows by about 200 KiB on lavapipe; the bound of
// 2 MiB fails a leak of 4 KiB a frame (measured: 4 MiB more by the end).
// Under AddressSanitizer (the sanitize preset) the resident size says less:
// ASan's quarantine of freed memory moved it by up to 46 MiB between the
// readings (Debian 13, clang 19), so the child runs without one, and even
// then ASan's own records (every new allocation stack it sees) grew it by
// 1-3 MiB. There the bound is 8 MiB, which a leak of 5 KiB a frame passes;
// the default build's 2 MiB, on both releases, is the leak check, and
// LeakSanitizer reports any unreachable block at exit.
// `frames` frames, a resize every 100, the resident size read at frame 200
// (after a resize to each size), half-way and at the last frame.
void longRunKeepsMemoryFlatAndValidationQuiet(int frames, const std::string& dir) {
#ifdef ILLUM_SANITIZE
    constexpr uint64_t kGrowthBoundKiB = 8192;
    const char* inherited = std::getenv("ASAN_OPTIONS");
    const std::vector<std::string> env = {std::string("ASAN_OPTIONS=") + (inherited ? inherited : "") +
                                          ":quarantine_size_mb=0"};
#else
    constexpr uint64_t kGrowthBoundKiB = 2048;
    const std::vector<std::string> env;
#endif
    std::string shot = dir + "/last.png", err;
    std::string middle = std::to_string(200 + (frames - 200) / 2), last = std::to_string(frames - 1);
    std::vector<std::string> args = {"demo", "builtin:shapes", "--lights", "16", "--size", "96x64", "--frames",
                                     std::to_string(frames), "--screenshot", shot, "--validation",
                                     "--at", "200:memory:start", "--at", middle + ":memory:middle", "--at", last + ":memory:end"};
    for (int frame = 100; frame < frames; frame += 100) {
        args.push_back("--at");
        args.push_back(std::to_string(frame) + ":resize:" + (frame / 100 % 2 ? "112x72" : "96x64"));
    }
    ASSERT_EQ(run(args, &err, env), 0) << err;
    uint64_t start = residentKiB(err, "start"), half = residentKiB(err, "middle"), end = residentKiB(err, "end");
    ASSERT_GT(start, 0u) << err;
    ASSERT_GT(half, 0u) << err;
    ASSERT_GT(end, 0u) << err;
    EXPECT_LE(end, start + kGrowthBoundKiB) << "start " << start << " KiB, middle " << half << " KiB, end " << end << " KiB";
    EXPECT_LE(half, start + kGrowthBoundKiB) << "start " << start << " KiB, middle " << half << " KiB";
    // The last resize: 112x72 after an odd hundred, 96x64 after an even one.
    EXPECT_EQ(load(shot).width, (frames - 1) / 100 % 2 ? 112 : 96);
    // --validation makes any message a failure (exit 1); none is printed either.
    EXPECT_EQ(err.find("validation"), std::string::npos) << err;
}

// The full tier's soak.
TEST_F(Demo, TwoThousandFramesWithResizesKeepMemoryFlatAndValidationQuiet) {
    longRunKeepsMemoryFlatAndValidationQuiet(2000, dir_);
}

// The quick tier's sample of it: the same run cut to 400 frames, three
// resizes. Its readings are 200 frames apart, too few for the 2 MiB bound to
// catch a small leak a frame; the soak's 1,800 are.
TEST_F(Demo, FourHundredFramesWithResizesKeepMemoryFlatAndValidationQuiet) {
    longRunKeepsMemoryFlatAndValidationQuiet(400, dir_);
}

// The demo's own objects (window, swapchain, frame sync, panel, frames) on
// every failure path: each allocation in turn (fault_sweep.h), the
// background compiler's pipelines among them, and a lost device at each
// submission. Under the sweeps that compiler works
// on the frames' thread, so that the points keep one order.
// `sharedMemory`: auto (under Xvfb on lavapipe, no swapchain: the frames go
// through X shared memory) or off (the Vulkan swapchain).
std::vector<std::string> demoSweepCommand(const std::string& shot, const char* sharedMemory) {
    return {"demo", "builtin:shapes", "--frames", "2", "--size", "64x48", "--validation", "--screenshot", shot,
            "--shared-memory", sharedMemory};
}

// Each sweep's `Every` form is in the full tier, its `Sample` form in the
// quick one (tests/README.md, "Tiers").
void demoAllocationsFailCleanly(Sweep kind, const std::string& dir) {
    std::string shot = dir + "/shot.png";
    // The swapchain's path, the one with more objects of its own (the shared-memory
    // path's one image is an Image like the renderer's, which this sweep fails too).
    // The sample ends at the first frame's first pipeline: the window's
    // objects and the frames' targets come before it; after it come the
    // pipelines, whose sites the render sweeps' samples fail, and the
    // second frame, whose failure unwinds as the lost-device sample's does.
    SweepResult allocations =
        sweepFaults(kind, "ILLUM_FAIL_ALLOCATION", demoSweepCommand(shot, "off"), shot, dir, "vkCreateShaderModule");
    EXPECT_GE(allocations.faultPoints, 100);  // the renderer's, the pipelines', the window's
    // The window's own objects are among the points, and each one's failure was tried.
    for (const char* call : {"vkCreateSwapchainKHR", "vkCreateSemaphore", "vkCreateFence", "vkCreateFramebuffer",
                             "vkAllocateCommandBuffers", "vkCreateRenderPass"}) {
        EXPECT_TRUE(allocations.calls.count(call)) << call;
        EXPECT_TRUE(anyContains(allocations.errors, std::string(call) + " returned")) << call;
    }
    std::printf("demo: %d allocation fault points, %d tried\n", allocations.faultPoints, allocations.runs);
}

// Every point, some 115 runs.
TEST_F(Demo, EveryAllocationCanFailCleanly) { demoAllocationsFailCleanly(Sweep::Every, dir_); }
TEST_F(Demo, SampledAllocationsFailCleanly) { demoAllocationsFailCleanly(Sweep::Sample, dir_); }

void aLostDeviceEndsTheDemoCleanly(Sweep kind, const std::string& dir) {
    std::string shot = dir + "/shot.png";
    SweepResult submissions = sweepFaults(kind, "ILLUM_FAIL_SUBMIT", demoSweepCommand(shot, "auto"), shot, dir);
    EXPECT_GE(submissions.faultPoints, 2);  // at least the two frames (an upload submits only where memory is not mapped)
    for (const std::string& e : submissions.errors)
        EXPECT_NE(e.find("VK_ERROR_DEVICE_LOST"), std::string::npos) << e;
}

TEST_F(Demo, ALostDeviceAtAnySubmissionEndsItCleanly) { aLostDeviceEndsTheDemoCleanly(Sweep::Every, dir_); }
TEST_F(Demo, ALostDeviceAtSampledSubmissionsEndsItCleanly) { aLostDeviceEndsTheDemoCleanly(Sweep::Sample, dir_); }

TEST_F(Demo, BadFlagsAreUsageErrors) {
    std::string err;
    EXPECT_EQ(run({"demo", "--screenshot", path("x.png")}, &err), 2);
    EXPECT_NE(err.find("needs --frames"), std::string::npos) << err;
    EXPECT_EQ(run({"demo", "--present", "sometimes"}, &err), 2);
    EXPECT_EQ(run({"demo", "--shared-memory", "on"}, &err), 2);
    EXPECT_NE(err.find("--shared-memory: unknown choice 'on' (auto, off)"), std::string::npos) << err;
    EXPECT_EQ(run({"demo", "--at", "3:key:f13"}, &err), 2);
    EXPECT_NE(err.find("unknown key 'f13'"), std::string::npos) << err;
    EXPECT_EQ(run({"demo", "--at", "3:explain:12"}, &err), 2);
    EXPECT_NE(err.find("explain needs X,Y"), std::string::npos) << err;
    for (const char* bad : {"0", "1.5", "half"}) {
        EXPECT_EQ(run({"demo", "--scale", bad}, &err), 2) << bad;
        EXPECT_NE(err.find("--scale: "), std::string::npos) << err;
    }
    EXPECT_EQ(run({"demo", "--target-ms", "-5"}, &err), 2);
    EXPECT_EQ(run({"demo", "--shading", "flat,phong"}, &err), 2);
    EXPECT_EQ(run({"demo", "missing.json", "--frames", "1"}, &err), 1);
    EXPECT_NE(err.find("missing.json: no such file"), std::string::npos) << err;
}

TEST(OrbitCamera, StartsAtTheSceneCameraAndResets) {
    Camera c;
    c.eye = {1.0f, 2.0f, 5.0f};
    c.target = {0.0f, 0.5f, 0.0f};
    OrbitCamera orbit(c);
    EXPECT_EQ(orbit.camera().eye, c.eye);
    orbit.orbit(30.0, -10.0);
    orbit.zoom(2.0);
    Camera moved = orbit.camera();
    EXPECT_NEAR(glm::length(moved.eye - moved.target), glm::length(c.eye - c.target) * 0.81f, 1e-4f);
    EXPECT_GT(glm::length(moved.eye - c.eye), 0.1f);
    orbit.orbit(-30.0, 10.0);  // undoing the orbit puts the eye back on its ray
    Camera back = orbit.camera();
    glm::vec3 a = glm::normalize(back.eye - back.target), b = glm::normalize(c.eye - c.target);
    EXPECT_NEAR(glm::dot(a, b), 1.0f, 1e-5f);
    orbit.pan(10.0, 0.0, 100);
    EXPECT_GT(glm::length(orbit.camera().target - c.target), 1e-3f);
    orbit.reset();
    EXPECT_EQ(orbit.camera().eye, c.eye);
    EXPECT_EQ(orbit.camera().target, c.target);
}

}  // namespace
}  // namespace illum::test

int main(int argc, char** argv) {
    testing::InitGoogleTest(&argc, argv);
    testing::AddGlobalTestEnvironment(new illum::test::Xvfb);
    return RUN_ALL_TESTS();
}
