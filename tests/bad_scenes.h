// Scene files the loader refuses, each with the one line it gives and
// whether docs/scene.schema.json refuses it too. The command-line test
// renders each (cli_test.cpp) and the schema test validates each
// (scene_schema_test.cpp), so the two cannot drift apart.
#pragma once

#include <string>
#include <vector>

namespace illum::test {

struct BadScene {
    std::string name;      // the file's name
    std::string text;      // what it holds
    std::string expected;  // what the loader's line says after "NAME: "
    // Empty: the schema rejects it. Otherwise why a JSON Schema cannot: what
    // one value does not say alone, which the loader checks.
    std::string schemaCannot;
};

inline std::vector<BadScene> badSceneFiles() {
    const std::string acrossValues = "it compares two values of the file";
    return {
        {"malformed.json", "{\"objects\": [", "malformed JSON", "it is not JSON"},
        {"unknown.json", R"({"objects": [], "lights": [], "shadows": true})", "unknown key 'shadows'", ""},
        {"objects.json", R"({"lights": []})", "'objects' must be an array of objects", ""},
        {"shadows.json", R"({"objects": [], "lights": [{"type": "point", "shadows": 1}]})",
         "lights[0].shadows: must be true or false", ""},
        {"lighttype.json", R"({"objects": [], "lights": [{"type": "area"}]})", "lights[0].type: unknown light type 'area'", ""},
        {"lightkey.json", R"({"objects": [], "lights": [{"type": "directional", "range": 2}]})",
         "lights[0]: unknown key 'range'", ""},
        {"cutoff.json", R"({"objects": [], "lights": [{"type": "spot", "cutoff_deg": 120}]})",
         "lights[0].cutoff_deg: must be in (0, 90]", ""},
        {"attenuation.json", R"({"objects": [], "lights": [{"type": "point", "attenuation": [0, 0, 0]}]})",
         "lights[0].attenuation: must not be all zero", ""},
        {"direction.json", R"({"objects": [], "lights": [{"type": "directional", "direction": [0, 0, 0]}]})",
         "lights[0].direction: must not be a zero vector", ""},
        {"fov.json", R"({"objects": [], "camera": {"fov_y_deg": 180}})", "camera.fov_y_deg: must be in (0, 180)", ""},
        {"far.json", R"({"objects": [], "camera": {"near": 2, "far": 1}})", "camera.far: must be greater than near",
         acrossValues},
        {"eye.json", R"({"objects": [], "camera": {"eye": [1, 1, 1], "target": [1, 1, 1]}})",
         "camera: eye and target must differ", acrossValues},
        {"huge.json", R"({"objects": [], "ambient": [1e39, 0, 0]})",
         "ambient: must hold finite numbers within the 32-bit float range", ""},
        {"scale.json", R"({"objects": [{"mesh": "builtin:cube", "scale": [1, 0, 1]}]})", "objects[0].scale: must not be zero",
         ""},
        {"ns.json", R"({"objects": [{"mesh": "builtin:cube", "material": {"ns": -1}}]})",
         "objects[0].material.ns: must be >= 0", ""},
        {"environment.json", R"({"objects": [], "environment": ""})", "'environment' must be none, room or a .hdr file's path",
         ""},
        {"inline1.json", R"({"objects": [{"mesh": {"normals": []}}]})", "objects[0].mesh: missing 'positions'", ""},
        {"inline2.json", R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0]]}}]})",
         "objects[0].mesh.positions: must give whole triangles", ""},
        {"inline3.json", R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0],[0,1]]}}]})",
         "objects[0].mesh.positions[2]: must be an array of 3 numbers", ""},
        {"inline4.json", R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "indices": [0,1,3]}}]})",
         "objects[0].mesh.indices: must hold whole numbers below the number of positions (3)", acrossValues},
        {"inline5.json", R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "normals": [[0,0,1]]}}]})",
         "objects[0].mesh.normals: must have one normal per position (3)", acrossValues},
        {"inline6.json",
         R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "normals": [[0,0,1],[0,0,0],[0,0,1]]}}]})",
         "objects[0].mesh.normals: [1] must not be a zero vector", ""},
        {"inline7.json", R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "uvs": []}}]})",
         "objects[0].mesh: unknown key 'uvs'", ""},
        {"inline8.json", R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]]}}]})",
         "objects[0].mesh.positions: must give whole triangles", "a JSON Schema cannot ask for a multiple of 3 items"},
        // Whitted's material keys.
        {"reflect.json", R"({"objects": [{"mesh": "builtin:cube", "material": {"reflect": [-1, 0, 0]}}]})",
         "objects[0].material.reflect: must not be negative", ""},
        {"transmit.json", R"({"objects": [{"mesh": "builtin:cube", "material": {"transmit": 0.5}}]})",
         "objects[0].material.transmit: must be an array of 3 numbers", ""},
        {"ior.json", R"({"objects": [{"mesh": "builtin:cube", "material": {"ior": 0}}]})",
         "objects[0].material.ior: must be between 0.000001 and 1000000", ""},
        {"ior-tiny.json", R"({"objects": [{"mesh": "builtin:cube", "material": {"ior": 1e-30}}]})",
         "objects[0].material.ior: must be between 0.000001 and 1000000", ""},
        {"ior-huge.json", R"({"objects": [{"mesh": "builtin:cube", "material": {"ior": 1e30}}]})",
         "objects[0].material.ior: must be between 0.000001 and 1000000", ""},
        {"ior2.json", R"({"objects": [{"mesh": "builtin:cube", "material": {"ior": "glass"}}]})",
         "objects[0].material.ior: must be a number", ""},
        {"mesh.json", R"({"objects": [{"mesh": "absent.gltf"}]})", "objects[0].mesh: ", "it names a file that is not there"},
    };
}

}  // namespace illum::test
