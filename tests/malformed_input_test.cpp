// The malformed-input table: one case for every class of bad input that
// illum checks, through the command line as a user meets it. Each must give
// exit status 1, one line naming the input and the problem (a message of its
// own: no two classes share one), and no output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "errors.h"
#include "gltf_files.h"
#include "light_buffers.h"
#include "run_illum.h"

namespace illum::test {
namespace {

namespace fs = std::filesystem;

struct Case {
    std::string defect;              // the class of defect (docs/robustness.md)
    std::vector<std::string> args;   // after "render --output FILE"
    std::string expected;            // part of the one line it must print
};

// A scene file of one cube and the given lights (or other keys), e.g.
// sceneWith(R"("lights": [...])").
std::string sceneWith(const std::string& dir, const std::string& name, const std::string& objects,
                      const std::string& rest) {
    std::string path = dir + "/" + name + ".json";
    std::ofstream(path) << "{\"objects\": [" << objects << "]" << (rest.empty() ? "" : ", " + rest) << "}";
    return path;
}

// A file of `bytes` length that takes no disk space (for the size caps).
std::string sparseFile(const std::string& path, uintmax_t bytes) {
    std::ofstream(path) << "{";
    fs::resize_file(path, bytes);
    return path;
}

TEST(MalformedInput, EveryDefectClassGetsItsOwnMessageExitStatusAndNoFile) {
    std::string dir = freshTestDirectory("malformed_");
    std::map<std::string, std::string> gltf;  // broken glTF files by name (gltf_files.h)
    for (const BrokenGltf& broken : brokenGltfFiles(dir + "/gltf")) gltf[broken.name] = broken.path;
    const std::string cube = R"({"mesh": "builtin:cube"})";
    auto light = [&](const std::string& name, const std::string& json) {
        return sceneWith(dir, name, cube, R"("lights": [)" + json + "]");
    };

    // Lights past the device's limit, where the driver stops shader loops
    // early (DriverQuirks::maxLights, which `illum devices` lists). Elsewhere
    // the limit is the texel buffer's (lavapipe: 33,554,432 lights), past what
    // --lights (16,777,216) or a scene file can ask for: LightLimits checks it.
    const bool loopBudget = runIllum({"devices"}).out.find("quirk: at most") != std::string::npos;

    std::vector<Case> cases = {
        {"image wider than the device allows", {"--size", "20000x16"}, "over the device's limit of"},
        {"image over the total-pixels cap", {"--size", "16000x16000"}, "over illum's limit of 67,108,864 pixels"},
        {"built-in mesh over the triangle budget",
         {sceneWith(dir, "bigsphere", R"({"mesh": "builtin:sphere?segments=4096&rings=4096"})", "")},
         "would make 33554432 triangles, over the limit of 8388608"},
        {"vertex count over the limit", {gltf.at("accessor_too_many_elements")}, "has too many elements"},
        {"texture over the size limit", {gltf.at("image_too_large")}, "image 0 is 10000 x 10000, over the limit"},
        {"scene file over its size cap", {sparseFile(dir + "/huge.json", (64ull << 20) + 1)}, "huge.json: scene file larger than 64 MiB"},
        {"glTF file over its size cap", {sparseFile(dir + "/huge.gltf", (512ull << 20) + 1)}, "huge.gltf: larger than 512 MiB"},
        {"scene JSON nested too deep",
         {sceneWith(dir, "deep", cube, R"("lights": )" + std::string(5000, '[') + std::string(5000, ']'))},
         "deep.json: JSON nested deeper than 128 levels"},
        {"glTF JSON nested too deep", {gltf.at("deep_nesting")}, "JSON nested deeper than"},
        {"node hierarchy too deep", {gltf.at("node_hierarchy_too_deep")}, "node hierarchy deeper than 1024"},
        {"node cycle", {gltf.at("node_cycle")}, "reached twice (a cycle in the node graph)"},
        {"accessor past its buffer view", {gltf.at("accessor_past_view")}, "runs past the end of its buffer view"},
        {"index past the vertex count", {gltf.at("index_past_vertex_count")}, "index 7 is past the vertex count 3"},
        {"NaN position", {gltf.at("nan_position")}, "POSITION 0 is not finite"},
        {"NaN normal", {gltf.at("nan_normal")}, "NORMAL 0 is not finite"},
        {"zero-length normal", {gltf.at("zero_normal")}, "a NORMAL has zero length"},
        {"glTF transform beyond float range", {gltf.at("transform_overflows_float")}, "has a transform outside the 32-bit float range"},
        {"scene transform that overflows the positions",
         {sceneWith(dir, "overflow", R"({"mesh": "builtin:cube", "translate": [3e38, 0, 0], "scale": [3e38, 1, 1]})", "")},
         "overflow.json: vertex 0: position is not finite (after its object's transform)"},
        {"light parameter beyond float range",
         {light("farrange", R"({"type": "point", "position": [0, 2, 0], "range": 1e39})")},
         "lights[0].range: must be a finite number within the 32-bit float range"},
        {"light colour beyond float range",
         {light("bright", R"({"type": "point", "position": [0, 2, 0], "intensity": [1e39, 1, 1]})")},
         "lights[0].intensity: must hold finite numbers within the 32-bit float range"},
        {"zero-length light direction",
         {light("nodir", R"({"type": "directional", "direction": [0, 0, 0]})")},
         "lights[0].direction: must not be a zero vector"},
        {"spot cutoff outside (0, 90]",
         {light("wide", R"({"type": "spot", "position": [0, 2, 0], "cutoff_deg": 95})")},
         "lights[0].cutoff_deg: must be in (0, 90]"},
        {"negative spot exponent",
         {light("negexp", R"({"type": "spot", "position": [0, 2, 0], "exponent": -1})")},
         "lights[0].exponent: must be >= 0"},
        {"negative shininess",
         {sceneWith(dir, "negns", R"({"mesh": "builtin:cube", "material": {"ns": -1}})", "")},
         "objects[0].material.ns: must be >= 0"},
        {"glTF light with a negative intensity", {gltf.at("light_negative_intensity")}, "light 0 has an invalid colour or intensity"},
        {"glTF spot with an invalid cone", {gltf.at("spot_cone_invalid")}, "spot light 0 has an invalid cone"},
    };
    if (loopBudget)
        cases.push_back({"light count over the device's limit", {"--lights", "200000"}, "lights: this device's driver stops a shader's loops"});

    std::set<std::string> messages;
    for (const Case& c : cases) {
        std::string output = dir + "/out.png";
        std::vector<std::string> args = {"render", "--output", output};
        args.insert(args.end(), c.args.begin(), c.args.end());
        Outcome run = runIllum(args, dir);
        EXPECT_EQ(run.status, 1) << c.defect << ": " << run.err;
        EXPECT_EQ(lineCount(run.err), 1u) << c.defect << ": " << run.err;
        EXPECT_NE(run.err.find(c.expected), std::string::npos) << c.defect << ": " << run.err;
        EXPECT_FALSE(fs::exists(output)) << c.defect;
        EXPECT_TRUE(messages.insert(run.err).second) << c.defect << " gives the same message as another class: " << run.err;
    }
}

// The two limits on the light count (LightBuffers::checkCount), each at one
// light past it: the loop quirk's count, and the texel buffer's four texels a light.
TEST(LightLimits, EachLimitRefusesOneLightMore) {
    EXPECT_NO_THROW(LightBuffers::checkCount(120000, 120000, 1u << 27));
    try {
        LightBuffers::checkCount(120001, 120000, 1u << 27);
        ADD_FAILURE() << "the loop limit let 120001 lights through";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("120001 lights: this device's driver stops a shader's loops"), std::string::npos)
            << e.what();
    }
    EXPECT_NO_THROW(LightBuffers::checkCount(1000, 0, 4000));
    try {
        LightBuffers::checkCount(1001, 0, 4000);
        ADD_FAILURE() << "the texel buffer limit let 1001 lights through";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "1001 lights: over this device's texel buffer limit of 1000 lights (4000 texels, 4 a light)");
    }
}

}  // namespace
}  // namespace illum::test
