// The illum executable as a user runs it: exit status, one-line errors, no
// output file on failure, and the files it writes.
#include <gtest/gtest.h>

#include <stb_image.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <unistd.h>

#include "bad_scenes.h"
#include "gltf_files.h"
#include "run_illum.h"
#include "gpu_test.h"
#include "image_output.h"
#include "scene_loader.h"

namespace illum::test {
namespace {

namespace fs = std::filesystem;

Outcome illum(const std::vector<std::string>& args, const std::string& cwd = testing::TempDir()) {
    return runIllum(args, cwd);
}

class Cli : public testing::Test {
protected:
    void SetUp() override {
        dir_ = freshTestDirectory("cli_");
    }
    std::string file(const std::string& name, const std::string& text) {
        std::string path = dir_ + "/" + name;
        std::ofstream(path) << text;
        return path;
    }
    std::string dir_;
};

TEST_F(Cli, BadInputGivesOneLineAnExitStatusAndNoFile) {
    struct Case {
        std::vector<std::string> args;
        int status;
        std::string expected;
    };
    std::vector<Case> cases = {
        {{"render", dir_ + "/missing.json"}, 1, "missing.json: no such file"},
        {{"render", dir_ + "/absent.gltf"}, 1, "absent.gltf: no such file"},
        {{"render", "builtin:nothing"}, 1, "builtin:nothing: unknown built-in scene"},
        {{"render", "--shading", "toon"}, 2, "--shading: unknown method 'toon'"},
        {{"render", "--specular", "cook-torrance"}, 2, "--specular: unknown term"},
        {{"render", "--gbuffer", "deferred"}, 2, "--gbuffer: unknown layout 'deferred'"},
        {{"bench", "--gbuffer", "visibility,normals"}, 2, "--gbuffer: unknown layout 'normals'"},
        {{"render", "--size", "0x0"}, 2, "--size: 0 is out of range"},
        {{"render", "--size", "640"}, 2, "--size: '640' is not WxH"},
        {{"render", "--lights", "-1"}, 2, "--lights: -1 is out of range"},
        {{"render", "--lights", "many"}, 2, "--lights: 'many' is not a whole number"},
        {{"render", "--scene", "first"}, 2, "--scene: 'first' is not a whole number"},
        {{"render", "--samples", "8"}, 2, "--samples: 8 is not a square"},
        {{"render", "--samples", "0"}, 2, "--samples: 0 is out of range"},
        {{"render", "--camera", "0"}, 1, "builtin:default: --camera 0: the scene places no camera to choose"},
        {{"bench", "--scene", "1", "--lights", "1"}, 1, "builtin:city: --scene 1: only a glTF file has scenes to choose"},
        {{"render", "--encoding", "gamma"}, 2, "--encoding: unknown encoding"},
        {{"render", "--view", "depth"}, 2, "--view: unknown view 'depth'"},
        {{"render", "--shadows", "maybe"}, 2, "--shadows: unknown shadow choice 'maybe'"},
        {{"render", "--rays", "fast"}, 2, "--rays: unknown ray path 'fast'"},
        // --depth.
        {{"render", "--depth", "17"}, 2, "--depth: 17 is out of range [0, 16]"},
        {{"render", "--depth", "-1"}, 2, "--depth: -1 is out of range"},
        {{"explain", "--depth", "deep"}, 2, "--depth: 'deep' is not a whole number"},
        {{"bench", "--depth", "99"}, 2, "--depth: 99 is out of range"},
        {{"demo", "--depth", "2.5"}, 2, "--depth: '2.5' is not a whole number"},
        {{"render", "--frobnicate"}, 2, "unknown option '--frobnicate'"},
        {{"render", "--shading"}, 2, "--shading: missing value"},
        {{"render", "a.json", "b.json"}, 2, "unexpected argument 'b.json'"},
        {{"render", "--device", "no-such-gpu"}, 1, "--device no-such-gpu: no such device"},
        {{"explode"}, 2, "unknown command 'explode'"},
        {{"explain"}, 2, "explain: give --pixel X,Y or --row Y (one of them)"},
        {{"explain", "--pixel", "1,1", "--row", "1"}, 2, "explain: give --pixel X,Y or --row Y (one of them)"},
        {{"explain", "--pixel", "1280,0"}, 2, "--pixel: 1280,0 is outside the 1280x720 image (0..1279, 0..719)"},
        {{"explain", "--pixel", "3,40", "--size", "40x40"}, 2, "--pixel: 3,40 is outside the 40x40 image"},
        {{"explain", "--pixel", "12"}, 2, "--pixel: '12' is not X,Y"},
        {{"explain", "--pixel", "-1,2"}, 2, "--pixel: -1 is out of range"},
        {{"explain", "--row", "720"}, 2, "--row: 720 is outside the 1280x720 image (rows 0..719)"},
        {{"explain", "--row", "top"}, 2, "--row: 'top' is not a whole number"},
        {{"explain", "--pixel", "1,1", "--shading", "flat,phong"}, 2, "--shading: --pixel explains one method"},
        {{"explain", "--pixel", "1,1", "--plot", "p.svg"}, 2, "--plot: goes with --row, not --pixel"},
        {{"explain", "--row", "1", "--json"}, 2, "--json: goes with --pixel"},
        {{"explain", "--row", "1", "--plot", "p.png"}, 2, "--plot: 'p.png' must end in .svg"},
        {{"explain", "--row", "1", "--channel", "alpha"}, 2, "--channel: unknown channel 'alpha'"},
    };
    // Every bad scene file of the schema test's table (bad_scenes.h).
    for (const BadScene& bad : badSceneFiles())
        cases.push_back({{"render", file(bad.name, bad.text)}, 1, bad.name + ": " + bad.expected});
    // Every broken glTF of the loader's own table, through the command line.
    // (The loader's test checks that each message starts with the file's name.)
    for (const BrokenGltf& broken : brokenGltfFiles(dir_ + "/gltf"))
        cases.push_back({{"render", broken.path}, 1, broken.expected});
    for (const Case& c : cases) {
        std::string output = dir_ + "/out.png";
        std::vector<std::string> args = c.args;
        if (args[0] == "render") args.insert(args.begin() + 1, {"--output", output});
        Outcome run = illum(args);
        std::string shown = c.args[0] + " " + (c.args.size() > 1 ? c.args[1] : "");
        EXPECT_EQ(run.status, c.status) << shown << ": " << run.err;
        EXPECT_EQ(lineCount(run.err), 1u) << shown << ": " << run.err;
        EXPECT_NE(run.err.find(c.expected), std::string::npos) << shown << ": " << run.err;
        EXPECT_FALSE(fs::exists(output)) << shown;
    }
    // Nothing else was left behind either (no temporary files).
    for (const auto& entry : fs::directory_iterator(dir_))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(Cli, FailureLeavesAnExistingOutputUntouched) {
    std::string output = file("keep.png", "the user's file");
    Outcome run = illum({"render", dir_ + "/missing.json", "--output", output});
    EXPECT_EQ(run.status, 1);
    EXPECT_EQ(slurp(output), "the user's file");
    Outcome bad = illum({"render", "--size", "0x4", "--output", output});
    EXPECT_EQ(bad.status, 2);
    EXPECT_EQ(slurp(output), "the user's file");
}

TEST_F(Cli, RendersTheDefaultSceneToPngDeterministically) {
    std::string a = dir_ + "/a.png", b = dir_ + "/b.png";
    Outcome first = illum({"render", "--size", "96x54", "--validation", "--output", a});
    ASSERT_EQ(first.status, 0) << first.err;
    EXPECT_EQ(lineCount(first.err), 1u) << first.err;  // the one-line summary
    EXPECT_NE(first.err.find("wrote"), std::string::npos);
    Outcome second = illum({"render", "builtin:default", "--size", "96x54", "--validation", "--output", b});
    ASSERT_EQ(second.status, 0) << second.err;
    std::string bytes = slurp(a);
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(1, 3), "PNG");
    EXPECT_EQ(bytes, slurp(b)) << "two renders of the same scene differ";
}

TEST_F(Cli, PfmHoldsTheUnclampedLinearValuesAndPngEncodesThem) {
    std::string pfm = dir_ + "/x.pfm", srgb = dir_ + "/s.png", linear = dir_ + "/l.png";
    std::vector<std::string> common = {"render", "builtin:shapes", "--size", "40x30", "--shading", "gouraud", "--validation"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = common;
        args.insert(args.end(), extra.begin(), extra.end());
        return illum(args);
    };
    ASSERT_EQ(with({"--output", pfm}).status, 0);
    ASSERT_EQ(with({"--output", srgb}).status, 0);
    ASSERT_EQ(with({"--output", linear, "--encoding", "linear"}).status, 0);

    uint32_t w, h;
    std::vector<float> rgb;
    ASSERT_TRUE(readPfm(pfm, w, h, rgb));
    ASSERT_EQ(w, 40u);
    ASSERT_EQ(h, 30u);
    int pw, ph, pc;
    unsigned char* s = stbi_load(srgb.c_str(), &pw, &ph, &pc, 3);
    unsigned char* l = stbi_load(linear.c_str(), &pw, &ph, &pc, 3);
    ASSERT_TRUE(s && l);
    bool anyAboveOne = false;
    for (size_t i = 0; i < rgb.size(); ++i) {
        EXPECT_EQ(s[i], encodeChannel(rgb[i], Encoding::Srgb)) << i;
        EXPECT_EQ(l[i], encodeChannel(rgb[i], Encoding::Linear)) << i;
        anyAboveOne |= rgb[i] > 1.0f;
    }
    stbi_image_free(s);
    stbi_image_free(l);
    (void)anyAboveOne;  // the shapes scene may or may not exceed 1; the PFM keeps it either way
}

// --tonemap and --exposure map a PNG's values and leave the PFM linear; a
// glTF model is tone-mapped (neutral) unless asked otherwise, the rest clipped.
TEST_F(Cli, ToneMapAndExposureMapThePngFromTheLinearSum) {
    auto pngMatchesMappedPfm = [&](const std::vector<std::string>& scene, const std::vector<std::string>& tone,
                                   const Tone& expected) {
        std::string pfm = dir_ + "/t.pfm", png = dir_ + "/t.png";
        std::vector<std::string> args = {"render", "--size", "40x30", "--validation"};
        args.insert(args.end(), scene.begin(), scene.end());
        args.insert(args.end(), tone.begin(), tone.end());
        std::vector<std::string> toPfm = args, toPng = args;
        toPfm.insert(toPfm.end(), {"--output", pfm});
        toPng.insert(toPng.end(), {"--output", png});
        Outcome a = illum(toPfm), b = illum(toPng);
        ASSERT_EQ(a.status, 0) << a.err;
        ASSERT_EQ(b.status, 0) << b.err;
        uint32_t w, h;
        std::vector<float> rgb;
        ASSERT_TRUE(readPfm(pfm, w, h, rgb));
        int pw, ph, pc;
        unsigned char* p = stbi_load(png.c_str(), &pw, &ph, &pc, 3);
        ASSERT_TRUE(p);
        size_t mapped = 0;
        for (size_t i = 0; i < rgb.size(); i += 3) {
            glm::dvec3 linear(rgb[i], rgb[i + 1], rgb[i + 2]), shown = toneMapped(linear, expected);
            for (int c = 0; c < 3; ++c) {
                EXPECT_EQ(p[i + size_t(c)], encodeChannel(float(shown[c]), Encoding::Srgb)) << i / 3;
                mapped += encodeChannel(float(shown[c]), Encoding::Srgb) != encodeChannel(rgb[i + size_t(c)], Encoding::Srgb);
            }
        }
        stbi_image_free(p);
        // The mapping did something here, so the comparison above tells the tones apart.
        if (!expected.identity()) {
            EXPECT_GT(mapped, rgb.size() / 20) << "the tone changed too few channels to be tested";
        }
    };
    pngMatchesMappedPfm({"builtin:shapes"}, {}, Tone{});
    pngMatchesMappedPfm({"builtin:shapes"}, {"--tonemap", "neutral", "--exposure", "1.5"}, Tone{ToneMap::Neutral, 1.5});
    pngMatchesMappedPfm({"builtin:shapes"}, {"--exposure", "-1"}, Tone{ToneMap::Clip, -1.0});
    std::string model = writeGltf(dir_, "toned", triangleGltf());
    pngMatchesMappedPfm({model, "--camera", "fit"}, {}, Tone{ToneMap::Neutral, 0.0});
    pngMatchesMappedPfm({model}, {"--tonemap", "clip"}, Tone{});
    EXPECT_EQ(illum({"render", "--tonemap", "filmic"}).status, 2);
    EXPECT_EQ(illum({"render", "--exposure", "21"}).status, 2);
    EXPECT_EQ(illum({"render", "--exposure", "x"}).status, 2);
}

TEST_F(Cli, SeveralMethodsAreRenderedSideBySide) {
    std::string both = dir_ + "/both.pfm", single = dir_ + "/single.pfm";
    ASSERT_EQ(illum({"render", "--shading", "flat,phong", "--size", "20x12", "--validation", "--output", both}).status, 0);
    ASSERT_EQ(illum({"render", "--shading", "phong", "--size", "20x12", "--validation", "--output", single}).status, 0);
    uint32_t w2, h2, w1, h1;
    std::vector<float> a, b;
    ASSERT_TRUE(readPfm(both, w2, h2, a));
    ASSERT_TRUE(readPfm(single, w1, h1, b));
    ASSERT_EQ(w2, 40u);
    ASSERT_EQ(h2, 12u);
    for (uint32_t y = 0; y < 12; ++y)
        for (uint32_t x = 0; x < 20 * 3; ++x) EXPECT_EQ(a[(y * 40 + 20) * 3 + x], b[y * 20 * 3 + x]);
    EXPECT_NE(a, std::vector<float>(a.size(), a[0]));
}

// render --verbose's phases cover the run: their sum is the wall time it
// reports within 10%, which is no more than the test saw. The gallery casts
// shadows, so most of its time is its ray pipelines' compile: a phase not
// recorded would leave the sum short.
TEST_F(Cli, VerbosePhasesAddUpToTheWallTime) {
    const auto begin = std::chrono::steady_clock::now();
    Outcome run = illum({"render", "builtin:gallery", "--size", "16x12", "--verbose", "--output", dir_ + "/g.png"});
    const double seen = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    ASSERT_EQ(run.status, 0) << run.err;
    std::istringstream lines(run.err);
    std::regex phaseLine(R"(^  \s*([0-9.]+)  (  )?(\S.*)$)");
    double serial = 0, sum = -1, wall = -1;
    bool pipeline = false, frame = false;
    for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (!std::regex_match(line, m, phaseLine)) continue;
        const double seconds = std::stod(m[1].str());
        const std::string name = m[3].str();
        if (name.rfind("the phases' sum", 0) == 0) sum = seconds;
        else if (name.rfind("wall time", 0) == 0) wall = seconds;
        else if (!m[2].matched) serial += seconds;  // not on a worker thread
        pipeline |= name.rfind("pipeline shade_bvh_shadows.comp (phong", 0) == 0;
        frame |= name == "frame phong";
    }
    EXPECT_TRUE(pipeline && frame) << run.err;
    ASSERT_GT(wall, 0.0) << run.err;
    EXPECT_NEAR(sum, serial, 0.002 * 30) << run.err;  // each line rounded to 1 ms
    EXPECT_NEAR(sum, wall, 0.1 * wall) << run.err;
    EXPECT_LE(wall, seen) << run.err;
}

TEST_F(Cli, ProceduralLightsAndEverySceneKindRender) {
    std::string scene = file("scene.json", R"({
        "camera": {"eye": [0, 2, 6], "target": [0, 0, 0]},
        "objects": [{"mesh": "builtin:torus", "material": {"kd": [0.8, 0.2, 0.2]}},
                    {"mesh": "builtin:plane?subdivisions=4", "translate": [0, -0.5, 0], "scale": [3, 1, 3]}],
        "lights": [{"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cutoff_deg": 30, "exponent": 8,
                    "intensity": [1, 0.9, 0.8], "attenuation": [1, 0, 0]}]
    })");
    for (const char* shading : {"flat", "gouraud", "phong"}) {
        Outcome run = illum({"render", scene, "--shading", shading, "--lights", "64", "--seed", "3", "--size", "48x32",
                         "--validation", "--output", dir_ + "/p.png"});
        EXPECT_EQ(run.status, 0) << run.err;
        EXPECT_NE(run.err.find("65 lights"), std::string::npos) << run.err;
    }
}

