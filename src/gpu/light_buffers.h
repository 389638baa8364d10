// The scene's lights on the GPU, in the three forms the passes read: the
// texel buffer sorted by type (point, spot, directional), the uniform-buffer
// copy that Phong's plain loop reads one block a pass, and the world-space
// light grid that culling searches. The copy past one block and the grid are
// built only for a frame that needs them.
#pragma once

#include <vector>

#include "gpu_resources.h"
#include "gpu_types.h"
#include "scene.h"

namespace illum {

class VulkanContext;
struct DescriptorContents;
struct LightGrid;

class LightBuffers {
public:
    // One uniform block: what one shading dispatch reads.
    static constexpr VkDeviceSize kUniformBlockBytes = ILLUM_UNIFORM_LIGHTS * sizeof(gpu::Light);

    // Throws Error when the driver or the device cannot take that many lights.
    static void checkCount(const VulkanContext& context, size_t lights);
    // The same from the limits themselves: `loopLimit`, DriverQuirks::maxLights
    // (0: none); `mostTexels`, the device's maxTexelBufferElements.
    static void checkCount(size_t lights, uint32_t loopLimit, uint64_t mostTexels);

    // Empty placeholders: every descriptor binding needs a buffer.
    explicit LightBuffers(const VulkanContext& context);

    // Replaces the lights; the device must be idle. True when a buffer was
    // made anew (its descriptors must be written again).
    bool set(const std::vector<Light>& lights);

    // Whether a frame with (or without) the grid and the uniform blocks
    // finds them out of date; update() brings them up to date (the device
    // must be idle) and says whether a buffer was made anew.
    bool stale(bool grid, bool uniformBlocks) const;
    bool update(bool grid, bool uniformBlocks);

    void describe(DescriptorContents& contents) const;
    // The frame constants about the lights: counts by type and the grid.
    void describe(gpu::Frame& frame) const;

    uint32_t count() const { return uint32_t(sorted_.size()); }
    // ILLUM_LIGHT_TYPES_*: a bit for each type some light has.
    uint32_t types() const {
        const uint32_t directional = count() - pointCount_ - spotCount_;
        return (pointCount_ ? 1u << ILLUM_LIGHT_POINT : 0u) | (spotCount_ ? 1u << ILLUM_LIGHT_SPOT : 0u) |
               (directional ? 1u << ILLUM_LIGHT_DIRECTIONAL : 0u);
    }

private:
    void uploadUniformBlocks(const std::vector<gpu::Light>& lights);
    void uploadGrid(const LightGrid& grid);

    const VulkanContext& context_;
    std::vector<Light> sorted_;  // point, then spot, then directional lights, each in the scene's order
    uint32_t pointCount_ = 0, spotCount_ = 0;
    Buffer lights_, uniformLights_;
    OwnedBufferView lightTexels_;  // of lights_, what the shaders read (ILLUM_BINDING_LIGHTS)
    Buffer gridCells_, gridLights_, globalLights_;
    glm::vec3 gridOrigin_{0.0f}, gridCell_{1.0f};
    glm::uvec3 gridDims_{1u};
    uint32_t globalLightCount_ = 0;
    bool gridStale_ = true;
    bool uniformBlocksStale_ = false;  // more than one block: uploaded by the first frame that shades in passes
};

}  // namespace illum
