// One evaluation of the model in double precision, at a point with its
// normal, view vector and material: the sum over the lights with their
// shadow rays. Each method makes its own (explainPixel), and Whitted's rays
// one at each hit (reference_rays.h).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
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
    LightSums sums;  // with an environment, its specular sum is in sums.specular too
    // With an environment (Scene::environment): E(N), which stands for I_a;
    // the mirror direction R of V about N; and the environment's specular
    // sum around it (environment.h, environmentSpecular). Else I_a and 0.
    glm::dvec3 ambientLight{0.0};
    glm::dvec3 R{0.0};
    glm::dvec3 environmentSpecular{0.0};
    glm::dvec3 intensity{0.0};  // I_e + k_a I_a + k_d diffuse + k_s specular, with `material`
    // The material there: the pixel's, but at flat's and Gouraud's points
    // n_s and k_s from the roughness texture at the point (pointMaterial),
    // whose (n_s + 2) / 8 is `specularScale` and whose read is `texel`.
    PixelMaterial material;
    double specularScale = 1.0;
    std::optional<TextureValue> texel;
};

// The ambient light at normal N: the environment's E(N), or the scene's I_a.
glm::dvec3 ambientLight(const Scene& scene, const glm::dvec3& N);

// What a ray that meets nothing finds: the environment's L(d), else the
// background colour (Whitted's secondary rays).
glm::dvec3 environmentOrBackground(const Scene& scene, const glm::dvec3& direction);

// What a pixel whose ray (unit direction) meets nothing shows: the
// environment at the background's blur, or the background colour
// (Scene::environmentBackground, backgroundBlur).
glm::dvec3 backgroundAlong(const Scene& scene, const glm::dvec3& direction);

// The model at P (normal N, V towards where the view comes from) with
// `material`, its shadow rays cast by `shadows`. `keepTerms`: keep each light's.
Evaluation evaluateModel(const Scene& scene, Specular specular, const PixelMaterial& material, Evaluation::At at,
                         const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& V, ShadowTracer& shadows,
                         bool keepTerms);

}  // namespace illum::reference