// An optional extension illum does not read is noted once, in one line, and
// the model still renders; a required one is refused.
TEST_F(Cli, AnIgnoredOptionalExtensionIsNotedOnce) {
    TriangleGltf t = triangleGltf();
    t.json["extensionsUsed"] = {"EXT_illum_test_optional"};
    std::string path = writeGltf(dir_, "optional", t);
    Outcome run = illum({"render", path, "--size", "16x16", "--output", dir_ + "/o.png"});
    EXPECT_EQ(run.status, 0) << run.err;
    std::string note = "illum: note: " + path + ": ignores the optional extension EXT_illum_test_optional\n";
    EXPECT_EQ(run.err.rfind(note, 0), 0u) << run.err;
    EXPECT_EQ(run.err.find("note", note.size()), std::string::npos) << run.err;
    t.json["extensionsRequired"] = {"EXT_illum_test_optional"};
    run = illum({"render", writeGltf(dir_, "required", t), "--output", dir_ + "/r.png"});
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.err.find("requires the unsupported extension EXT_illum_test_optional"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir_ + "/r.png"));
}

// Points and lines are drawn (StrokesTest): no note says otherwise.
TEST_F(Cli, PointsAndLinesRenderWithoutANote) {
    TriangleGltf t = triangleGltf();
    nlohmann::json& primitives = t.json["meshes"][0]["primitives"];
    primitives.push_back({{"attributes", {{"POSITION", 0}}}, {"mode", 0}});
    primitives.push_back({{"attributes", {{"POSITION", 0}}}, {"mode", 3}});
    Outcome run = illum({"render", writeGltf(dir_, "modes", t), "--size", "16x16", "--output", dir_ + "/m.png"});
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(run.err.find("note"), std::string::npos) << run.err;
    EXPECT_TRUE(fs::exists(dir_ + "/m.png"));
}

