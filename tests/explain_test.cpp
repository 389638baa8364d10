// `illum explain`: the printed numbers come from the reference and equal the
// GPU's pixel within 1e-3; their parts add up to the total; hand-worked
// light factors and reasons; the model description's worked Gouraud
// example (49/90) and a Phong highlight that Gouraud loses; --json's
// fields; the row profiles.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "builtin_scenes.h"
#include "explain.h"
#include "gpu_test.h"
#include "gpu_types.h"
#include "run_illum.h"
#include "test_scenes.h"

namespace illum::test {
namespace {

using nlohmann::json;

constexpr double kGpuTolerance = 1e-3;  // relative to max(1, |value|), as for every shader path

glm::dvec3 vec3Of(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

double worst(const glm::dvec3& a, const glm::dvec3& b) {
    glm::dvec3 d = glm::abs(a - b) / glm::max(glm::dvec3(1.0), glm::abs(b));
    return std::max({d.x, d.y, d.z});
}

class ExplainTest : public GpuTest {
protected:
    static ExplainedPixel explain(const Scene& scene, const RenderSettings& settings, const RenderResult& result,
                                  uint32_t x, uint32_t y) {
        ExplainedPixel p;
        p.x = x;
        p.y = y;
        p.settings = settings;
        size_t i = size_t(y) * settings.width + x;
        p.model = reference::explainPixel(scene, reference::mipChains(scene), settings, needsMaterialInputs(scene), x, y,
                                          result.triangleIds[i], true);
        p.gpu = glm::dvec3(result.rgba[4 * i], result.rgba[4 * i + 1], result.rgba[4 * i + 2]);
        return p;
    }
};

// Every light type, one in range only near it, one under the floor.
std::vector<Light> variedLights() {
    return {pointLight({1.5f, 2.5f, 1.0f}, {0.9f, 0.8f, 0.7f}, {1, 0, 0.05f}),
            spotLight({-1.0f, 3.0f, 1.0f}, {0.3f, -1.0f, -0.2f}, 25.0f, 6.0f, {0.8f, 0.9f, 1.0f}, {1, 0.1f, 0}),
            directionalLight({-0.4f, -1.0f, -0.5f}, {0.3f, 0.3f, 0.25f}),
            pointLight({-1.5f, 0.3f, 1.5f}, {1.0f, 0.5f, 0.2f}, {1, 0, 0}, 1.2f),
            pointLight({0.0f, -1.0f, 0.0f}, {0.5f, 0.5f, 0.5f})};
}

// Over a grid of pixels, for every method and both terms: the explanation's
// total equals the GPU's pixel, and the printed parts add up to it: each
// light's f_rad f_ang (I_diff + I_spec), the ambient and the emission
// (Gouraud: the vertices' intensities weighted by the barycentrics).
TEST_F(ExplainTest, EveryPartAddsUpToTheGpuPixel) {
    Scene scene = sphereOnFloor(variedLights());
    std::set<std::string> reasons, types;
    size_t background = 0, explained = 0;
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (Specular specular : {Specular::Blinn, Specular::Phong}) {
            RenderSettings settings{96, 72, shading, specular};
            RenderResult result = render(scene, settings);
            for (uint32_t y = 1; y < settings.height; y += 6)
                for (uint32_t x = 2; x < settings.width; x += 6) {
                    ExplainedPixel p = explain(scene, settings, result, x, y);
                    std::string where = std::string(shadingName(shading)) + "/" + specularName(specular) + " (" +
                                        std::to_string(x) + ", " + std::to_string(y) + ")";
                    ASSERT_LE(worst(*p.gpu, p.model.value), kGpuTolerance) << where;
                    json j = explanationJson(scene, p);
                    glm::dvec3 total = vec3Of(j["total"]["linear"]);
                    EXPECT_LE(worst(vec3Of(j["total"]["gpu"]), total), kGpuTolerance) << where;
                    if (j["background"]) {
                        ++background;
                        EXPECT_EQ(total, glm::dvec3(scene.background)) << where;
                        continue;
                    }
                    ++explained;
                    glm::dvec3 sum = vec3Of(j["total"]["ambient"]) + vec3Of(j["total"]["emission"]);
                    glm::dvec3 interpolated(0.0);
                    for (const json& e : j["evaluations"]) {
                        glm::dvec3 at = vec3Of(j["total"]["ambient"]) + vec3Of(j["total"]["emission"]);
                        for (const json& light : e["lights"]) {
                            at += vec3Of(light["contribution"]);
                            types.insert(light["type"]);
                            double f = light["f_rad"].get<double>() * light["f_ang"].get<double>();
                            EXPECT_NEAR(glm::length(vec3Of(light["contribution"]) -
                                                    f * (vec3Of(light["I_diff"]) + vec3Of(light["I_spec"]))),
                                        0.0, 1e-12);
                        }
                        EXPECT_LE(worst(at, vec3Of(e["intensity"])), 1e-9) << where;
                        for (auto& [why, lights] : e["unreached"].items())
                            if (!lights.empty()) reasons.insert(why);
                        if (shading == Shading::Gouraud) interpolated += e["weight"].get<double>() * at;
                        else sum = at;
                    }
                    EXPECT_LE(worst(shading == Shading::Gouraud ? interpolated : sum, total), 1e-9) << where;
                }
        }
    EXPECT_GT(background, 0u);
    EXPECT_GT(explained, 300u);
    EXPECT_EQ(types, (std::set<std::string>{"point", "spot", "directional"}));
    EXPECT_EQ(reasons, (std::set<std::string>{"behind", "out_of_range", "outside_cone"}));
}

// A light that casts shadows: under the sphere the floor's explanation says
// "in shadow", and the total is still the GPU's (whichever path --rays auto takes).
TEST_F(ExplainTest, AShadowedLightSaysSo) {
    Light above = pointLight({0.2f, 4.0f, 0.3f}, {1, 1, 1});
    above.shadows = true;
    Scene scene = sphereOnFloor({above});
    size_t shadowed = 0;
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        RenderSettings settings{96, 72, shading};
        RenderResult result = render(scene, settings);
        for (uint32_t y = 0; y < settings.height; y += 3)
            for (uint32_t x = 0; x < settings.width; x += 3) {
                ExplainedPixel p = explain(scene, settings, result, x, y);
                if (p.model.nearShadowEdge) continue;  // float and double may decide differently there
                EXPECT_LE(worst(*p.gpu, p.model.value), kGpuTolerance) << shadingName(shading) << " " << x << "," << y;
                json j = explanationJson(scene, p);
                for (const json& e : j.value("evaluations", json::array()))
                    shadowed += !e["unreached"]["in_shadow"].empty();
            }
    }
    EXPECT_GT(shadowed, 20u);
}

// One triangle in y = 0 seen straight down, the middle pixel at P = origin
// (N = V = +y), and lights whose factors are worked by hand.
TEST_F(ExplainTest, HandWorkedFactorsAndReasons) {
    MeshPart triangle;
    triangle.positions = {{-3, 0, 2}, {3, 0, 2}, {0, 0, -3}};
    triangle.normals = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}};
    triangle.indices = {0, 1, 2};
    Scene scene = sceneOf(modelOf(triangle), glm::mat4(1.0f), testMaterial({1, 1, 1}, {0.5f, 0.5f, 0.5f}, 1.0f, {0, 0, 0}));
    scene.camera.eye = {0, 3, 0};
    scene.camera.target = {0, 0, 0};
    scene.camera.up = {0, 0, -1};
    scene.ambient = glm::vec3(0.0f);
    scene.lights = {pointLight({0, 2, 0}, {1, 1, 1}, {1, 0, 0.25f}),           // d 2: f_rad 1 / (1 + 0.25 * 4) = 0.5
                    pointLight({0, 2, 0}, {1, 1, 1}, {1, 0, 0}, 1.0f),          // range 1 < d: out of range
                    pointLight({0, -1, 0}, {1, 1, 1}),                          // below: behind
                    spotLight({1, 1, 0}, {0, -1, 0}, 60.0f, 2.0f, {1, 1, 1}),   // cos(alpha) = 1/sqrt2: f_ang 0.5
                    spotLight({1, 1, 0}, {0, -1, 0}, 30.0f, 2.0f, {1, 1, 1}),   // 45 deg > 30: outside the cone
                    directionalLight({0, -1, 0}, {0.5f, 0.5f, 0.5f})};
    const double r = std::sqrt(0.5);
    for (Specular specular : {Specular::Blinn, Specular::Phong}) {
        RenderSettings settings{41, 41, Shading::Phong, specular};
        RenderResult result = render(scene, settings);
        ExplainedPixel p = explain(scene, settings, result, 20, 20);
        json j = explanationJson(scene, p);
        EXPECT_LE(glm::length(vec3Of(j["surface"]["P"])), 1e-9);
        const json& e = j["evaluations"][0];
        EXPECT_EQ(e["unreached"]["out_of_range"], json::array({1}));
        EXPECT_EQ(e["unreached"]["behind"], json::array({2}));
        EXPECT_EQ(e["unreached"]["outside_cone"], json::array({4}));
        EXPECT_EQ(e["unreached"]["in_shadow"], json::array());
        ASSERT_EQ(e["lights"].size(), 3u);
        std::map<int, json> byIndex;
        for (const json& light : e["lights"]) byIndex[light["index"].get<int>()] = light;
        EXPECT_NEAR(byIndex[0]["f_rad"].get<double>(), 0.5, 1e-12);
        EXPECT_NEAR(byIndex[0]["d"].get<double>(), 2.0, 1e-12);
        EXPECT_NEAR(byIndex[3]["cos_alpha"].get<double>(), r, 1e-12);
        EXPECT_NEAR(byIndex[3]["f_ang"].get<double>(), 0.5, 1e-12);
        EXPECT_NEAR(byIndex[3]["n_dot_l"].get<double>(), r, 1e-12);
        EXPECT_TRUE(byIndex[5]["d"].is_null());
        // The specular base of the spot, at 45 degrees: Blinn's N.H = cos 22.5 deg, Phong's V.R = cos 45 deg (ns 1).
        double base = specular == Specular::Blinn ? std::cos(glm::radians(22.5)) : r;
        EXPECT_NEAR(byIndex[3]["specular_base"].get<double>(), base, 1e-12);
        // f_rad f_ang (k_d I N.L + k_s I base): 0.5 (1 + 0.5) + 0.5 (r + 0.5 base) + 0.5 (1 + 0.5).
        double expected = 0.75 + 0.5 * (r + 0.5 * base) + 0.75;
        EXPECT_NEAR(vec3Of(j["total"]["linear"]).x, expected, 1e-12);
        EXPECT_NEAR(p.gpu->x, expected, kGpuTolerance * expected);
    }
}

