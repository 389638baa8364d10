// The scene in the layouts the shaders read (shaders/shared_types.h).
#pragma once

#include <vector>

#include "scene.h"

#include "shared_types.h"

namespace illum {

static_assert(sizeof(gpu::Vertex) == 80);
static_assert(sizeof(gpu::Light) == 64);
static_assert(sizeof(gpu::Material) == ILLUM_MATERIAL_TEXELS * 16);
static_assert(sizeof(gpu::TextureInfo) == 16);
static_assert(sizeof(gpu::Frame) == 64 + 16 * (16 + 9 + 1));
static_assert(ILLUM_SHADE_GROUP_X % 4 == 0 && ILLUM_SHADE_GROUP_Y % 2 == 0, "shade.comp's pixelInGroup");

std::vector<gpu::Vertex> gpuVertices(const Scene& scene);
std::vector<gpu::Light> gpuLights(const std::vector<Light>& lights);
// `textureFirstLevels`: TextureLayout::firstLevels, where each texture's levels start.
std::vector<gpu::Material> gpuMaterials(const std::vector<Material>& materials,
                                        const std::vector<uint32_t>& textureFirstLevels);

// Whether anything varies inside a material (textures, vertex colours): the
// shading pass then evaluates each pixel's coefficients (MATERIAL_INPUTS).
bool needsMaterialInputs(const Scene& scene);

// How the G-buffer pass treats faces. `cullBackFaces`: every material is
// single-sided, so the pipeline culls the faces seen from behind.
// `fragmentTests`: some material is alpha-masked or blended, or single- and
// double-sided materials are mixed, so each fragment looks at its material
// (the specialization constant FACE_TESTS of gbuffer.frag). Only the
// materials some triangle uses count.
struct FaceRules {
    bool cullBackFaces = true;
    bool fragmentTests = false;
};
FaceRules faceRules(const Scene& scene);

// Whether any material is double-sided: Gouraud then also sums the lights
// for each vertex's flipped normal, for the faces seen from behind.
bool anyDoubleSided(const Scene& scene);

// All textures in one buffer of RGBA8 texels, each followed by its mip
// levels (mipmaps.h), and one TextureInfo per level: a texture's levels
// are consecutive infos, from firstLevels[texture].
struct TextureLayout {
    std::vector<gpu::TextureInfo> infos;
    std::vector<uint32_t> firstLevels;
    size_t texels = 0;  // in the buffer, all textures' levels
};
TextureLayout textureLayout(const std::vector<Texture>& textures);
// Every texture's chain, made on worker threads straight into `out`
// (layout.texels texels: the buffer's own memory, where it is mapped).
void writeTextureTexels(const std::vector<Texture>& textures, const std::vector<Material>& materials,
                        const TextureLayout& layout, uint32_t* out);

}  // namespace illum
