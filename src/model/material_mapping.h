// How glTF's metallic-roughness material becomes the model's k_a, k_d, k_s
// and n_s (docs/gltf.md derives it from glTF's BRDF). shaders/material.glsl
// is the same mapping in GLSL; the loader, the GPU upload and the CPU
// reference use this one.
#pragma once

#include <glm/glm.hpp>

#include "shared_types.h"

namespace illum {

// F0, the reflectance at normal incidence, of glTF's dielectrics (IOR 1.5).
inline constexpr double kDielectricF0 = ILLUM_DIELECTRIC_F0;

// The Blinn-Phong exponent of the lobe that matches glTF's microfacet lobe
// of roughness r (alpha = r^2): 2 / alpha^2 - 2, kept in [1, 2048].
double shininessForRoughness(double roughness);

struct PhongCoefficients {
    glm::dvec3 ka{0.0}, kd{0.0}, ks{0.0};
    double ns = 1.0;
};

// `base` the base colour (factor x texture x vertex colour), `occlusion` the
// occlusion texture's value after its strength (1: none).
PhongCoefficients metallicRoughnessCoefficients(const glm::dvec3& base, double metallic, double roughness,
                                                double occlusion);

}  // namespace illum