// The worked example of shared/docs/illumination.md, as data/ holds it: the
// pixel at P = (2, 3) interpolates 0.9, 0.1 and 0.5 to 49/90.
TEST(ExplainCli, TheWorkedGouraudExampleGives49Over90) {
    Outcome run = runIllum({"explain", std::string(ILLUM_SOURCE_DIR) + "/data/gouraud-worked-example.json",
                            "--pixel", "640,360", "--shading", "gouraud", "--json", "--validation"});
    ASSERT_EQ(run.status, 0) << run.err;
    json j = json::parse(run.out);
    EXPECT_LE(glm::length(vec3Of(j["surface"]["P"]) - glm::dvec3(2, 3, 0)), 1e-6);
    EXPECT_LE(glm::length(vec3Of(j["surface"]["barycentrics"]) - glm::dvec3(4.0 / 9, 1.0 / 3, 2.0 / 9)), 1e-6);
    const double intensities[] = {0.9, 0.1, 0.5};
    ASSERT_EQ(j["evaluations"].size(), 3u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(j["evaluations"][k]["at"], "vertex");
        EXPECT_NEAR(vec3Of(j["evaluations"][k]["intensity"]).x, intensities[k], 1e-6) << k;
    }
    EXPECT_NEAR(vec3Of(j["total"]["linear"]).x, 49.0 / 90.0, 1e-6);
    EXPECT_NEAR(vec3Of(j["total"]["gpu"]).x, 49.0 / 90.0, kGpuTolerance);

    Outcome text = runIllum({"explain", std::string(ILLUM_SOURCE_DIR) + "/data/gouraud-worked-example.json",
                             "--pixel", "640,360", "--shading", "gouraud"});
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_NE(text.out.find("I = 0.444444 I1 + 0.333333 I2 + 0.222222 I3 = (0.544444"), std::string::npos) << text.out;
}