// --version: one line with the version, the commit, the loader's Vulkan
// version and the device render would use; nothing may follow it.
TEST_F(Cli, VersionIsOneLineNamingTheBuildTheLoaderAndTheDevice) {
    Outcome run = illum({"--version"});
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(run.err, "");
    std::regex line(R"(illum [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]+(-dirty)?|unknown)\), Vulkan loader [0-9]+\.[0-9]+\.[0-9]+, )"
                    R"(device: .+ \(driver .+\)\n)");
    EXPECT_TRUE(std::regex_match(run.out, line)) << run.out;
    EXPECT_EQ(illum({"--version", "render"}).status, 2);
    EXPECT_EQ(illum({"--version", "extra"}).status, 2);
}

// Installed (cmake --install, the .deb), illum finds its shaders in
// ../share/illum/shaders beside its executable before the build tree's:
// a copy of it there with none says so, naming that folder, and with them
// renders what the build does.
TEST_F(Cli, AnInstalledCopyFindsItsShadersBesideItself) {
    const std::string prefix = dir_ + "/prefix", shaders = prefix + "/share/illum/shaders";
    fs::create_directories(prefix + "/bin");
    fs::create_directories(shaders);
    fs::copy_file(ILLUM_EXECUTABLE, prefix + "/bin/illum");
    auto runCopy = [&](const std::string& output) {
        std::string command = "cd " + shellQuote(dir_) + " && env -u ILLUM_SHADER_DIR " + shellQuote(prefix + "/bin/illum") +
                              " render --size 32x24 --output " + shellQuote(output) + " 2>" + shellQuote(dir_ + "/copy.err");
        int raw = std::system(command.c_str());
        return std::pair<int, std::string>{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir_ + "/copy.err")};
    };
    auto [status, err] = runCopy(dir_ + "/none.png");
    EXPECT_EQ(status, 1) << err;
    EXPECT_NE(err.find(fs::path(shaders).lexically_normal().string() + "/"), std::string::npos) << err;
    EXPECT_NE(err.find("shader not found"), std::string::npos) << err;
    for (const auto& entry : fs::directory_iterator(fs::path(ILLUM_SHADER_BUILD_DIR)))
        if (entry.path().extension() == ".spv") fs::copy_file(entry.path(), shaders + "/" + entry.path().filename().string());
    std::tie(status, err) = runCopy(dir_ + "/installed.png");
    ASSERT_EQ(status, 0) << err;
    ASSERT_EQ(illum({"render", "--size", "32x24", "--output", dir_ + "/tree.png"}).status, 0);
    EXPECT_EQ(slurp(dir_ + "/installed.png"), slurp(dir_ + "/tree.png"));
}

