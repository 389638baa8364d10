#include "reference_render.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "camera.h"
#include "gpu_types.h"
#include "reference_pixel.h"

namespace illum::test {
namespace {

glm::dvec3 position(const Scene& scene, uint32_t index) { return glm::dvec3(scene.vertices[index].position); }

}  // namespace

glm::dvec3 rayBarycentrics(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y,
                           uint32_t triangle) {
    return reference::rayBarycentrics(scene, settings, x, y, triangle);
}

std::optional<glm::dvec2> imagePosition(const Scene& scene, const RenderSettings& settings, const glm::dvec3& p) {
    CameraRays camera = cameraRays(scene.camera, settings.width, settings.height);
    glm::dvec4 clip = camera.viewProjection * glm::dvec4(p, 1.0);
    if (clip.w <= 0.0) return std::nullopt;
    return glm::dvec2((clip.x / clip.w * 0.5 + 0.5) * settings.width, (clip.y / clip.w * 0.5 + 0.5) * settings.height);
}

double pixelInsideTriangle(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y,
                           uint32_t triangle) {
    glm::dvec2 screen[3];
    for (int k = 0; k < 3; ++k) {
        std::optional<glm::dvec2> at = imagePosition(scene, settings, position(scene, scene.indices[3 * size_t(triangle) + k]));
        if (!at) return 0.0;  // behind the eye: clipped, not checked here
        screen[k] = *at;
    }
    glm::dvec2 p(x + 0.5, y + 0.5);
    double area = (screen[1].x - screen[0].x) * (screen[2].y - screen[0].y) -
                  (screen[1].y - screen[0].y) * (screen[2].x - screen[0].x);
    double inside = INFINITY;
    for (int k = 0; k < 3; ++k) {
        glm::dvec2 a = screen[k], b = screen[(k + 1) % 3];
        double edge = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
        double length = glm::length(b - a);
        if (length > 0.0) inside = std::min(inside, (area < 0.0 ? -edge : edge) / length);
    }
    return inside;
}

// How far the pixel's centre is from the point or segment under a stroke's
// id, in pixels (0 where an end is behind the eye: clipped, not checked here).
double pixelOffStroke(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y, uint32_t id) {
    const uint32_t first = id & ILLUM_ID_VERTEX_MASK;
    glm::dvec2 screen[2];
    for (uint32_t k = 0; k < 2; ++k) {
        std::optional<glm::dvec2> at = imagePosition(scene, settings, position(scene, first + ((id & ILLUM_ID_LINE) ? k : 0)));
        if (!at) return 0.0;
        screen[k] = *at;
    }
    glm::dvec2 p(x + 0.5, y + 0.5), e = screen[1] - screen[0];
    double t = glm::dot(e, e) > 0.0 ? std::clamp(glm::dot(p - screen[0], e) / glm::dot(e, e), 0.0, 1.0) : 0.0;
    return glm::length(p - (screen[0] + t * e));
}

glm::dvec3 referencePixel(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y,
                          uint32_t triangleId) {
    return reference::explainPixel(scene, reference::mipChains(scene), settings, needsMaterialInputs(scene), x, y,
                                   triangleId, false)
        .value;
}

double alphaMargin(const Scene& scene, const RenderSettings& settings, uint32_t x, uint32_t y, uint32_t triangle) {
    return reference::alphaMargin(scene, reference::mipChains(scene), settings, x, y, triangle);
}

// The sanitize build checks the pixels of a checkerboard's one colour: the
// reference is C++ in double precision, several times slower under the
// sanitizers, and half the pixels run the same code paths, which is what
// the sanitizers look at. The plain builds check every pixel.
#ifdef ILLUM_SANITIZE
constexpr bool kSanitizedPixels = true;
#else
constexpr bool kSanitizedPixels = false;
#endif

Comparison compareWithReference(const Scene& scene, const RenderSettings& settings, const RenderResult& result) {
    reference::MipChains chains = reference::mipChains(scene);
    const bool materialInputs = needsMaterialInputs(scene);
    Comparison c;
    if (result.triangleIds.size() != size_t(result.width) * result.height) {
        c.maxError = std::numeric_limits<double>::infinity();  // fails every tolerance
        return c;
    }
    for (uint32_t y = 0; y < result.height; ++y)
        for (uint32_t x = 0; x < result.width; ++x) {
            size_t i = size_t(y) * result.width + x;
            uint32_t id = result.triangleIds[i];
            // Under the sanitizers, every other pixel (kSanitizedPixels).
            if (kSanitizedPixels && (x + y) % 2 == 1) {
                c.covered += id != 0;
                c.strokes += (id & (ILLUM_ID_POINT | ILLUM_ID_LINE)) != 0;
                continue;
            }
            if (id & (ILLUM_ID_POINT | ILLUM_ID_LINE)) {
                ++c.covered;
                ++c.strokes;
                // A point covers the pixel it falls in, a line those it passes within a pixel of.
                if (pixelOffStroke(scene, settings, x, y, id) > ((id & ILLUM_ID_POINT) ? 0.75 : 1.0)) ++c.badIds;
            } else if (id != 0) {
                ++c.covered;
                uint32_t triangle = id - 1;
                const Material& m = scene.materials[scene.vertices[scene.indices[3 * size_t(triangle)]].material];
                bool culled = !m.doubleSided && reference::seenFromBehind(scene, triangle);
                bool dropped = reference::alphaMargin(scene, chains, settings, x, y, triangle) < -Comparison::kAlphaSlack;
                if (pixelInsideTriangle(scene, settings, x, y, triangle) < -0.01 || culled || dropped) ++c.badIds;
            }
            reference::PixelExplanation pixel = reference::explainPixel(scene, chains, settings, materialInputs, x, y, id, false);
            const glm::dvec3& ref = pixel.value;
            glm::dvec3 gpu(result.rgba[4 * i], result.rgba[4 * i + 1], result.rgba[4 * i + 2]);
            auto errorOf = [&](int k) { return std::abs(gpu[k] - ref[k]) / std::max(1.0, std::abs(ref[k])); };
            if ((pixel.nearShadowEdge || pixel.nearRayEdge) &&
                !(std::max({errorOf(0), errorOf(1), errorOf(2)}) <= Comparison::kPixelOff)) {
                ++(pixel.nearShadowEdge ? c.shadowEdges : c.rayEdges);  // excused, and counted
                continue;
            }
            bool off = false;
            for (int k = 0; k < 3; ++k) {
                double error = errorOf(k);
                off |= !(error <= Comparison::kPixelOff);
                if (!(error <= c.maxError)) {  // also catches NaN
                    c.maxError = std::isnan(error) ? INFINITY : error;
                    c.worstX = x;
                    c.worstY = y;
                    c.worstGpu = gpu;
                    c.worstReference = ref;
                }
            }
            c.pixelsOff += off;
        }
    return c;
}

void expectRenderMatchesReference(Renderer& renderer, const Scene& scene, const RenderSettings& settings,
                                  size_t minCovered, double maxError) {
    RenderResult result = renderer.render(settings, Renderer::Readback::ColourAndTriangleIds);
    Comparison c = compareWithReference(scene, settings, result);
    EXPECT_GT(c.covered, minCovered);
    EXPECT_EQ(c.badIds, size_t(0)) << c.describe();
    EXPECT_LE(c.maxError, maxError) << c.describe();
    EXPECT_LE(double(c.shadowEdges + c.rayEdges), 0.005 * double(c.covered)) << c.describe();
}

std::string Comparison::describe() const {
    std::ostringstream out;
    out << "max error " << maxError << " at (" << worstX << ", " << worstY << "): gpu (" << worstGpu.x << ", "
        << worstGpu.y << ", " << worstGpu.z << ") reference (" << worstReference.x << ", " << worstReference.y
        << ", " << worstReference.z << "); " << covered << " pixels covered, " << badIds << " with a doubtful id, "
        << pixelsOff << " off by more than " << kPixelOff << ", " << shadowEdges
        << " with a shadow ray near an occluder's edge, " << rayEdges
        << " with a reflected or refracted ray near a triangle's edge";
    return out.str();
}

}  // namespace illum::test
