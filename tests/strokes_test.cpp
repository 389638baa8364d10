// glTF's points and lines (docs/gltf.md, "Points and lines"): drawn unlit,
// a pixel wide, in every method and G-buffer layout, hidden by the
// surfaces in front of them, at the pixels the CPU reference says and in
// its colours.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <nlohmann/json.hpp>

#include "explain.h"
#include "gpu_test.h"
#include "material_mapping.h"
#include "reference_render.h"
#include "scene_builder.h"
#include "shared_types.h"
#include "test_scenes.h"

namespace illum::test {
namespace {

class StrokesTest : public GpuTest {};

// A wall facing the camera at z = -0.5; in front of it three points, a
// horizontal line from red to blue and a two-segment strip; behind it a
// line that it hides. The strokes' material is a glTF one, base colour
// plus emission.
Scene strokeScene() {
    Model model;
    model.parts.push_back(makePlane(2));
    model.parts[0].material = 1;
    // Off the pixels' edges, so that each falls inside one pixel.
    StrokePart points{StrokeKind::Points, {{-1.17f, 1.13f, 0.0f}, {0.03f, 1.13f, 0.0f}, {1.23f, 1.13f, 0.0f}}, {}, {0, 1, 2}, 0};
    StrokePart gradient{StrokeKind::Lines, {{-1.5f, -1.0f, 0.2f}, {1.5f, -1.0f, 0.2f}},
                        {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f, 1.0f}}, {0, 1}, 0};
    StrokePart strip{StrokeKind::Lines, {{-1.0f, 0.6f, 0.1f}, {0.0f, -0.4f, 0.1f}, {1.0f, 0.6f, 0.1f}}, {}, {0, 1, 1, 2}, 0};
    StrokePart hidden{StrokeKind::Lines, {{-1.0f, 0.0f, -1.0f}, {1.0f, 0.0f, -1.0f}}, {}, {0, 1}, 0};
    model.strokes = {points, gradient, strip, hidden};
    Material glow;
    glow.kind = MaterialKind::MetallicRoughness;
    glow.baseColor = {0.9f, 0.7f, 0.2f};
    glow.emission = {0.1f, 0.0f, 0.3f};
    model.materials = {glow, testMaterial({0.3f, 0.5f, 0.7f}, {0.5f, 0.5f, 0.5f}, 16.0f)};
    SceneBuilder builder;
    builder.addModel(model, glm::mat4(1.0f), std::nullopt);
    Scene scene;
    builder.finish(scene);
    // The plane lies in y = 0: stood up to face +z, and moved back.
    for (Vertex& v : scene.vertices) {
        if (v.material != 1) continue;
        v.position = glm::vec3(v.position.x * 2.0f, -v.position.z * 2.0f, -0.5f);
        v.normal = {0.0f, 0.0f, 1.0f};
    }
    scene.camera.eye = {0.0f, 0.0f, 5.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.lights = {directionalLight({0, 0, -1}, {1, 1, 1})};
    return scene;
}

// Every stroke of strokeScene is in front of the eye.
glm::dvec2 projected(const Scene& scene, const RenderSettings& settings, const glm::vec3& p) {
    return imagePosition(scene, settings, glm::dvec3(p)).value();
}

// Every method, both G-buffer layouts (and so Gouraud's rasterised colours):
// the strokes' pixels and colours as the reference has them, and none of
// the hidden line.
TEST_F(StrokesTest, PointsAndLinesMatchTheReferenceInEveryMethodAndLayout) {
    Scene scene = strokeScene();
    ASSERT_EQ(scene.points.size(), 3u);
    ASSERT_EQ(scene.lines.size(), 4u);
    const uint32_t hiddenLine = scene.lines.back();
    EXPECT_EQ(scene.vertices[scene.points[0]].colour, glm::vec4(strokeColour(scene.materials[0]), 1.0f));
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::Whitted})
        for (GBuffer layout : kGBufferLayouts) {
            if (shading == Shading::Whitted && layout == GBuffer::Attributes) continue;  // Whitted recovers its surfaces
            SCOPED_TRACE(std::string(shadingName(shading)) + ", " + gbufferName(layout));
            RenderSettings settings{96, 64, shading, Specular::Blinn};
            settings.gbuffer = layout;
            RenderResult result = render(scene, settings);
            Comparison c = compareWithReference(scene, settings, result);
            EXPECT_EQ(c.badIds, 0u) << c.describe();
            EXPECT_LE(c.maxError, 1e-4) << c.describe();
            // The gradient line alone spans more than half the width.
            EXPECT_GT(c.strokes, size_t(60));
            std::set<uint32_t> drawn;
            for (uint32_t id : result.triangleIds)
                if (id & (ILLUM_ID_POINT | ILLUM_ID_LINE)) drawn.insert(id);
            EXPECT_EQ(drawn.count(ILLUM_ID_LINE | hiddenLine), 0u) << "the wall hides the line behind it";
            for (uint32_t point : scene.points) {
                glm::dvec2 at = projected(scene, settings, scene.vertices[point].position);
                size_t i = size_t(at.y) * settings.width + size_t(at.x);
                EXPECT_EQ(result.triangleIds[i], ILLUM_ID_POINT | point) << "point at " << at.x << ", " << at.y;
            }
        }
}

