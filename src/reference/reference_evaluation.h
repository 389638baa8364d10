// One evaluation of the model in double precision, at a point with its
// normal, view vector and material: the sum over the lights with their
// shadow rays. Each method makes its own (explainPixel), and Whitted's rays
// one at each hit (reference_rays.h).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "reference_model.h"
#include "reference_textures.h"
#include "render_settings.h"
#include "scene.h"
#include "shadow_tracer.h"

namespace illum::reference {

SpecularTerm specularTerm(Specular s);

// At the pixel (Phong, Whitted's hits), at a vertex (Gouraud), at the face's centroid (flat).
struct Evaluation {
    enum class At { Pixel, Vertex, Centroid } at = At::Pixel;
    uint32_t vertex = 0;  // At::Vertex: its index in Scene::vertices
    double weight = 1.0;  // At::Vertex: its barycentric weight at the pixel
    glm::dvec3 P{0.0}, N{0.0}, V{0.0};
    std::vector<LightTerm> terms;  // one per scene light, in order (kept only when explaining)
    LightSums sums;
    glm::dvec3 intensity{0.0};  // I_e + k_a I_a + k_d diffuse + k_s specular, with the pixel's material
};

// The model at P (normal N, V towards where the view comes from) with
// `material`, its shadow rays cast by `shadows`. `keepTerms`: keep each light's.
Evaluation evaluateModel(const Scene& scene, Specular specular, const PixelMaterial& material, Evaluation::At at,
                         const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& V, ShadowTracer& shadows,
                         bool keepTerms);

}  // namespace illum::reference
