// Environment light (docs/design.md, "Environment light"): the
// prefiltering against closed forms, every method against the CPU
// reference under the room, a generated .hdr and a constant environment,
// and what the command line does with good and bad .hdr files.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "environment.h"
#include "environment_sources.h"
#include "errors.h"
#include "gpu_test.h"
#include "image_output.h"
#include "reference_render.h"
#include "run_illum.h"
#include "scene_loader.h"
#include "test_scenes.h"

namespace illum::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

EquirectMap constantMap(uint32_t width, glm::vec3 radiance) {
    return {width, width / 2, std::vector<glm::vec3>(size_t(width) * (width / 2), radiance)};
}

// A sky: brighter toward +y, a little blue, with a small bright sun.
EquirectMap skyMap(uint32_t width) {
    EquirectMap map{width, width / 2, {}};
    for (uint32_t y = 0; y < map.height; ++y)
        for (uint32_t x = 0; x < map.width; ++x) {
            glm::dvec3 d = equirectDirection(x, y, map.width, map.height);
            bool sun = glm::dot(d, glm::normalize(glm::dvec3(0.4, 0.7, 0.6))) > 0.995;
            map.texels.push_back(sun ? glm::vec3(30.0f, 27.0f, 22.0f)
                                     : glm::vec3(0.3f + 0.6f * float(d.y + 1.0), 0.35f + 0.5f * float(d.y + 1.0),
                                                 0.5f + 0.4f * float(d.y + 1.0)));
        }
    return map;
}

// A Radiance .hdr of `map`: each scanline run-length encoded per channel
// (literal runs only), or flat RGBE.
void writeHdr(const std::string& path, const EquirectMap& map, bool runLength) {
    std::ofstream out(path, std::ios::binary);
    out << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " << map.height << " +X " << map.width << "\n";
    auto rgbe = [](const glm::vec3& c) {
        std::array<unsigned char, 4> bytes{0, 0, 0, 0};
        float v = std::max({c.r, c.g, c.b});
        if (v < 1e-32f) return bytes;
        int e;
        float scale = std::frexp(v, &e) * 256.0f / v;
        bytes = {(unsigned char)(c.r * scale), (unsigned char)(c.g * scale), (unsigned char)(c.b * scale),
                 (unsigned char)(e + 128)};
        return bytes;
    };
    for (uint32_t y = 0; y < map.height; ++y) {
        std::vector<std::array<unsigned char, 4>> row;
        for (uint32_t x = 0; x < map.width; ++x) row.push_back(rgbe(map.texels[size_t(y) * map.width + x]));
        if (!runLength) {
            for (const auto& p : row) out.write(reinterpret_cast<const char*>(p.data()), 4);
            continue;
        }
        out.put(2).put(2).put(char(map.width >> 8)).put(char(map.width & 0xff));
        for (int channel = 0; channel < 4; ++channel)
            for (uint32_t x = 0; x < map.width; x += 128) {
                uint32_t count = std::min(128u, map.width - x);
                out.put(char(count));
                for (uint32_t i = 0; i < count; ++i) out.put(char(row[x + i][size_t(channel)]));
            }
    }
}

TEST(Environment, AConstantMapGivesItsRadianceAtEveryNormalLevelAndLobe) {
    const glm::vec3 c(0.3f, 0.5f, 1.25f);
    auto environment = prefilterEnvironment("constant", constantMap(64, c));
    for (const glm::dvec3& n : {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0), glm::normalize(glm::dvec3(1, 2, -3)),
                                glm::normalize(glm::dvec3(-0.3, 0.1, 0.9))}) {
        glm::dvec3 E = environmentIrradiance(*environment, n);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(E[k], c[k], 1e-4 * c[k]) << "E(N) at " << n.x << "," << n.y << "," << n.z;
        for (double level : {0.0, 0.5, 1.0, 2.7, 4.0, 6.0, 6.9, 7.0}) {
            glm::dvec3 L = sampleEnvironment(*environment, n, level);
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(L[k], c[k], 1e-6 * c[k]) << "level " << level;
        }
        for (double ns : {0.0, 1.0, 24.0, 2048.0})
            for (bool phong : {false, true}) {
                glm::dvec3 s = environmentSpecular(*environment, n, ns, phong);
                EXPECT_NEAR(s.z, specularEnergy(ns, phong) * c.z, 1e-6) << "ns " << ns;
            }
    }
    // The lobes' energies, worked by hand: (1/pi) x the integral of the specular term.
    EXPECT_DOUBLE_EQ(specularEnergy(0.0, true), 2.0);    // the hemisphere's 2 pi, over pi
    EXPECT_DOUBLE_EQ(specularEnergy(3.0, true), 0.5);    // 2 / (3 + 1)
    EXPECT_DOUBLE_EQ(specularEnergy(0.0, false), 2.0);   // 8 (1 - 1/2) / 2
    EXPECT_NEAR(specularEnergy(2046.0, false), 8.0 / 2048.0, 1e-12);
}

