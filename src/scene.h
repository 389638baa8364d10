// What illum renders: a camera, lights, materials and one world-space
// triangle list. Scene files, glTF files and built-in scenes all become this
// (scene_builder.h), and the renderer and the CPU reference read only this.
#pragma once

#include <glm/glm.hpp>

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
};

struct Material {
    glm::vec3 ka{0.2f};
    glm::vec3 kd{0.8f};
    glm::vec3 ks{0.5f};
    float ns = 32.0f;
    glm::vec3 emission{0.0f};
    int baseColorTexture = -1;  // scales ka and kd; index into Scene::textures, or -1
    int emissionTexture = -1;   // scales emission; likewise
};

// RGBA8, sRGB-encoded, rows top to bottom (as glTF images are stored).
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
};

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 texcoord{0.0f};
    uint32_t material = 0;
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 centre() const { return (min + max) * 0.5f; }
    float radius() const { return glm::length(max - min) * 0.5f; }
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

    size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace illum