// data/phong-highlight.json: a light straight above the middle pixel, as is
// the eye, so N = L = V and the highlight is whole: k_a I_a + k_d + k_s =
// 0.01 + 0.3 + 0.6 with either term. Gouraud's vertices are far from it,
// and lose it.
TEST(ExplainCli, APhongHighlightThatGouraudLoses) {
    std::string scene = std::string(ILLUM_SOURCE_DIR) + "/data/phong-highlight.json";
    for (const char* specular : {"blinn", "phong"}) {
        Outcome run = runIllum({"explain", scene, "--size", "401x401", "--pixel", "200,200", "--specular", specular,
                                "--json", "--validation"});
        ASSERT_EQ(run.status, 0) << run.err;
        json j = json::parse(run.out);
        EXPECT_NEAR(vec3Of(j["total"]["linear"]).x, 0.91, 1e-6) << specular;  // the coefficients are floats
        EXPECT_NEAR(vec3Of(j["total"]["gpu"]).x, 0.91, kGpuTolerance) << specular;
        EXPECT_NEAR(j["evaluations"][0]["lights"][0]["specular_base"].get<double>(), 1.0, 1e-9);
    }
    Outcome gouraud = runIllum({"explain", scene, "--size", "401x401", "--pixel", "200,200", "--shading", "gouraud",
                                "--json"});
    ASSERT_EQ(gouraud.status, 0) << gouraud.err;
    json j = json::parse(gouraud.out);
    EXPECT_LT(vec3Of(j["total"]["specular"]).x, 1e-6);  // the highlight is lost
    EXPECT_LT(vec3Of(j["total"]["linear"]).x, 0.15);
}