TEST(Environment, IrradianceOfALinearMapIsExactInNineCoefficients) {
    // L(w) = a + b w.z: E(N) = a + (2/3) b N.z (the clamped cosine's band-1 factor).
    EquirectMap map{128, 64, {}};
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 128; ++x)
            map.texels.push_back(glm::vec3(1.0f + 0.6f * float(equirectDirection(x, y, 128, 64).z)));
    auto environment = prefilterEnvironment("linear", map);
    for (const glm::dvec3& n : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0),
                                glm::normalize(glm::dvec3(0.5, -0.2, 0.7))})
        EXPECT_NEAR(environmentIrradiance(*environment, n).x, 1.0 + 2.0 / 3.0 * 0.6 * n.z, 2e-3);
}

TEST(Environment, OneBrightTexelGivesALobeThatFollowsItsExponent) {
    // Black but for one texel: each prefiltered level is that texel's
    // energy times the normalised lobe, (e + 1) / (2 pi) (R.w)^e, around the
    // texel of the level's source (the map halved to the level's width)
    // that holds it.
    EquirectMap map = constantMap(512, glm::vec3(0.0f));
    const uint32_t sx = 300, sy = 100;
    map.texels[size_t(sy) * map.width + sx] = glm::vec3(1000.0f);
    const double energy = 1000.0 * (2.0 * kPi / 512) * (kPi / 256) * std::sin(kPi * (sy + 0.5) / 256);
    auto environment = prefilterEnvironment("texel", map);
    // Within 1% (the worst measured is 0.2%, at exponent 1): the lobe is
    // sampled at its source's texels, 1.3 to 2.5 of them per standard deviation.
    const double tolerance[] = {0.0, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01};
    for (int level = 1; level <= 6; ++level) {
        const EnvironmentLevel& l = environment->levels[size_t(level)];
        const uint32_t w = levelWidth(level), shrink = 512 / w;
        const glm::dvec3 toTexel = equirectDirection(sx / shrink, sy / shrink, w, w / 2);
        const double e = levelExponent(level);
        int checked = 0;
        double worst = 0.0;
        for (uint32_t y = 0; y < l.height; ++y)
            for (uint32_t x = 0; x < l.width; ++x) {
                const glm::dvec3 R = equirectDirection(x, y, l.width, l.height);
                const double lobe = std::pow(std::max(0.0, glm::dot(R, toTexel)), e);
                if (lobe < 0.3) continue;  // the peak's part
                const double expected = energy * (e + 1.0) / (2.0 * kPi) * lobe;
                worst = std::max(worst, std::abs(l.texels[size_t(y) * l.width + x].x - expected) / expected);
                ++checked;
            }
        EXPECT_GT(checked, 0) << "level " << level;
        EXPECT_LE(worst, tolerance[level]) << "level " << level << " (exponent " << e << ")";
    }
}

