// The world-space grid of lights that tiled culling (shaders/cull.comp)
// searches: each light with a range is listed in every cell its range
// sphere's box touches; lights without a range (and directional lights)
// reach everywhere and are listed apart.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "scene.h"

namespace illum {

struct LightGrid {
    glm::vec3 origin{0.0f};      // the lower corner
    glm::vec3 cell{1.0f};        // one cell's size
    glm::uvec3 dims{1u};         // cells per axis
    std::vector<glm::uvec2> cells;   // per cell x + dims.x * (y + dims.y * z): first index, count
    std::vector<uint32_t> lights;    // light indices, cell by cell
    std::vector<uint32_t> global;    // lights without a range
};

// Cells about twice the largest range wide, at most 128 a side.
LightGrid buildLightGrid(const std::vector<Light>& lights);

}  // namespace illum
