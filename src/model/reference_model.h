// The illumination model of shared/docs/illumination.md in C++, double
// precision: the reference the GPU results are tested against. Kept short so
// that it can be checked by eye against the formulas.
#pragma once

#include <glm/glm.hpp>

#include <functional>
#include <vector>

#include "material_mapping.h"
#include "light.h"
#include "material.h"

namespace illum::reference {

enum class SpecularTerm { Blinn, Phong };

// The two sums the model multiplies by k_d and k_s.
struct LightSums {
    glm::dvec3 diffuse{0.0};   // sum f_rad f_ang I_l (N.L)
    glm::dvec3 specular{0.0};  // sum f_rad f_ang I_l (V.R)^ns or (N.H)^ns
};

double radialAttenuation(const Light& light, double d);  // f_rad, the window included
double angularAttenuation(const Light& light, const glm::dvec3& lightToPoint);

// The visibility S of a light from P (N its normal, L the unit vector to the
// light, d its distance, < 0 for a directional light): whether a shadow ray
// reaches it. Asked only for a light that casts shadows and contributes.
using Visibility = std::function<bool(const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& L, double d)>;

// Why a light adds nothing at a point, in the order the model decides it.
enum class Unreached { No, OutOfRange, OutsideCone, Behind, InShadow };

// One light's part of the sum at a point, every factor kept (illum explain
// prints them). The sums take `radiance * nDotL` and `radiance * specularBase`.
struct LightTerm {
    Unreached unreached = Unreached::No;
    glm::dvec3 L{0.0};            // unit, towards the light
    double d = -1.0;              // distance to the light; < 0: directional
    double attenuationFactor = 1.0;  // 1 / (a0 + a1 d + a2 d^2)
    double rangeWindow = 1.0;        // clamp(1 - (d/r)^4, 0, 1)^2; 1 without a range
    double fRad = 1.0;               // their product
    double cosAlpha = 1.0;        // spot: V_obj . V_light
    double fAng = 1.0;
    double nDotL = 0.0;
    glm::dvec3 reflected{0.0};    // Phong's R, or Blinn's H
    double specularDot = 0.0;     // V.R or N.H
    double specularBase = 0.0;    // max(0, that)^ns
    glm::dvec3 radiance{0.0};     // f_rad f_ang I_l
};

// P the point, N its unit normal, V the unit vector to the eye; without
// `visible`, the light is visible (S = 1).
LightTerm lightTerm(const Light& light, const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& V, double ns,
                    SpecularTerm term, const Visibility& visible = {});

// The sums of lightTerm over the lights; `terms`, if given, gets each light's.
LightSums lightSums(const std::vector<Light>& lights, const glm::dvec3& P, const glm::dvec3& N,
                    const glm::dvec3& V, double ns, SpecularTerm term, const Visibility& visible = {},
                    std::vector<LightTerm>* terms = nullptr);

// I = I_e + k_a I_a + k_d sum(diffuse) + k_s sum(specular), with a pixel's
// coefficients (textures and glTF's materials give them per pixel:
// tests/reference_render.cpp).
glm::dvec3 intensity(const PhongCoefficients& c, const glm::dvec3& emission, const glm::dvec3& ambient,
                     const LightSums& sums);
// The same with a material's own k_a, k_d, k_s and I_e.
glm::dvec3 intensity(const Material& m, const glm::dvec3& ambient, const LightSums& sums);

}  // namespace illum::reference