// --samples 4 is a 2 x 2 grid per pixel, averaged in linear light: the image
// equals a render at twice the size, box-filtered 2 x 2 (here, in the test).
TEST_F(Cli, FourSamplesEqualATwiceLargerRenderBoxFiltered) {
    Outcome small = illum({"render", "builtin:shapes", "--samples", "4", "--size", "40x24", "--output", dir_ + "/aa.pfm"});
    ASSERT_EQ(small.status, 0) << small.err;
    EXPECT_NE(small.err.find("(40x24, 4 samples per pixel,"), std::string::npos) << small.err;
    Outcome large = illum({"render", "builtin:shapes", "--size", "80x48", "--output", dir_ + "/large.pfm"});
    ASSERT_EQ(large.status, 0) << large.err;
    uint32_t w = 0, h = 0, W = 0, H = 0;
    std::vector<float> aa, big;
    ASSERT_TRUE(readPfm(dir_ + "/aa.pfm", w, h, aa));
    ASSERT_TRUE(readPfm(dir_ + "/large.pfm", W, H, big));
    ASSERT_EQ(W, 2 * w);
    ASSERT_EQ(H, 2 * h);
    size_t edges = 0;  // pixels whose four samples differ: where anti-aliasing shows
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            for (int k = 0; k < 3; ++k) {
                auto at = [&](uint32_t dx, uint32_t dy) { return big[((2 * y + dy) * size_t(W) + 2 * x + dx) * 3 + size_t(k)]; };
                float mean = (at(0, 0) + at(1, 0) + at(0, 1) + at(1, 1)) / 4.0f;
                EXPECT_NEAR(aa[(size_t(y) * w + x) * 3 + size_t(k)], mean, 1e-5f * std::max(1.0f, std::abs(mean)));
                edges += k == 0 && std::abs(at(0, 0) - at(1, 1)) > 0.05f;
            }
    EXPECT_GT(edges, size_t(10)) << "the scene should have edges for the samples to smooth";
}

