#include "reference_evaluation.h"

namespace illum::reference {

SpecularTerm specularTerm(Specular s) { return s == Specular::Phong ? SpecularTerm::Phong : SpecularTerm::Blinn; }

Evaluation evaluateModel(const Scene& scene, Specular specular, const PixelMaterial& material, Evaluation::At at,
                         const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& V, ShadowTracer& shadows,
                         bool keepTerms) {
    Evaluation e;
    e.at = at;
    e.P = P;
    e.N = N;
    e.V = V;
    e.sums = lightSums(scene.lights, P, N, V, material.c.ns, specularTerm(specular),
                       [&](const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& l, double d) {
                           return shadows.visible(p, n, l, d);
                       },
                       keepTerms ? &e.terms : nullptr);
    e.intensity = intensity(material.c, material.emission, glm::dvec3(scene.ambient), e.sums);
    return e;
}

}  // namespace illum::reference
