// The last check on every scene before the renderer sees it, whatever made
// it (scene file, glTF, built-in): the loaders check what they read, and this
// checks what came out after transforms and composition, so that no NaN, zero
// vector or out-of-range value reaches the GPU or the CPU reference.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "scene.h"

namespace illum {

// Totals a scene may reach; SceneBuilder checks them before it allocates.
constexpr uint64_t kMaxSceneVertices = 1ull << 25;   // 1.2 GiB of vertices on the host
constexpr uint64_t kMaxSceneTriangles = 1ull << 25;
constexpr uint32_t kMaxTextureSide = 16384;

// The one rule for what a light may hold, whatever made it: the scene file
// reader, the glTF reader and the demo's panel apply it as they go, and
// checkScene once more at the end. Says which field is at fault (as a scene
// file names it) and what is wrong with it, or nothing for a valid light.
struct LightProblem {
    const char* field;
    const char* problem;
};
std::optional<LightProblem> lightProblem(const Light& light);

// Throws Error "<source>: <what>: <problem>", e.g. "scene.json: light 2:
// cutoff_deg must be in (0, 90]".
void checkScene(const Scene& scene, const std::string& source);

}  // namespace illum
