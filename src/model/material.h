// A surface's material and the textures it reads: the model's coefficients
// as given, or glTF's metallic-roughness parameters that material_mapping.h
// turns into them per pixel.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace illum {

// How a texture coordinate outside [0, 1] wraps (glTF's sampler wrapS, wrapT).
enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
// Between mip levels (glTF's minFilter): none (level 0 only), the nearest
// level, or a blend of the two nearest (trilinear).
enum class MipFilter { None, Nearest, Linear };

// Where a material reads a texture: which one, which TEXCOORD set (0 or 1),
// KHR_texture_transform's matrix, uv' = transform * (uv, 1), and the
// sampler's wrap modes and filter.
struct TextureSlot {
    int index = -1;  // into Scene::textures; -1: none (the texture reads as 1)
    int texCoord = 0;
    glm::mat3x2 transform{1.0f};
    Wrap wrapU = Wrap::Repeat;
    Wrap wrapV = Wrap::Repeat;
    bool magnifyNearest = false;  // magnified: the nearest texel, not bilinear
    bool minifyNearest = false;   // minified: likewise, within a level
    MipFilter mipmaps = MipFilter::Linear;
};

// Coefficients: k_a, k_d, k_s and n_s as given (scene files, built-in scenes).
// MetallicRoughness: glTF's material; `baseColor`, `metallic` and `roughness`
// give k_a, k_d, k_s and n_s per pixel (material_mapping.h), and ka, kd, ks,
// ns are not read. Unlit (KHR_materials_unlit): the base colour is emitted,
// and nothing else.
enum class MaterialKind { Coefficients, MetallicRoughness, Unlit };

// glTF's alphaMode. The coverage is alpha = `alpha` x the base colour
// texture's alpha x COLOR_0's alpha. Opaque: alpha is not read. Mask: the
// surface is there where alpha >= `alphaCutoff`. Blend: stochastic
// transparency, a pixel keeps the surface with probability alpha
// (docs/gltf.md, "Alpha").
enum class AlphaMode { Opaque, Mask, Blend };

struct Material {
    MaterialKind kind = MaterialKind::Coefficients;
    glm::vec3 ka{0.2f};
    glm::vec3 kd{0.8f};
    glm::vec3 ks{0.5f};
    float ns = 32.0f;
    glm::vec3 emission{0.0f};
    glm::vec3 baseColor{1.0f};  // MetallicRoughness and Unlit
    float metallic = 1.0f;      // MetallicRoughness, each in [0, 1]
    float roughness = 1.0f;
    float occlusionStrength = 1.0f;
    TextureSlot baseColorTexture;          // sRGB; scales ka and kd (Coefficients) or the base colour
    TextureSlot emissionTexture;           // sRGB; scales emission
    TextureSlot metallicRoughnessTexture;  // linear; B scales metallic, G roughness
    TextureSlot occlusionTexture;          // linear; R scales the ambient term
    TextureSlot normalTexture;             // linear; tangent-space normals (Phong shading only)
    float normalScale = 1.0f;              // scales the normal map's x and y
    float alpha = 1.0f;                    // the base colour factor's alpha
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;              // Mask only
    // False: a face seen from behind (its winding clockwise on screen) is
    // culled. True: it is drawn, lit with its normal flipped toward the viewer.
    bool doubleSided = false;
    // Whitted ray tracing only (the other methods are local and ignore
    // them): k_r scales what the reflected ray finds, k_t what the refracted
    // ray finds, and ior is the index of refraction relative to the outside.
    // (MetallicRoughness derives k_r from F0 and the roughness, and k_t from
    // `transmission` and the base colour: material_mapping.h.)
    glm::vec3 reflect{0.0f};
    glm::vec3 transmit{0.0f};
    float ior = 1.5f;
    float transmission = 0.0f;  // MetallicRoughness: KHR_materials_transmission's factor
};

// A material's four texture slots, in the order above (Material or const Material).
template <typename M>
auto textureSlots(M& m) {
    return std::array{&m.baseColorTexture, &m.emissionTexture, &m.metallicRoughnessTexture, &m.occlusionTexture,
                      &m.normalTexture};
}

// RGBA8 as the image stores it, rows top to bottom (as glTF images are). A
// colour slot reads it as sRGB, a data slot as linear (Material).
struct Texture {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint32_t> texels;
};

}  // namespace illum