// data/mirror-worked-example.json (docs/explain.md): the middle pixel's
// reflected ray meets the sphere's pole, where N = L = V, so the pixel is
// k_r (k_a I_a + k_d + k_s) = 0.8 (1.02, 0.51, 0.41). The ray tree's shares
// add up to the total, and the text prints the tree.
TEST(ExplainCli, TheWorkedMirrorShowsTheSphereTimesKr) {
    std::string scene = std::string(ILLUM_SOURCE_DIR) + "/data/mirror-worked-example.json";
    Outcome run = runIllum({"explain", scene, "--shading", "whitted", "--size", "101x101", "--pixel", "50,50", "--json",
                            "--validation"});
    ASSERT_EQ(run.status, 0) << run.err;
    json j = json::parse(run.out);
    const glm::dvec3 expected(0.816, 0.408, 0.328);
    EXPECT_LE(glm::length(vec3Of(j["total"]["linear"]) - expected), 1e-5);
    EXPECT_LE(glm::length(vec3Of(j["total"]["gpu"]) - expected), kGpuTolerance);
    ASSERT_EQ(j["rays"].size(), 2u);
    const json& reflected = j["rays"][1];
    EXPECT_EQ(reflected["kind"], "reflected");
    EXPECT_EQ(reflected["parent"], 0);
    EXPECT_TRUE(reflected["hit"].get<bool>());
    EXPECT_LE(glm::length(vec3Of(reflected["direction"]) - glm::dvec3(1, 0, 0)), 1e-6);
    EXPECT_LE(glm::length(vec3Of(reflected["local"]["intensity"]) - glm::dvec3(1.02, 0.51, 0.41)), 1e-5);
    glm::dvec3 shares(0.0);
    for (const json& ray : j["rays"]) shares += vec3Of(ray["share"]);
    EXPECT_LE(glm::length(shares - vec3Of(j["total"]["linear"])), 1e-9);

    // Depth 0: Phong's value, the mirror's own (black), and no tree.
    Outcome flat = runIllum({"explain", scene, "--shading", "whitted", "--depth", "0", "--size", "101x101", "--pixel",
                             "50,50", "--json"});
    ASSERT_EQ(flat.status, 0) << flat.err;
    EXPECT_LE(glm::length(vec3Of(json::parse(flat.out)["total"]["linear"])), 1e-9);

    Outcome text = runIllum({"explain", scene, "--shading", "whitted", "--size", "101x101", "--pixel", "50,50"});
    ASSERT_EQ(text.status, 0) << text.err;
    for (const char* line : {"ray tree: 2 rays", "ray 1   reflected, depth 1, cast at ray 0's hit",
                             "share (0.816, 0.408, 0.328)", "k_r (0.8, 0.8, 0.8)"})
        EXPECT_NE(text.out.find(line), std::string::npos) << line << "\n" << text.out;
}

