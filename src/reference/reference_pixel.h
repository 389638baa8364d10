// The model at one pixel, in double precision, as each shading method
// evaluates it: the triangle the GPU's visibility buffer names is
// intersected with the pixel's ray, its surface and material recovered, the
// lights summed where the method sums them (pixel, vertices, centroid), with
// shadow rays cast over every triangle. The tests compare whole images with
// it; `illum explain` prints every step of it (explain.h).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

#include "reference_model.h"
#include "reference_textures.h"
#include "render_settings.h"
#include "scene.h"
#include "reference_rays.h"
#include "shadow_tracer.h"

namespace illum::reference {

// Unclamped barycentrics of the pixel's ray (through its centre) on the triangle.
glm::dvec3 rayBarycentrics(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y,
                           uint32_t triangle);

// As shaders/surface.glsl's seenFromBehind: the camera is on the side of
// the triangle's plane that its counter-clockwise normal points away from.
bool seenFromBehind(const Scene& scene, uint32_t triangle);

// By how much the alpha at pixel (x, y) on `triangle` passes its material's
// test (glTF's MASK: alpha - cutoff; BLEND: alpha - the pixel's threshold,
// as shaders/material.glsl); negative: the G-buffer pass drops the
// fragment; +infinity for an opaque material.
double alphaMargin(const Scene& scene, const MipChains& chains, const RenderSettings& settings, uint32_t x,
                   uint32_t y, uint32_t triangle);

// Everything the pixel's value is made of.
struct PixelExplanation {
    bool background = true;  // no triangle: the value is the scene's background (reference_evaluation.h, backgroundAlong)
    // A point or a line (Scene::points, Scene::lines), unlit: `value` is its
    // colour (strokeColour), `vertices` its vertex, or a segment's two, and
    // `barycentrics`' x how far along the segment the pixel is; nothing else is set.
    std::optional<StrokeKind> stroke;
    uint32_t triangle = 0;
    uint32_t vertices[3] = {0, 0, 0};
    glm::dvec3 barycentrics{0.0};  // of the pixel centre's ray, clamped to the triangle
    bool flipped = false;          // a double-sided face seen from behind: every normal flipped toward the viewer
    uint32_t material = 0;         // into Scene::materials
    PixelMaterial coefficients;    // k_a, k_d, k_s, n_s, I_e at the pixel (textures, vertex colours applied)
    std::vector<TextureValue> textures;
    glm::dvec3 P{0.0};             // on the triangle, under the pixel centre
    glm::dvec3 vertexNormals[3];   // after the flip
    glm::dvec3 N{0.0};             // interpolated and renormalised (Phong: after the normal map)
    glm::dvec3 faceNormal{0.0};    // flat's normal
    glm::dvec3 V{0.0};             // from P to the eye
    std::vector<Evaluation> evaluations;  // Phong 1 (pixel), Gouraud 3 (vertices), flat 1 (centroid)
    LightSums sums;                // as the method combines them (Gouraud: interpolated)
    glm::dvec3 ambientLight{0.0};  // I_a, or with an environment E(N) where the method evaluates it (Gouraud: interpolated)
    glm::dvec3 ambient{0.0};       // k_a times that
    glm::dvec3 value{0.0};         // what the view shows; with View::Shaded the model's sum I
    bool nearShadowEdge = false;   // a shadow ray passed within the margins (shadow_tracer.h)
    // Whitted: the ray tree, the pixel's own ray first, each ray after the
    // one whose hit cast it (depth first); its shares sum to `value`.
    std::vector<TracedRay> rays;
    bool nearRayEdge = false;      // a secondary ray's hit within the margins (NearestHit::nearEdge)
};

// The pixel (x, y) of a width x height render (settings) whose visibility
// buffer holds `triangleId` there (0: background, a point's or a line's id
// (ILLUM_ID_POINT, ILLUM_ID_LINE), else triangle + 1).
// `materialInputs`: needsMaterialInputs(scene), which picks the layout the
// GPU rasterised (layoutOf); the caller finds it once, since it reads every
// vertex. `keepTerms`: keep each light's terms (Evaluation::terms) and the
// texture values; without, only the sums.
PixelExplanation explainPixel(const Scene& scene, const MipChains& chains, const RenderSettings& settings,
                              bool materialInputs, uint32_t x, uint32_t y, uint32_t triangleId, bool keepTerms);

}  // namespace illum::reference
