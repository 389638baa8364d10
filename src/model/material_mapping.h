// How glTF's metallic-roughness material becomes the model's k_a, k_d, k_s
// and n_s (docs/gltf.md derives it from glTF's BRDF). shaders/material.glsl
// is the same mapping in GLSL; the loader, the GPU upload and the CPU
// reference use this one.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "material.h"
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
    // Whitted's (the local methods ignore them): k_r, k_t and the index of refraction.
    glm::dvec3 kr{0.0}, kt{0.0};
    double ior = 1.5;
};

// `base` the base colour (factor x texture x vertex colour), `occlusion` the
// occlusion texture's value after its strength (1: none), `transmission`
// KHR_materials_transmission's factor (0: none), `ior` KHR_materials_ior's.
// `environment`: the scene has one, whose specular term reflects F0's share
// of the surroundings, so k_a keeps only the diffuse share (docs/gltf.md).
PhongCoefficients metallicRoughnessCoefficients(const glm::dvec3& base, double metallic, double roughness,
                                                double occlusion, double transmission = 0.0, double ior = 1.5,
                                                bool environment = false);

// The colour that points and lines of `m` are drawn in, unlit, before their
// vertex colour scales it (docs/gltf.md, "Points and lines"): the base
// colour (k_d for a material of coefficients) plus the emission. Their
// textures are not read (the loader notes it where a file's points or
// lines have any).
glm::vec3 strokeColour(const Material& m);

// How many rays (reflected, refracted) a Whitted hit on `m` may cast: 0, 1
// or 2. A metallic-roughness material reflects wherever its roughness can be
// below 1 (material_mapping.cpp, k_r), a texture's included.
uint32_t secondaryRays(const Material& m);
// The most that a hit on any of `materials` may cast.
uint32_t secondaryRays(const std::vector<Material>& materials);

}  // namespace illum