// Under a constant environment of 0.5 (exact in RGBE), worked by hand: the
// mirror's reflected ray finds the sphere, whose ambient is now k_a E = k_a
// 0.5, and whose specular sum gains 0.5 times Blinn's lobe energy at n_s 20,
// 8 (1 - 2^-11) / 22. So its local value is (1.02, 0.51, 0.41) + k_a (0.5 -
// 0.2) + 0.3 x 0.5 x 0.363458807, and the pixel 0.8 times that.
TEST(ExplainCli, TheWorkedMirrorUnderAConstantEnvironment) {
    const std::string dir = freshTestDirectory("explainenv_");
    {
        std::ofstream hdr(dir + "/half.hdr", std::ios::binary);
        hdr << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n";
        for (int i = 0; i < 16 * 8; ++i) hdr << char(128) << char(128) << char(128) << char(128);
    }
    std::string scene = std::string(ILLUM_SOURCE_DIR) + "/data/mirror-worked-example.json";
    Outcome run = runIllum({"explain", scene, "--shading", "whitted", "--size", "101x101", "--pixel", "50,50", "--json",
                            "--environment", dir + "/half.hdr", "--validation"});
    ASSERT_EQ(run.status, 0) << run.err;
    json j = json::parse(run.out);
    const double specular = 0.3 * 0.5 * 8.0 * (1.0 - std::exp2(-11.0)) / 22.0;
    const glm::dvec3 local = glm::dvec3(1.02, 0.51, 0.41) + glm::dvec3(0.1, 0.05, 0.05) * 0.3 + glm::dvec3(specular);
    EXPECT_LE(glm::length(vec3Of(j["total"]["linear"]) - 0.8 * local), 1e-5) << j["total"].dump();
    EXPECT_LE(glm::length(vec3Of(j["total"]["gpu"]) - 0.8 * local), kGpuTolerance);
    const json& hit = j["rays"][1]["local"];
    // E to the nine coefficients' discretisation (the SH of a constant, summed on a 256 x 128 grid).
    EXPECT_LE(glm::length(vec3Of(hit["environment"]["E"]) - glm::dvec3(0.5)), 5e-5);
    EXPECT_LE(glm::length(vec3Of(hit["environment"]["specular_sum"]) - glm::dvec3(specular / 0.3)), 1e-6);
    // The mirror itself (k_a, k_s 0) takes nothing from the environment.
    EXPECT_LE(glm::length(vec3Of(j["total"]["environment"]["share"])), 1e-9);

    Outcome text = runIllum({"explain", scene, "--size", "101x101", "--pixel", "50,50", "--environment",
                             dir + "/half.hdr"});
    ASSERT_EQ(text.status, 0) << text.err;
    for (const char* line : {"half.hdr (lights every point; casts no shadows)", "E(N) (", "the lobe's energy",
                             "k_a E(N) = ", "of which the environment's"})
        EXPECT_NE(text.out.find(line), std::string::npos) << line << "\n" << text.out;
}