TEST(Environment, BadHdrFilesGetOneLineNamingTheFileAndExitOne) {
    const std::string dir = freshTestDirectory("hdr_");
    const EquirectMap sky = skyMap(64);
    writeHdr(dir + "/good.hdr", sky, true);
    writeHdr(dir + "/flat.hdr", sky, false);
    std::string good = slurp(dir + "/good.hdr");
    std::ofstream(dir + "/truncated.hdr", std::ios::binary) << good.substr(0, good.size() - 300);
    std::ofstream(dir + "/empty.hdr", std::ios::binary);
    std::ofstream(dir + "/huge.hdr", std::ios::binary) << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 9000 +X 20000\n"
                                                       << std::string(64, '\0');
    std::ofstream(dir + "/not.hdr", std::ios::binary) << "P6\n2 2\n255\n" << std::string(12, 'x');
    // Run-length data that ends in a count of 0 (Debian 12's stb_image looped
    // on it for ever), and a count that overruns its 8-pixel scanline.
    const std::string oneScanline = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 8\n";
    std::ofstream(dir + "/zero-count.hdr", std::ios::binary) << oneScanline << std::string("\x02\x02\x00\x08\x00", 5);
    std::ofstream(dir + "/overrun.hdr", std::ios::binary) << oneScanline << std::string("\x02\x02\x00\x08\x64", 5);
    // Flat RGBE texels: (255, 0, 0, 255) is about 1.7e38 red, whose sums
    // overflow a float; (255, 255, 255, 227) is 6.3e29, under the limit.
    auto flatMap = [&](const std::string& file, std::string texel) {
        std::ofstream out(dir + "/" + file, std::ios::binary);
        out << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n";
        for (int i = 0; i < 8; ++i) out << texel;
    };
    flatMap("red-1e38.hdr", std::string("\xff\x00\x00\xff", 4));
    flatMap("white-6e29.hdr", std::string("\xff\xff\xff\xe3", 4));
    struct Bad {
        const char* file;
        const char* says;
    };
    for (const Bad& bad : {Bad{"truncated.hdr", "truncated"}, Bad{"empty.hdr", "empty"},
                           Bad{"huge.hdr", "larger than illum takes"}, Bad{"not.hdr", "not a Radiance HDR"},
                           Bad{"missing.hdr", "no such file"},
                           Bad{"zero-count.hdr", "bad run-length data in scanline 1: a count of 0"},
                           Bad{"overrun.hdr", "a count of 100 where 8 pixels are left"},
                           Bad{"red-1e38.hdr", "not finite or over 1e30"}}) {
        Outcome run = runIllum({"render", "builtin:default", "--size", "32x24", "--environment", bad.file, "-o",
                                "out.png"},
                               dir);
        EXPECT_EQ(run.status, 1) << bad.file;
        EXPECT_EQ(lineCount(run.err), 1u) << run.err;
        EXPECT_NE(run.err.find(std::string(bad.file) + ": "), std::string::npos) << run.err;
        EXPECT_NE(run.err.find(bad.says), std::string::npos) << run.err;
        EXPECT_FALSE(std::filesystem::exists(dir + "/out.png")) << bad.file;
    }
    // The brightest map illum takes renders with every value finite, in every method.
    ASSERT_EQ(runIllum({"render", "builtin:gallery", "--size", "32x24", "--environment", "white-6e29.hdr", "--shading",
                        "flat,gouraud,phong,whitted", "-o", "bright.pfm"},
                       dir)
                  .status,
              0);
    uint32_t width = 0, height = 0;
    std::vector<float> rgb;
    ASSERT_TRUE(readPfm(dir + "/bright.pfm", width, height, rgb));
    EXPECT_TRUE(std::all_of(rgb.begin(), rgb.end(), [](float v) { return std::isfinite(v); }));
    EXPECT_GT(*std::max_element(rgb.begin(), rgb.end()), 1e29f);  // the map's light reached the image
    // Both encodings read back as written (RGBE keeps 8 bits of mantissa).
    for (const char* file : {"good.hdr", "flat.hdr"}) {
        EquirectMap read = readHdrMap(dir + "/" + file);
        ASSERT_EQ(read.width, sky.width);
        ASSERT_EQ(read.height, sky.height);
        for (size_t i = 0; i < read.texels.size(); i += 97) {
            const glm::vec3& t = sky.texels[i];
            EXPECT_NEAR(read.texels[i].y, t.y, std::max({t.r, t.g, t.b}) / 128.0) << file << " texel " << i;
        }
    }
}

