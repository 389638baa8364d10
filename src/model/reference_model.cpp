#include "reference_model.h"

#include <algorithm>
#include <cmath>

namespace illum::reference {

namespace {

double attenuationFactor(const Light& light, double d) {
    glm::dvec3 a(light.attenuation);
    return 1.0 / (a[0] + a[1] * d + a[2] * d * d);
}

double rangeWindow(const Light& light, double d) {
    if (!(light.range > 0.0f)) return 1.0;
    double window = std::clamp(1.0 - std::pow(d / light.range, 4.0), 0.0, 1.0);
    return window * window;
}

double cosAlpha(const Light& light, const glm::dvec3& lightToPoint) {
    return glm::dot(glm::normalize(lightToPoint), glm::dvec3(light.direction));
}

}  // namespace

double radialAttenuation(const Light& light, double d) { return attenuationFactor(light, d) * rangeWindow(light, d); }

double angularAttenuation(const Light& light, const glm::dvec3& lightToPoint) {
    double c = cosAlpha(light, lightToPoint);
    return c < std::cos(glm::radians(double(light.cutoffDeg))) ? 0.0 : std::pow(c, double(light.exponent));
}

LightTerm lightTerm(const Light& light, const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& V, double ns,
                    SpecularTerm term, const Visibility& visible) {
    LightTerm t;
    if (light.type == LightType::Directional) {
        t.L = -glm::dvec3(light.direction);
    } else {
        glm::dvec3 toLight = glm::dvec3(light.position) - P;
        t.d = glm::length(toLight);
        t.L = toLight / t.d;
        t.attenuationFactor = attenuationFactor(light, t.d);
        t.rangeWindow = rangeWindow(light, t.d);
        t.fRad = t.attenuationFactor * t.rangeWindow;
        if (light.type == LightType::Spot) {
            t.cosAlpha = cosAlpha(light, -toLight);
            t.fAng = angularAttenuation(light, -toLight);
        }
    }
    t.nDotL = glm::dot(N, t.L);
    if (t.fRad == 0.0) t.unreached = Unreached::OutOfRange;
    else if (t.fAng == 0.0) t.unreached = Unreached::OutsideCone;
    else if (t.nDotL <= 0.0) t.unreached = Unreached::Behind;
    // S: cast only where the light contributes.
    else if (light.shadows && visible && !visible(P, N, t.L, t.d)) t.unreached = Unreached::InShadow;
    if (t.unreached != Unreached::No) return t;
    if (term == SpecularTerm::Phong) {
        t.reflected = 2.0 * t.nDotL * N - t.L;
        t.specularDot = glm::dot(V, t.reflected);
    } else {
        t.reflected = glm::normalize(t.L + V);
        t.specularDot = glm::dot(N, t.reflected);
    }
    t.specularBase = t.specularDot > 0.0 ? std::pow(t.specularDot, ns) : 0.0;
    t.radiance = t.fRad * t.fAng * glm::dvec3(light.intensity);
    return t;
}

LightSums lightSums(const std::vector<Light>& lights, const glm::dvec3& P, const glm::dvec3& N,
                    const glm::dvec3& V, double ns, SpecularTerm term, const Visibility& visible,
                    std::vector<LightTerm>* terms) {
    LightSums sums;
    for (const Light& light : lights) {
        LightTerm t = lightTerm(light, P, N, V, ns, term, visible);
        sums.diffuse += t.radiance * t.nDotL;
        sums.specular += t.radiance * t.specularBase;
        if (terms) terms->push_back(t);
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
