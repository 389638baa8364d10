// The scene in the layouts the shaders read (shaders/shared_types.h).
#pragma once

#include <vector>

#include "scene.h"

#include "../shaders/shared_types.h"

namespace illum {

static_assert(sizeof(gpu::Vertex) == 80);
static_assert(sizeof(gpu::Light) == 64);
static_assert(sizeof(gpu::Material) == 22 * 16);
static_assert(sizeof(gpu::TextureInfo) == 16);
static_assert(sizeof(gpu::Frame) == 64 + 14 * 16);

std::vector<gpu::Vertex> gpuVertices(const Scene& scene);
std::vector<gpu::Light> gpuLights(const std::vector<Light>& lights);
std::vector<gpu::Material> gpuMaterials(const std::vector<Material>& materials);

// Whether anything varies inside a material (textures, vertex colours): the
// shading pass then evaluates each pixel's coefficients (MATERIAL_INPUTS).
bool needsMaterialInputs(const Scene& scene);

// All textures in one buffer of RGBA8 texels, and where each one starts.
struct GpuTextures {
    std::vector<uint32_t> texels;
    std::vector<gpu::TextureInfo> infos;
};
GpuTextures gpuTextures(const std::vector<Texture>& textures);

}  // namespace illum
