// docs/scene.schema.json against the loader: the schema is a Draft 2020-12
// schema; it accepts every scene file the project has; it rejects the bad
// scene files of the command-line test's table wherever one value says they
// are bad; and each default it states is the loader's.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "bad_scenes.h"
#include "errors.h"
#include "run_illum.h"
#include "scene_loader.h"

namespace illum::test {
namespace {

namespace fs = std::filesystem;

const std::string kSchema = std::string(ILLUM_SOURCE_DIR) + "/docs/scene.schema.json";

struct Verdict {
    std::string result;  // valid, invalid or not-json
    std::string why;
};

// tests/validate_scenes.py's verdict on each file, under Debian's python3,
// for which python3-jsonschema is packaged (scripts/bootstrap.sh).
std::map<std::string, Verdict> validated(const std::vector<std::string>& files) {
    std::string command = "/usr/bin/python3 '" + std::string(ILLUM_SOURCE_DIR) + "/tests/validate_scenes.py' '" + kSchema + "'";
    for (const std::string& file : files) command += " '" + file + "'";
    command += " 2>&1";
    std::map<std::string, Verdict> verdicts;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) {
        ADD_FAILURE() << "could not run " << command;
        return verdicts;
    }
    std::string output;
    char buffer[4096];
    for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
    int status = pclose(pipe);
    EXPECT_EQ(status, 0) << output;
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
        size_t tab = line.find('\t'), second = line.find('\t', tab + 1);
        if (tab == std::string::npos) continue;
        verdicts[line.substr(0, tab)] = {line.substr(tab + 1, second == std::string::npos ? std::string::npos : second - tab - 1),
                                         second == std::string::npos ? "" : line.substr(second + 1)};
    }
    return verdicts;
}

std::string writeFile(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

// A scene file that names every key the loader takes, at a value other than its default.
const char* kEveryKey = R"({
  "$schema": "../docs/scene.schema.json",
  "camera": {"eye": [3, 3, 3], "target": [0, 0.5, 0], "up": [0, 1, 0.1], "fov_y_deg": 50, "ortho_height": 4, "near": 0.5, "far": 20},
  "ambient": [0.1, 0.2, 0.3], "background": [0.02, 0.02, 0.05], "environment": "room",
  "objects": [
    {"mesh": "builtin:sphere?segments=6&rings=3", "translate": [0, 1, 0], "rotate_deg": [10, 20, 30], "scale": [1, -1, 1],
     "double_sided": true,
     "material": {"ka": [0.1, 0.1, 0.1], "kd": [0.5, 0.5, 0.5], "ks": [1, 1, 1], "ns": 0, "emission": [0.1, 0, 0],
                  "reflect": [0.2, 0.2, 0.2], "transmit": [0.5, 0.5, 0.5], "ior": 1.33}},
    {"mesh": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "normals": [[0, 0, 1], [0, 0, 1], [0, 0, 1]], "indices": [0, 1, 2]}}
  ],
  "lights": [
    {"type": "point", "position": [1, 2, 1], "intensity": [1, 1, 1], "attenuation": [0, 0, 1], "range": 5, "shadows": true},
    {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "cutoff_deg": 90, "exponent": 2, "intensity": [1, 0, 0],
     "attenuation": [1, 0.5, 0], "range": 0, "shadows": false},
    {"type": "directional", "direction": [0, -1, -1], "intensity": [0.2, 0.2, 0.2], "shadows": true}
  ]
})";

TEST(SceneSchema, AcceptsEverySceneFileOfTheProject) {
    std::vector<std::string> files;
    for (const char* folder : {"/data", "/tests/fuzz/corpus/scene_json"})
        for (const auto& entry : fs::directory_iterator(std::string(ILLUM_SOURCE_DIR) + folder))
            if (entry.path().extension() == ".json") files.push_back(entry.path().string());
    std::string dir = freshTestDirectory("scene_schema_");
    std::string everyKey = writeFile(dir + "/every-key.json", kEveryKey);
    files.push_back(everyKey);
    ASSERT_NO_THROW(parseSceneJson(kEveryKey, everyKey));  // "$schema" included

    std::map<std::string, Verdict> verdicts = validated(files);
    ASSERT_EQ(verdicts.size(), files.size());
    for (const std::string& file : files) {
        std::string name = fs::path(file).filename().string();
        // The fuzzer's seed for a number past the float range is not JSON.
        std::string expected = name == "regression-number-out-of-range.json" ? "not-json" : "valid";
        EXPECT_EQ(verdicts[file].result, expected) << file << ": " << verdicts[file].why;
    }
}