// The gradient line, at its row, covers the columns between its ends (less
// a pixel at each), its colour running from red to blue as the reference's.
TEST_F(StrokesTest, ALineCoversItsPixelsInColoursBlendedAlongIt) {
    Scene scene = strokeScene();
    RenderSettings settings{96, 64, Shading::Phong, Specular::Blinn};
    RenderResult result = render(scene, settings);
    const uint32_t line = scene.lines[0];
    glm::dvec2 from = projected(scene, settings, scene.vertices[line].position);
    glm::dvec2 to = projected(scene, settings, scene.vertices[line + 1].position);
    ASSERT_NEAR(from.y, to.y, 1e-9);
    const size_t row = size_t(from.y);
    double previousBlue = -1.0;
    for (size_t x = size_t(from.x) + 1; x + 1 < size_t(to.x); ++x) {
        size_t i = row * settings.width + x;
        ASSERT_EQ(result.triangleIds[i], ILLUM_ID_LINE | line) << "column " << x;
        glm::dvec3 reference = referencePixel(scene, settings, uint32_t(x), uint32_t(row), result.triangleIds[i]);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(result.rgba[4 * i + k], reference[k], 1e-4) << "column " << x;
        EXPECT_GT(reference.b, previousBlue) << "column " << x;
        previousBlue = reference.b;
    }
    // At the ends, the ends' colours: red (0.9, 0.7, 0.2) x (1, 0, 0) plus the emission.
    glm::dvec3 first = referencePixel(scene, settings, uint32_t(from.x), uint32_t(row), ILLUM_ID_LINE | line);
    EXPECT_NEAR(first.r, 0.9 + 0.1, 0.02);
    EXPECT_NEAR(first.g, 0.0, 1e-6);
}

// explain names a point's or a line's pixel as what it is, unlit, with the
// colour the GPU drew: in its text and its JSON.
TEST_F(StrokesTest, ExplainNamesAPointOrALineAndItsColour) {
    Scene scene = strokeScene();
    RenderSettings settings{96, 64, Shading::Phong, Specular::Blinn};
    RenderResult result = render(scene, settings);
    const uint32_t line = scene.lines[0];
    glm::dvec2 middle = projected(scene, settings, (scene.vertices[line].position + scene.vertices[line + 1].position) * 0.5f);
    glm::dvec2 point = projected(scene, settings, scene.vertices[scene.points[1]].position);
    for (glm::dvec2 at : {middle, point}) {
        ExplainedPixel p;
        p.x = uint32_t(at.x);
        p.y = uint32_t(at.y);
        p.settings = settings;
        size_t i = size_t(p.y) * settings.width + p.x;
        p.model = reference::explainPixel(scene, reference::mipChains(scene), settings, false, p.x, p.y,
                                          result.triangleIds[i], true);
        p.gpu = glm::dvec3(result.rgba[4 * i], result.rgba[4 * i + 1], result.rgba[4 * i + 2]);
        const bool isLine = at == middle;
        std::string text = explanationText(scene, p);
        EXPECT_NE(text.find(isLine ? "\nline: vertices " + std::to_string(line) + " to " + std::to_string(line + 1)
                                   : "\npoint: vertex " + std::to_string(scene.points[1])),
                  std::string::npos)
            << text;
        EXPECT_NE(text.find("unlit"), std::string::npos) << text;
        nlohmann::json doc = explanationJson(scene, p);
        EXPECT_EQ(doc["stroke"]["kind"], isLine ? "line" : "point") << doc.dump();
        EXPECT_EQ(doc["background"], false);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(doc["total"]["linear"][k].get<double>(), result.rgba[4 * i + k], 1e-4) << doc.dump();
        if (isLine) {
            EXPECT_NEAR(doc["stroke"]["along"].get<double>(), 0.5, 0.02) << doc.dump();
        }
    }
    // explain --row's CSV names the line where the row crosses it.
    const uint32_t row = uint32_t(middle.y);
    std::vector<uint32_t> ids(result.triangleIds.begin() + ptrdiff_t(row * settings.width),
                              result.triangleIds.begin() + ptrdiff_t((row + 1) * settings.width));
    std::string csv = rowProfileCsv(rowProfile(scene, settings, {Shading::Phong}, row, ids));
    EXPECT_NE(csv.find(std::to_string(uint32_t(middle.x)) + "," + std::to_string(row) + ",line " + std::to_string(line) + ","),
              std::string::npos)
        << csv;
}

}  // namespace
}  // namespace illum::test
