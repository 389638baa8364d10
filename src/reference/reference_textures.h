// Texture sampling and a pixel's material coefficients in double precision,
// as shaders/textures.glsl and shaders/material.glsl compute them: the CPU
// reference's half of the materials (reference_pixel.h is the rest).
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <vector>

#include "material_mapping.h"
#include "scene.h"

namespace illum::reference {

// Each texture's mip chain (src/model/mipmaps.h), made once per scene.
using MipChains = std::vector<std::vector<Texture>>;
MipChains mipChains(const Scene& scene);

// The texture coordinates at a pixel, per TEXCOORD set, and their change to
// the next pixel right and down (shaders/material.glsl's PixelTexcoords).
struct Texcoords {
    glm::dvec2 at[2], dx[2], dy[2];
};

// A texture slot at the pixel: its TEXCOORD set, then its transform, then
// its sampler, the level chosen from the footprint. RGBA; `srgb` decodes
// RGB (alpha is always linear). An empty slot reads (1, 1, 1, 1).
glm::dvec4 sampleSlot(const MipChains& chains, const TextureSlot& slot, const Texcoords& uv, bool srgb);

// The normal N under the material's normal map (none: N).
glm::dvec3 mappedNormal(const MipChains& chains, const Material& m, const Texcoords& texcoords, glm::dvec3 N,
                        glm::dvec4 tangent);

// A texture's value where a material read it (illum explain prints them).
struct TextureValue {
    const char* slot;  // "base colour", "emission", "metallic-roughness", "occlusion", "normal"
    int texture;       // into Scene::textures
    glm::dvec4 value;  // as read: base colour and emission decoded from sRGB
};

// The pixel's k_a, k_d, k_s, n_s and I_e.
struct PixelMaterial {
    PhongCoefficients c;
    glm::dvec3 emission{0.0};
};

// `phongShading`: the roughness texture and the normal map are read (as on
// the GPU, only Phong shading reads them). `read`, if given, gets each
// texture value used.
// `environment`: the scene has one (metallicRoughnessCoefficients).
PixelMaterial pixelMaterial(const MipChains& chains, const Material& m, const Texcoords& texcoords,
                            const glm::dvec3& vertexColour, bool phongShading, bool environment,
                            std::vector<TextureValue>* read = nullptr);

// Flat's and Gouraud's material where they evaluate the model, a face's
// centroid or a vertex (shaders/material.glsl, pointShininess; docs/design.md,
// "Textures at the points"): `pixel` (pixelMaterial without Phong shading)
// with, for a metallic-roughness material with a roughness texture, n_s
// from that texture at `at` and k_s times (n_s + 2) / 8; `specularScale`
// is that factor (1 otherwise), which the pixel's F0 times the point's
// scaled specular sum makes whole.
struct PointMaterial {
    PixelMaterial material;
    double specularScale = 1.0;
    std::optional<TextureValue> texel;  // what the roughness texture read there
};
PointMaterial pointMaterial(const MipChains& chains, const Material& m, const PixelMaterial& pixel, const Texcoords& at);

// The texture coordinates and footprint of flat's point, the centroid of
// triangle `corners` over a square of the face's width (sqrt(2 x its area)
// in each set), and of Gouraud's, vertex `v` over a square of its fan's
// width (Vertex::texcoordFootprint).
Texcoords centroidTexcoords(const Scene& scene, const uint32_t* corners);
Texcoords vertexTexcoords(const Scene& scene, uint32_t v);

}  // namespace illum::reference
