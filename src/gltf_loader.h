// glTF 2.0 (.gltf with external or embedded buffers, .glb) through tinygltf,
// with the checks tinygltf 2.7 does not make (shared/docs/gltf-hardening.md):
// illum checks the GLB container and the JSON nesting before tinygltf sees
// them, restricts file access to the model's folder, decodes images itself
// with a size cap, and validates every index, range and value before reading.
//
// What it reads: every node of the default scene (matrices or TRS, mirrored
// nodes keep their facing), every primitive of mode TRIANGLES (strips and fans
// are converted; points and lines are skipped), POSITION, NORMAL (computed
// when absent), TEXCOORD_n of the base colour texture, materials, the first
// camera, and KHR_lights_punctual lights. docs/gltf.md says how materials and
// lights map onto the model.
#pragma once

#include <string>
#include <vector>

#include "model.h"

namespace illum {

// Throws illum::Error "<path>: <problem>" for anything it cannot use.
Model loadGltf(const std::string& path);

// The same for a file's bytes already in memory (the fuzzer's entry point):
// `path` names it in errors, and its folder is the only one that external
// buffers and images may be read from.
Model loadGltfFromMemory(const std::vector<unsigned char>& bytes, const std::string& path);

}  // namespace illum