TEST(Environment, TheDefaultsAndTheSceneFilesChoice) {
    const std::string dir = freshTestDirectory("envchoice_");
    writeHdr(dir + "/sky.hdr", skyMap(32), true);
    // A built-in scene keeps its constant ambient; --environment overrides.
    EXPECT_EQ(loadScene("builtin:default").environment, nullptr);
    SceneOptions room;
    room.environment = "room";
    auto scene = loadScene("builtin:default", room);
    ASSERT_NE(scene.environment, nullptr);
    EXPECT_EQ(scene.environment->name, "room");
    // A scene file's "environment" is relative to the file, and --environment none wins over it.
    std::ofstream(dir + "/scene.json") << R"({"environment": "sky.hdr", "objects": [{"mesh": "builtin:sphere"}]})";
    scene = loadScene(dir + "/scene.json");
    ASSERT_NE(scene.environment, nullptr);
    EXPECT_EQ(scene.environment->name, dir + "/sky.hdr");
    SceneOptions none;
    none.environment = "none";
    EXPECT_EQ(loadScene(dir + "/scene.json", none).environment, nullptr);
    // A bad file a scene names is the scene's error, with the file's.
    std::ofstream(dir + "/bad.json") << R"({"environment": "nowhere.hdr", "objects": [{"mesh": "builtin:sphere"}]})";
    try {
        loadScene(dir + "/bad.json");
        ADD_FAILURE() << "a missing environment file was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("bad.json: environment: "), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("nowhere.hdr: no such file"), std::string::npos) << e.what();
    }
}

class EnvironmentTest : public GpuTest {};

// Relative to max(1, |reference|), as shading_test.cpp's: float against double.
constexpr double kTolerance = 1e-3;

Scene environmentScene(std::shared_ptr<const Environment> environment) {
    Scene scene = sphereOnFloor({pointLight({2.0f, 3.0f, 2.0f}, {0.6f, 0.5f, 0.4f})});
    scene.environment = std::move(environment);
    scene.source = SceneSource::SceneFile;
    return scene;
}

TEST_F(EnvironmentTest, EveryMethodAndTermMatchTheReferenceUnderTheRoomAndAnHdr) {
    const std::string dir = freshTestDirectory("envgpu_");
    writeHdr(dir + "/sky.hdr", skyMap(128), true);
    struct Case {
        std::shared_ptr<const Environment> environment;
        float blur;
    };
    for (const Case& c : {Case{loadEnvironment("room"), 0.0f}, Case{loadEnvironment(dir + "/sky.hdr"), 0.4f}}) {
        Scene scene = environmentScene(c.environment);
        scene.backgroundBlur = c.blur;
        // glTF's metals take k_a's F0 share from the environment's specular term.
        scene.materials[0].kind = MaterialKind::MetallicRoughness;
        scene.materials[0].baseColor = {0.9f, 0.7f, 0.3f};
        scene.materials[0].metallic = 1.0f;
        scene.materials[0].roughness = 0.3f;
        // Under the .hdr, vertex colours make every material vary per pixel
        // (MATERIAL_INPUTS): the per-pixel mapping's k_a, and Gouraud's and
        // flat's sums read back per pixel.
        if (c.blur > 0.0f)
            for (size_t i = 0; i < scene.vertices.size(); i += 3) scene.vertices[i].colour = {0.8f, 0.9f, 1.0f, 1.0f};
        Renderer renderer(*context_, scene);
        // Each method under each environment, the terms taking turns, so
        // that each method meets both terms (half the renders of every pair).
        const bool blinnFirst = c.blur == 0.0f;
        for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
            const bool blinn = (shading == Shading::Gouraud) != blinnFirst;
            RenderSettings settings{72, 48, shading, blinn ? Specular::Blinn : Specular::Phong};
            SCOPED_TRACE(c.environment->name + ", " + shadingName(shading) + ", " + specularName(settings.specular));
            expectRenderMatchesReference(renderer, scene, settings, 1000, kTolerance);
        }
    }
}

