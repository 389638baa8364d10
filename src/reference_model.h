// The illumination model of shared/docs/illumination.md in C++, double
// precision: the reference the GPU results are tested against. Kept short so
// that it can be checked by eye against the formulas.
#pragma once

#include <glm/glm.hpp>

#include <vector>

#include "scene.h"

namespace illum::reference {

enum class SpecularTerm { Blinn, Phong };

// The two sums the model multiplies by k_d and k_s.
struct LightSums {
    glm::dvec3 diffuse{0.0};   // sum f_rad f_ang I_l (N.L)
    glm::dvec3 specular{0.0};  // sum f_rad f_ang I_l (V.R)^ns or (N.H)^ns
};

double radialAttenuation(const Light& light, double d);
double angularAttenuation(const Light& light, const glm::dvec3& lightToPoint);

// P the point, N its unit normal, V the unit vector to the eye.
LightSums lightSums(const std::vector<Light>& lights, const glm::dvec3& P, const glm::dvec3& N,
                    const glm::dvec3& V, double ns, SpecularTerm term);

// I = I_e + k_a I_a + k_d sum(diffuse) + k_s sum(specular). `surface` scales
// k_a and k_d (the base colour texture), `glow` scales I_e (the emission
// texture); each is 1 without a texture.
glm::dvec3 intensity(const Material& m, const glm::dvec3& ambient, const LightSums& sums,
                     const glm::dvec3& surface = glm::dvec3(1.0), const glm::dvec3& glow = glm::dvec3(1.0));

}  // namespace illum::reference
