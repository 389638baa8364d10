// What illum renders: a camera, lights, materials and one world-space
// triangle list. Scene files, glTF files and built-in scenes all become this
// (scene_builder.h), and the renderer and the CPU reference read only this.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "named_values.h"

namespace illum {

enum class LightType { Point, Spot, Directional };
inline constexpr NameTable<LightType, 3> kLightTypeNames{
    {{LightType::Point, "point"}, {LightType::Spot, "spot"}, {LightType::Directional, "directional"}}};

struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit; the direction the light travels
    float cutoffDeg = 45.0f;                 // spot cone half-angle theta_l, in (0, 90]
    float exponent = 0.0f;                   // spot exponent a_l
    glm::vec3 intensity{1.0f};               // I_l, RGB
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f}; // a0, a1, a2 of 1 / (a0 + a1 d + a2 d^2)
    float range = 0.0f;                      // 0: no window, no cut-off
    bool shadows = false;                    // visibility by a shadow ray (ray queries; docs/design.md, "Shadows")
};

// --shadows: every light casts shadows, none does, or each as its scene file
// says (Light::shadows; glTF's lights and procedural ones then cast none).
enum class ShadowChoice { On, Off, Scene };
inline constexpr NameTable<ShadowChoice, 3> kShadowChoiceNames{
    {{ShadowChoice::On, "on"}, {ShadowChoice::Off, "off"}, {ShadowChoice::Scene, "scene"}}};

// `lights` with Light::shadows set as `choice` says.
inline std::vector<Light> withShadows(std::vector<Light> lights, ShadowChoice choice) {
    if (choice != ShadowChoice::Scene)
        for (Light& l : lights) l.shadows = choice == ShadowChoice::On;
    return lights;
}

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

struct Camera {
    glm::vec3 eye{0.0f, 1.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovYDeg = 45.0f;
    float orthoHeight = 0.0f;  // > 0: orthographic, the view's height in world units
    float nearPlane = 0.1f;
    float farPlane = 100.0f;
    // Made by fitCamera: a command refits it to the shape of the view it
    // renders (fittedToView), so that a narrow view frames the bounds too.
    bool fitted = false;
};

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 texcoord{0.0f};   // TEXCOORD_0
    glm::vec2 texcoord1{0.0f};  // TEXCOORD_1
    glm::vec4 colour{1.0f};     // COLOR_0: rgb scales the base colour (k_a and k_d), a the alpha
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // xyz unit tangent, w bitangent sign (normal maps)
    uint32_t material = 0;
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 centre() const { return (min + max) * 0.5f; }
    float radius() const { return glm::length(max - min) * 0.5f; }
};

// One placed model: a scene file's object, a glTF file, a built-in scene's
// part. Its triangles run from firstTriangle to the next object's.
struct SceneObject {
    std::string name;
    uint32_t firstTriangle = 0;
};

struct Scene {
    Camera camera;
    glm::vec3 ambient{0.1f};
    glm::vec3 background{0.0f};
    std::vector<Light> lights;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Vertex> vertices;   // world space
    std::vector<uint32_t> indices;  // triangle list
    Bounds bounds;                  // of the vertices
    std::vector<SceneObject> objects;  // in triangle order
    std::vector<std::string> notes; // one line each: what a model has that illum ignores (Model::notes)

    size_t triangleCount() const { return indices.size() / 3; }
    // The object a triangle belongs to (index into objects), or -1 where none is recorded.
    int objectOf(uint32_t triangle) const {
        int found = -1;
        for (size_t i = 0; i < objects.size() && objects[i].firstTriangle <= triangle; ++i) found = int(i);
        return found;
    }
};

}  // namespace illum
