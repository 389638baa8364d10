// The CPU reference image: for each pixel, the triangle the GPU's visibility
// buffer names is intersected with the pixel's ray in double precision, and
// the model is evaluated as each shading method says (src/reference/reference_pixel.h).
// Comparing with it tests everything after rasterisation: reconstruction,
// interpolation, textures, the lights and the sums.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

#include "reference_pixel.h"
#include "renderer.h"
#include "scene.h"

namespace illum::test {

// Reference RGB of pixel (x, y), given the id the GPU's visibility buffer holds there.
glm::dvec3 referencePixel(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y,
                          uint32_t triangleId);

// Unclamped barycentrics of the pixel's ray on that triangle (double precision).
glm::dvec3 rayBarycentrics(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y,
                           uint32_t triangle);

// Where `p` falls on the image, in pixels from its top-left corner (pixel
// centres at +0.5), as the G-buffer pass projects it; nullopt behind the eye.
std::optional<glm::dvec2> imagePosition(const Scene& scene, const RenderSettings& settings, const glm::dvec3& p);

// How far inside the triangle's screen projection the pixel centre is, in
// pixels (negative: outside). The rasteriser only covers centres inside, up
// to its sub-pixel snapping (1/256 pixel here), so a right id gives > -0.01.
double pixelInsideTriangle(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y,
                           uint32_t triangle);

// By how much the alpha at pixel (x, y) on `triangle` passes its material's
// test (glTF's MASK: alpha - cutoff; BLEND: alpha - the pixel's threshold, as
// shaders/material.glsl); negative: the G-buffer pass drops the fragment;
// +infinity for an opaque material.
double alphaMargin(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y, uint32_t triangle);

struct Comparison {
    double maxError = 0.0;   // max over pixels and channels of |gpu - ref| / max(1, |ref|)
    uint32_t worstX = 0, worstY = 0;
    glm::dvec3 worstGpu{0.0}, worstReference{0.0};
    size_t covered = 0;      // pixels with a triangle, a point or a line
    size_t strokes = 0;      // of those, with a point or a line
    // Pixels whose id the G-buffer pass should not have given: more than 0.01
    // pixel outside their triangle, a single-sided triangle seen from behind,
    // or one whose alpha fails its test by more than kAlphaSlack; a point
    // more than 0.75 pixel from the pixel's centre, or a line more than 1.
    size_t badIds = 0;
    static constexpr double kAlphaSlack = reference::kAlphaMargin;
    size_t pixelsOff = 0;    // pixels with some channel's error over kPixelOff
    // Pixels that differ by more than kPixelOff and are excused (left out of
    // maxError): one of their shadow rays passes within kShadowEdge
    // (barycentric) of an occluder's edge, or within kAlphaSlack of its alpha
    // test, where float and double may decide differently.
    size_t shadowEdges = 0;
    static constexpr double kShadowEdge = reference::kEdgeMargin;
    // Likewise Whitted's pixels (and not shadowEdges) where a reflected or
    // refracted ray's hit is within kShadowEdge of its triangle's edge, or
    // another triangle is met as near within it: the silhouettes that
    // mirrors and glass show (reference::NearestHit::nearEdge).
    size_t rayEdges = 0;
    static constexpr double kPixelOff = 2e-3;
    std::string describe() const;
};

Comparison compareWithReference(const Scene& scene, const RenderSettings& settings, const RenderResult& result);

// Renders a frame of `settings` and expects it to match the reference within
// `maxError` (relative), with more than `minCovered` pixels covered, no
// doubtful id, and at most 0.5% of the covered pixels excused at an edge
// (Comparison::shadowEdges, rayEdges). `renderer` keeps its pipelines from
// one call to the next: compiling them is most of a test's time.
void expectRenderMatchesReference(Renderer& renderer, const Scene& scene, const RenderSettings& settings,
                                  size_t minCovered, double maxError);

}  // namespace illum::test
