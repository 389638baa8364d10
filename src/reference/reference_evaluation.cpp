#include "reference_evaluation.h"

namespace illum::reference {

SpecularTerm specularTerm(Specular s) { return s == Specular::Phong ? SpecularTerm::Phong : SpecularTerm::Blinn; }

glm::dvec3 ambientLight(const Scene& scene, const glm::dvec3& N) {
    return scene.environment ? environmentIrradiance(*scene.environment, N) : glm::dvec3(scene.ambient);
}

glm::dvec3 environmentOrBackground(const Scene& scene, const glm::dvec3& direction) {
    if (!scene.environment) return glm::dvec3(scene.background);
    return sampleEnvironment(*scene.environment, direction, kEnvironmentLevels - 1);
}

glm::dvec3 backgroundAlong(const Scene& scene, const glm::dvec3& direction) {
    if (!scene.environment || !scene.environmentBackground) return glm::dvec3(scene.background);
    return sampleEnvironment(*scene.environment, direction, backgroundLevel(scene.backgroundBlur));
}

Evaluation evaluateModel(const Scene& scene, Specular specular, const PixelMaterial& material, Evaluation::At at,
                         const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& V, ShadowTracer& shadows,
                         bool keepTerms) {
    Evaluation e;
    e.at = at;
    e.material = material;
    e.P = P;
    e.N = N;
    e.V = V;
    e.sums = lightSums(scene.lights, P, N, V, material.c.ns, specularTerm(specular),
                       [&](const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& l, double d) {
                           return shadows.visible(p, n, l, d);
                       },
                       keepTerms ? &e.terms : nullptr);
    e.ambientLight = ambientLight(scene, N);
    if (scene.environment) {
        e.R = 2.0 * glm::dot(N, V) * N - V;
        e.environmentSpecular =
            environmentSpecular(*scene.environment, e.R, material.c.ns, specular == Specular::Phong);
        e.sums.specular += e.environmentSpecular;
    }
    e.intensity = intensity(material.c, material.emission, e.ambientLight, e.sums);
    return e;
}

}  // namespace illum::reference
