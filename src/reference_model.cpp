#include "reference_model.h"

#include <algorithm>
#include <cmath>

namespace illum::reference {

double radialAttenuation(const Light& light, double d) {
    glm::dvec3 a(light.attenuation);
    double f = 1.0 / (a[0] + a[1] * d + a[2] * d * d);
    if (light.range > 0.0f) {
        double window = std::clamp(1.0 - std::pow(d / light.range, 4.0), 0.0, 1.0);
        f *= window * window;
    }
    return f;
}

double angularAttenuation(const Light& light, const glm::dvec3& lightToPoint) {
    double cosAlpha = glm::dot(glm::normalize(lightToPoint), glm::dvec3(light.direction));
    double cosTheta = std::cos(glm::radians(double(light.cutoffDeg)));
    return cosAlpha < cosTheta ? 0.0 : std::pow(cosAlpha, double(light.exponent));
}

LightSums lightSums(const std::vector<Light>& lights, const glm::dvec3& P, const glm::dvec3& N,
                    const glm::dvec3& V, double ns, SpecularTerm term, const Visibility& visible) {
    LightSums sums;
    for (const Light& light : lights) {
        glm::dvec3 L;
        double f = 1.0, d = -1.0;
        if (light.type == LightType::Directional) {
            L = -glm::dvec3(light.direction);
        } else {
            glm::dvec3 toLight = glm::dvec3(light.position) - P;
            d = glm::length(toLight);
            L = toLight / d;
            f = radialAttenuation(light, d);
            if (light.type == LightType::Spot) f *= angularAttenuation(light, -toLight);
        }
        double NdotL = glm::dot(N, L);
        if (NdotL <= 0.0) continue;
        // S: cast only where the light contributes.
        if (light.shadows && f > 0.0 && visible && !visible(P, N, L, d)) continue;
        double specular;
        if (term == SpecularTerm::Phong) {
            glm::dvec3 R = 2.0 * NdotL * N - L;
            double VdotR = glm::dot(V, R);
            specular = VdotR > 0.0 ? std::pow(VdotR, ns) : 0.0;
        } else {
            glm::dvec3 H = glm::normalize(L + V);
            specular = std::pow(std::max(0.0, glm::dot(N, H)), ns);
        }
        glm::dvec3 I = f * glm::dvec3(light.intensity);
        sums.diffuse += I * NdotL;
        sums.specular += I * specular;
    }
    return sums;
}

glm::dvec3 intensity(const PhongCoefficients& c, const glm::dvec3& emission, const glm::dvec3& ambient,
                     const LightSums& sums) {
    return emission + c.ka * ambient + c.kd * sums.diffuse + c.ks * sums.specular;
}

glm::dvec3 intensity(const Material& m, const glm::dvec3& ambient, const LightSums& sums) {
    return intensity({glm::dvec3(m.ka), glm::dvec3(m.kd), glm::dvec3(m.ks), double(m.ns)}, glm::dvec3(m.emission),
                     ambient, sums);
}

}  // namespace illum::reference