TEST(SceneSchema, RejectsEachBadSceneFileThatOneValueMakesBad) {
    std::string dir = freshTestDirectory("scene_schema_bad_");
    const std::vector<BadScene> cases = badSceneFiles();
    std::vector<std::string> files;
    for (const BadScene& bad : cases) {
        std::string path = writeFile(dir + "/" + bad.name, bad.text);
        files.push_back(path);
        // The loader refuses each (the command-line test checks its one line and exit status).
        try {
            parseSceneJson(bad.text, path);
            ADD_FAILURE() << bad.name << ": the loader took it";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(bad.expected), std::string::npos) << e.what();
        }
    }
    std::map<std::string, Verdict> verdicts = validated(files);
    for (size_t i = 0; i < files.size(); ++i) {
        const BadScene& bad = cases[i];
        const Verdict& verdict = verdicts[files[i]];
        if (bad.schemaCannot.empty())
            EXPECT_EQ(verdict.result, "invalid") << bad.name << " (the loader: " << bad.expected << ")";
        else  // and should the schema learn to, the table says so
            EXPECT_NE(verdict.result, "invalid") << bad.name << " is marked as beyond a schema (" << bad.schemaCannot
                                                 << ") but the schema rejects it: " << verdict.why;
    }
}

// What the loader made of a scene, in the terms a scene file sets.
std::string described(const Scene& s) {
    std::ostringstream out;
    auto v = [&](glm::vec3 x) { out << x.x << ',' << x.y << ',' << x.z << ' '; };
    v(s.camera.eye), v(s.camera.target), v(s.camera.up);
    out << s.camera.fovYDeg << ' ' << s.camera.orthoHeight << ' ' << s.camera.nearPlane << ' ' << s.camera.farPlane << '\n';
    v(s.ambient), v(s.background);
    out << (s.environmentChoice.empty() ? "none" : s.environmentChoice) << '\n';
    for (const Light& l : s.lights) {
        v(l.position), v(l.direction), v(l.intensity), v(l.attenuation);
        out << int(l.type) << ' ' << l.cutoffDeg << ' ' << l.exponent << ' ' << l.range << ' ' << l.shadows << '\n';
    }
    for (const Material& m : s.materials) {
        v(m.ka), v(m.kd), v(m.ks), v(m.emission), v(m.reflect), v(m.transmit);
        out << m.ns << ' ' << m.ior << ' ' << m.doubleSided << '\n';
    }
    for (const Vertex& vertex : s.vertices) v(vertex.position), v(vertex.normal);
    return out.str();
}

// Each key with a default in the schema, given at that default, loads as if
// it were absent: the schema's defaults are the loader's.
TEST(SceneSchema, EachDefaultItStatesIsTheLoaders) {
    nlohmann::json schema = nlohmann::json::parse(std::ifstream(kSchema));
    const nlohmann::json& defs = schema["$defs"];
    auto defaultOf = [&](const nlohmann::json& property) -> nlohmann::json {
        if (property.contains("default")) return property["default"];
        if (property.contains("$ref")) {
            std::string ref = property["$ref"];
            const nlohmann::json& def = defs[ref.substr(ref.rfind('/') + 1)];
            if (def.contains("default")) return def["default"];
        }
        return nullptr;
    };
    using nlohmann::json;
    const json cube = {{"mesh", "builtin:cube"}};
    // Where each part of the schema sits in a scene, as (the scene without
    // the key, the object the key goes into).
    struct Place {
        const json& properties;
        std::function<json(json)> sceneWith;  // the scene with this object at the place
    };
    std::vector<std::pair<std::string, Place>> places = {
        {"root", {schema["properties"], [&](json o) { o["objects"] = json::array({cube}); o["lights"] = json::array(); return o; }}},
        {"camera", {defs["camera"]["properties"], [&](json o) { return json{{"objects", json::array({cube})}, {"camera", o}, {"lights", json::array()}}; }}},
        {"material", {defs["material"]["properties"], [&](json o) {
                          json object = cube;
                          object["material"] = o;
                          return json{{"objects", json::array({object})}, {"lights", json::array()}};
                      }}},
        {"object", {defs["object"]["properties"], [&](json o) {
                        o["mesh"] = "builtin:cube";
                        return json{{"objects", json::array({o})}, {"lights", json::array()}};
                    }}},
    };
    for (const char* type : {"point", "spot", "directional"})
        places.push_back({std::string(type) + "Light", {defs[std::string(type) + "Light"]["properties"], [type](json o) {
                              o["type"] = type;
                              return json{{"objects", json::array({json{{"mesh", "builtin:cube"}}})}, {"lights", json::array({o})}};
                          }}});
    size_t checked = 0;
    for (const auto& [where, place] : places) {
        std::string without = described(parseSceneJson(place.sceneWith(json::object()).dump(), where + ".json"));
        for (const auto& [key, property] : place.properties.items()) {
            json value = defaultOf(property);
            if (value.is_null()) continue;
            json object = json::object();
            object[key] = value;
            std::string text = place.sceneWith(object).dump();
            try {
                EXPECT_EQ(described(parseSceneJson(text, where + ".json")), without) << where << "." << key << " at " << value;
            } catch (const Error& e) {
                ADD_FAILURE() << where << "." << key << " at its default " << value << ": " << e.what();
            }
            ++checked;
        }
    }
    EXPECT_GE(checked, 30u);  // every default the schema states: none was skipped by a wrong path
}

}  // namespace
}  // namespace illum::test