TEST_F(EnvironmentTest, AConstantEnvironmentIsTheAmbientItReplacesPlusASpecularTerm) {
    Scene flatAmbient = environmentScene(nullptr);
    Scene constant = environmentScene(prefilterEnvironment("constant", constantMap(32, flatAmbient.ambient)));
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        RenderSettings settings{48, 32, shading};
        settings.view = View::Ambient;
        RenderResult before = render(flatAmbient, settings), after = render(constant, settings);
        // (The background differs: the constant environment shows behind the scene.)
        double worst = 0.0;
        size_t covered = 0;
        for (size_t i = 0; i < before.triangleIds.size(); ++i) {
            if (before.triangleIds[i] == 0) continue;
            ++covered;
            for (int k = 0; k < 3; ++k)
                worst = std::max(worst, double(std::abs(before.rgba[4 * i + k] - after.rgba[4 * i + k])));
        }
        EXPECT_GT(covered, size_t(500));
        EXPECT_LE(worst, 1e-5) << shadingName(shading) << ": E(N) of a constant c is c, today's I_a";
        // The shaded image gains k_s x the lobe's energy x c, and is the reference's.
        settings.view = View::Shaded;
        Renderer renderer(*context_, constant);
        expectRenderMatchesReference(renderer, constant, settings, 500, kTolerance);
        // The specular view shows the environment's term with the lights'
        // (Phong adds it after the rest of the pixel, shade.comp).
        settings.view = View::Specular;
        expectRenderMatchesReference(renderer, constant, settings, 500, kTolerance);
    }
}

TEST_F(EnvironmentTest, TheBackgroundIsTheEnvironmentOrTheColour) {
    Scene scene = environmentScene(loadEnvironment("room"));
    RenderSettings settings{48, 32};
    RenderResult shown = render(scene, settings);
    scene.environmentBackground = false;
    RenderResult colour = render(scene, settings);
    // The top-left pixel is the background in this view: the room's front wall, or the scene's colour.
    ASSERT_EQ(shown.triangleIds[0], 0u);
    EXPECT_NEAR(colour.rgba[0], scene.background.r, 1e-6);
    EXPECT_NEAR(colour.rgba[2], scene.background.b, 1e-6);
    EXPECT_GT(shown.rgba[0], 0.3f) << "the room's wall behind the scene";
    Renderer renderer(*context_, scene);
    expectRenderMatchesReference(renderer, scene, settings, 500, kTolerance);
}

// Whitted's rays that meet nothing bring back L(d), the sharp level, not
// the background colour: a mirror sphere shows the room around it.
TEST_F(EnvironmentTest, WhittedRaysThatMeetNothingBringTheEnvironment) {
    Scene scene = environmentScene(loadEnvironment("room"));
    scene.materials[0].reflect = glm::vec3(0.8f);
    scene.environmentBackground = false;  // so that only the rays can show the room
    RenderSettings settings{72, 48, Shading::Whitted};
    settings.depth = 2;
    Renderer renderer(*context_, scene);
    expectRenderMatchesReference(renderer, scene, settings, 1000, kTolerance);
    RenderResult withRoom = renderer.render(settings, Renderer::Readback::ColourAndTriangleIds);
    Scene dark = scene;
    dark.environment = nullptr;
    RenderResult without = render(dark, settings);
    // On the sphere, the room's reflection adds more than its ambient and specular terms' share alone
    // could: a reflected ray upward from the sphere's top meets nothing but the room's ceiling.
    double brighter = 0.0;
    size_t sphere = 0;
    for (size_t i = 0; i < withRoom.triangleIds.size(); ++i)
        if (withRoom.triangleIds[i] != 0 && scene.vertices[scene.indices[3 * (withRoom.triangleIds[i] - 1)]].material == 0) {
            ++sphere;
            brighter += withRoom.rgba[4 * i + 1] - without.rgba[4 * i + 1];
        }
    ASSERT_GT(sphere, size_t(100));
    EXPECT_GT(brighter / double(sphere), 0.3);
}

}  // namespace
}  // namespace illum::test
