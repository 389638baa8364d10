// glTF 2.0 (.gltf with external or embedded buffers, .glb) through tinygltf,
// with the checks tinygltf 2.7 does not make (shared/docs/gltf-hardening.md):
// illum checks the GLB container and the JSON nesting before tinygltf sees
// them, restricts file access to the model's folder, decodes images itself
// with a size cap, and validates every index, range and value before reading.
//
// What it reads: every node of one scene (matrices or TRS, mirrored nodes
// keep their facing), the triangles of every primitive, their attributes,
// materials and textures, every placed camera, and KHR_lights_punctual
// lights. docs/gltf.md lists exactly what, and how materials and lights map
// onto the model.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model.h"

namespace illum {

struct GltfOptions {
    std::optional<uint32_t> scene;  // --scene: which of the file's scenes; default its 'scene', else 0
};

// Throws illum::Error "<path>: <problem>" for anything it cannot use.
Model loadGltf(const std::string& path, const GltfOptions& options = {});

// The same for a file's bytes already in memory (the fuzzer's entry point):
// `path` names it in errors, and its folder is the only one that external
// buffers and images may be read from.
Model loadGltfFromMemory(const std::vector<unsigned char>& bytes, const std::string& path,
                         const GltfOptions& options = {});

}  // namespace illum