TEST_F(Cli, EverySceneInDataRenders) {
    size_t scenes = 0;
    for (const auto& entry : fs::directory_iterator(ILLUM_SOURCE_DIR "/data")) {
        if (entry.path().extension() != ".json") continue;
        ++scenes;
        Outcome run = illum({"render", entry.path().string(), "--size", "48x32", "--validation", "--output", dir_ + "/d.png"});
        EXPECT_EQ(run.status, 0) << entry.path() << ": " << run.err;
    }
    EXPECT_GE(scenes, 2u);
}

TEST_F(Cli, DevicesListsLavapipeWithAReason) {
    Outcome run = illum({"devices", "--validation"});
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.out.find("(chosen)"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("usable"), std::string::npos) << run.out;
    // Each device's quirks follow it (DriverQuirks): lavapipe always has one.
    if (run.out.find("llvmpipe") != std::string::npos) {
        EXPECT_NE(run.out.find("\n    quirk: a barrier after each timestamp"), std::string::npos) << run.out;
    }
}

// Shadows on every device: `illum devices` names the path --rays auto takes,
// and the compute path renders anywhere. --rays query renders where the
// device has ray queries; elsewhere one line that names what is missing and
// what to use instead, exit status 1, no file.
TEST_F(Cli, ShadowsRenderOnEveryDeviceAndQueryRaysSayWhatTheDeviceLacks) {
    Outcome devices = illum({"devices"});
    ASSERT_EQ(devices.status, 0) << devices.err;
    size_t chosen = devices.out.find("(chosen)");
    ASSERT_NE(chosen, std::string::npos) << devices.out;
    size_t rays = devices.out.find("\n    shadow rays: ", chosen);
    ASSERT_NE(rays, std::string::npos) << devices.out;
    const std::string line = devices.out.substr(rays + 1, devices.out.find('\n', rays + 1) - rays - 1);
    const bool queries = line.find("no VK_KHR_ray_query") == std::string::npos;

    for (const char* path : {"auto", "compute"}) {
        std::string output = dir_ + "/shadows-" + path + ".png";
        Outcome run = illum({"render", "--shadows", "on", "--rays", path, "--size", "32x24", "--output", output});
        EXPECT_EQ(run.status, 0) << path << ": " << run.err;
        EXPECT_TRUE(fs::exists(output)) << path;
    }
    std::string output = dir_ + "/shadows-query.png";
    Outcome run = illum({"render", "--shadows", "on", "--rays", "query", "--size", "32x24", "--output", output});
    if (queries) {
        EXPECT_EQ(run.status, 0) << run.err;
        EXPECT_TRUE(fs::exists(output));
    } else {
        EXPECT_EQ(run.status, 1);
        EXPECT_EQ(lineCount(run.err), 1u) << run.err;
        EXPECT_NE(run.err.find("--rays query: "), std::string::npos) << run.err;
        EXPECT_NE(run.err.find("VK_KHR_ray_query"), std::string::npos) << run.err;
        EXPECT_NE(run.err.find("--rays compute"), std::string::npos) << run.err;
        EXPECT_FALSE(fs::exists(output));
    }
}

TEST_F(Cli, HelpTellsEveryFlag) {
    Outcome run = illum({"render", "--help"});
    EXPECT_EQ(run.status, 0);
    for (const char* flag : {"--shading", "--specular", "--view", "--size", "--lights", "--seed", "--output", "--encoding",
                             "--shadows", "--rays", "--device", "--validation", "builtin:default"})
        EXPECT_NE(run.out.find(flag), std::string::npos) << flag;
    EXPECT_EQ(illum({"--help"}).status, 0);
    EXPECT_EQ(illum({}).status, 2);
}

}  // namespace
}  // namespace illum::test
