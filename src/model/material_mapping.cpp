#include "material_mapping.h"

#include <algorithm>

namespace illum {

double shininessForRoughness(double roughness) {
    double alpha = roughness * roughness;
    return std::clamp(2.0 / std::max(alpha * alpha, 1e-8) - 2.0, 1.0, 2048.0);
}

PhongCoefficients metallicRoughnessCoefficients(const glm::dvec3& base, double metallic, double roughness,
                                                double occlusion, double transmission, double ior, bool environment) {
    PhongCoefficients c;
    glm::dvec3 f0 = glm::mix(glm::dvec3(kDielectricF0), base, metallic);
    c.kd = base * (1.0 - metallic);
    c.ns = shininessForRoughness(roughness);
    // (n_s + 2) / 8 keeps the lobe's energy as n_s narrows it: the model's
    // I k_s (N.H)^n_s then has glTF's peak, pi f_specular (N.L) at N.H = 1.
    c.ks = f0 * ((c.ns + 2.0) / 8.0);
    // A uniform ambient light is reflected as diffuse where the Fresnel term
    // lets light in, and as specular (F0) where it does not. An environment's
    // specular term reflects that F0 share itself, lobe and all.
    c.ka = (c.kd * (1.0 - f0) + (environment ? glm::dvec3(0.0) : f0)) * occlusion;
    // Whitted's mirror term: F0, the specular colour, where the surface is
    // smooth, fading as the lobe widens (docs/gltf.md, "Ray tracing").
    c.kr = f0 * ((1.0 - roughness) * (1.0 - roughness));
    c.kt = transmission * base;
    c.ior = ior;
    return c;
}

glm::vec3 strokeColour(const Material& m) {
    return (m.kind == MaterialKind::Coefficients ? m.kd : m.baseColor) + m.emission;
}

uint32_t secondaryRays(const Material& m) {
    auto nonZero = [](const glm::vec3& v) { return v != glm::vec3(0.0f); };
    switch (m.kind) {
        case MaterialKind::Coefficients: return uint32_t(nonZero(m.reflect)) + uint32_t(nonZero(m.transmit));
        case MaterialKind::MetallicRoughness:
            return uint32_t(m.roughness < 1.0f || m.metallicRoughnessTexture.index >= 0) +
                   uint32_t(m.transmission > 0.0f && nonZero(m.baseColor));
        case MaterialKind::Unlit: break;
    }
    return 0;
}

uint32_t secondaryRays(const std::vector<Material>& materials) {
    uint32_t most = 0;
    for (const Material& m : materials) most = std::max(most, secondaryRays(m));
    return most;
}

}  // namespace illum