// --json has every field the text shows, for each method, and a background
// pixel says so.
TEST(ExplainCli, JsonHasEveryField) {
    for (const char* shading : {"flat", "gouraud", "phong"}) {
        Outcome run = runIllum({"explain", "builtin:shapes", "--size", "160x90", "--pixel", "80,60", "--shading",
                                shading, "--json"});
        ASSERT_EQ(run.status, 0) << run.err;
        json j = json::parse(run.out);
        for (const char* key : {"pixel", "size", "shading", "specular", "lights", "background", "surface",
                                "evaluations", "total"})
            EXPECT_TRUE(j.contains(key)) << shading << ": " << key;
        for (const char* key : {"object", "triangle", "vertices", "barycentrics", "flipped", "material", "textures", "P",
                                "vertex_normals", "N", "face_normal", "V"})
            EXPECT_TRUE(j["surface"].contains(key)) << shading << ": surface." << key;
        for (const char* key : {"index", "kind", "ka", "kd", "ks", "ns", "emission"})
            EXPECT_TRUE(j["surface"]["material"].contains(key)) << shading << ": material." << key;
        for (const char* key : {"ambient", "emission", "diffuse", "specular", "linear", "srgb8", "gpu", "difference"})
            EXPECT_TRUE(j["total"].contains(key)) << shading << ": total." << key;
        ASSERT_FALSE(j["evaluations"].empty());
        const json& e = j["evaluations"][0];
        for (const char* key : {"at", "P", "N", "V", "lights", "unreached", "diffuse_sum", "specular_sum", "intensity"})
            EXPECT_TRUE(e.contains(key)) << shading << ": evaluations[0]." << key;
        ASSERT_FALSE(e["lights"].empty()) << shading;
        for (const char* key : {"index", "type", "L", "d", "attenuation_factor", "range_window", "f_rad", "cos_alpha",
                                "f_ang", "n_dot_l", "H", "n_dot_h", "specular_base", "I_diff", "I_spec", "contribution"})
            EXPECT_TRUE(e["lights"][0].contains(key)) << shading << ": lights[0]." << key;
        EXPECT_EQ(e["at"], std::string(shading) == "flat" ? "centroid" : std::string(shading) == "gouraud" ? "vertex" : "pixel");
    }
    Outcome background = runIllum({"explain", "builtin:shapes", "--size", "160x90", "--pixel", "0,0", "--json"});
    ASSERT_EQ(background.status, 0) << background.err;
    json j = json::parse(background.out);
    EXPECT_TRUE(j["background"].get<bool>());
    EXPECT_NE(j["why"].get<std::string>().find("no triangle"), std::string::npos);
    Outcome text = runIllum({"explain", "builtin:shapes", "--size", "160x90", "--pixel", "0,0"});
    EXPECT_NE(text.out.find("background: no triangle"), std::string::npos) << text.out;
}

// The row profile is the reference along the row, equal to each method's
// GPU row, with an edge wherever the visible triangle changes.
TEST_F(ExplainTest, RowProfileEqualsTheGpuRowAndMarksEdges) {
    Scene scene = builtinScene("builtin:default");
    const uint32_t row = 60;
    std::vector<Shading> shadings = {Shading::Flat, Shading::Gouraud, Shading::Phong};
    RenderSettings settings{160, 90};
    std::vector<RenderResult> results;
    for (Shading shading : shadings) {
        settings.shading = shading;
        results.push_back(render(scene, settings));
    }
    std::vector<uint32_t> ids(results[0].triangleIds.begin() + row * settings.width,
                              results[0].triangleIds.begin() + (row + 1) * settings.width);
    RowProfile profile = rowProfile(scene, settings, shadings, row, ids);
    for (size_t m = 0; m < shadings.size(); ++m)
        for (uint32_t x = 0; x < settings.width; ++x) {
            const float* gpu = &results[m].rgba[4 * (size_t(row) * settings.width + x)];
            EXPECT_LE(worst(glm::dvec3(gpu[0], gpu[1], gpu[2]), profile.values[m][x]), kGpuTolerance)
                << shadingName(shadings[m]) << " x " << x;
        }
    std::string csv = rowProfileCsv(profile);
    std::istringstream lines(csv);
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line.rfind("x,y,triangle,edge,flat_r", 0), 0u) << line;
    size_t edges = 0, rows = 0;
    while (std::getline(lines, line)) {
        std::vector<std::string> cells;
        std::stringstream cellStream(line);
        for (std::string cell; std::getline(cellStream, cell, ',');) cells.push_back(cell);
        ASSERT_EQ(cells.size(), 4u + 4u * shadings.size()) << line;
        bool changed = rows > 0 && ids[rows] != ids[rows - 1];
        EXPECT_EQ(cells[3], changed ? "1" : "0") << line;
        edges += changed;
        ++rows;
    }
    EXPECT_EQ(rows, settings.width);
    EXPECT_GT(edges, 1u);
    std::string svg = rowProfileSvg(profile, Channel::Luminance, "test");
    for (const char* part : {">flat<", ">gouraud<", ">phong<", "pixel x along row 60", "linear intensity", "stroke-dasharray"})
        EXPECT_NE(svg.find(part), std::string::npos) << part;
}

}  // namespace
}  // namespace illum::test
