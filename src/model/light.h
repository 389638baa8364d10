// A light of the model (shared/docs/illumination.md): its kind, where it
// is, what it emits and how that falls off with distance and angle.
#pragma once

#include <glm/glm.hpp>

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

}  // namespace illum
