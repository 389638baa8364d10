#include "light_grid.h"

#include <algorithm>
#include <cmath>

namespace illum {

LightGrid buildLightGrid(const std::vector<Light>& lights) {
    LightGrid grid;
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    float largest = 0.0f;
    std::vector<uint32_t> ranged;
    for (uint32_t i = 0; i < lights.size(); ++i) {
        const Light& l = lights[i];
        if (l.type == LightType::Directional || !(l.range > 0.0f)) {
            grid.global.push_back(i);
            continue;
        }
        ranged.push_back(i);
        lo = glm::min(lo, l.position - l.range);
        hi = glm::max(hi, l.position + l.range);
        largest = std::max(largest, l.range);
    }
    if (ranged.empty()) {
        grid.cells.assign(1, glm::uvec2(0u));
        return grid;
    }
    constexpr uint32_t kMaxSide = 128;
    glm::vec3 extent = glm::max(hi - lo, glm::vec3(1e-6f));
    for (int k = 0; k < 3; ++k) {
        grid.dims[k] = std::clamp(uint32_t(std::ceil(extent[k] / (2.0f * largest))), 1u, kMaxSide);
        grid.cell[k] = extent[k] / float(grid.dims[k]);
    }
    grid.origin = lo;

    // The cells a light's box touches, widened where it lies within rounding
    // of a cell wall: cull.comp computes a light's first cell in float on the
    // GPU and must find the light listed there.
    auto cellRange = [&](const Light& l, glm::ivec3& c0, glm::ivec3& c1) {
        constexpr float kMargin = 1e-3f;  // in cells
        glm::vec3 a = (l.position - l.range - grid.origin) / grid.cell, b = (l.position + l.range - grid.origin) / grid.cell;
        glm::ivec3 top = glm::ivec3(grid.dims) - 1;
        c0 = glm::clamp(glm::ivec3(glm::floor(a - kMargin)), glm::ivec3(0), top);
        c1 = glm::clamp(glm::ivec3(glm::floor(b + kMargin)), glm::ivec3(0), top);
    };
    size_t cellCount = size_t(grid.dims.x) * grid.dims.y * grid.dims.z;
    std::vector<uint32_t> counts(cellCount, 0);
    auto forEachCell = [&](const Light& l, auto&& visit) {
        glm::ivec3 c0, c1;
        cellRange(l, c0, c1);
        for (int z = c0.z; z <= c1.z; ++z)
            for (int y = c0.y; y <= c1.y; ++y)
                for (int x = c0.x; x <= c1.x; ++x) visit(size_t(x) + grid.dims.x * (size_t(y) + grid.dims.y * size_t(z)));
    };
    for (uint32_t i : ranged) forEachCell(lights[i], [&](size_t c) { ++counts[c]; });
    grid.cells.resize(cellCount);
    uint32_t offset = 0;
    for (size_t c = 0; c < cellCount; ++c) {
        grid.cells[c] = glm::uvec2(offset, 0u);
        offset += counts[c];
    }
    grid.lights.resize(offset);
    for (uint32_t i : ranged)
        forEachCell(lights[i], [&](size_t c) { grid.lights[grid.cells[c].x + grid.cells[c].y++] = i; });
    return grid;
}

}  // namespace illum
