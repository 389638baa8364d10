// Faces seen from behind and glTF's alpha modes (docs/gltf.md, "Sides" and
// "Alpha"): culling, the flipped normal of double-sided faces in every
// method, MASK's cutoff and BLEND's stochastic transparency, against the CPU
// reference and hand-worked values.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <set>
#include <vector>

#include "gpu_test.h"
#include "image_output.h"
#include "reference_render.h"
#include "test_scenes.h"

namespace illum::test {
namespace {

class FacesTest : public GpuTest {};

constexpr Shading kMethods[] = {Shading::Flat, Shading::Gouraud, Shading::Phong};

// The plane y = 0 (its front, counter-clockwise, faces +y) seen straight from
// above or below, lit by a directional light that travels up: only the
// underside faces it.
Scene planeSeenFrom(bool below, const Material& material) {
    Scene scene = sceneOf(modelOf(makePlane(2)), glm::mat4(1.0f), material);
    scene.camera.eye = {0.2f, below ? -3.5f : 3.5f, 0.3f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.up = {0.0f, 0.0f, -1.0f};
    scene.ambient = {0.1f, 0.2f, 0.3f};
    scene.background = {0.0f, 0.0f, 0.25f};
    scene.lights = {directionalLight({0.0f, 1.0f, 0.0f}, {0.8f, 0.6f, 0.4f})};
    return scene;
}

Material sided(bool doubleSided, glm::vec3 ks = glm::vec3(0.0f)) {
    Material m = testMaterial({0.5f, 0.6f, 0.7f}, ks, 16.0f, {0.4f, 0.3f, 0.2f});
    m.doubleSided = doubleSided;
    return m;
}

size_t coveredPixels(const RenderResult& r) {
    size_t n = 0;
    for (uint32_t id : r.triangleIds) n += id != 0;
    return n;
}

TEST_F(FacesTest, SingleSidedFacesSeenFromBehindAreCulled) {
    for (Shading shading : kMethods) {
        RenderSettings settings{64, 48, shading, Specular::Blinn};
        EXPECT_EQ(coveredPixels(render(planeSeenFrom(true, sided(false)), settings)), size_t(0));
        EXPECT_GT(coveredPixels(render(planeSeenFrom(false, sided(false)), settings)), size_t(900));  // the front is drawn
    }
}

// Seen from below, a double-sided plane's normal is (0, -1, 0), straight at
// the light: I = k_a I_a + k_d I_l in every method (k_s = 0), where the
// unflipped normal would give k_a I_a alone.
TEST_F(FacesTest, DoubleSidedFacesAreLitWithTheNormalFlippedTowardTheViewer) {
    Scene scene = planeSeenFrom(true, sided(true));
    glm::vec3 expected = scene.materials[0].ka * scene.ambient + scene.materials[0].kd * scene.lights[0].intensity;
    for (Shading shading : kMethods) {
        SCOPED_TRACE(nameOf(kShadingNames, shading));
        RenderSettings settings{64, 48, shading, Specular::Blinn};
        RenderResult result = render(scene, settings);
        ASSERT_GT(coveredPixels(result), size_t(900));
        for (size_t i = 0; i < result.triangleIds.size(); ++i) {
            if (result.triangleIds[i] == 0) continue;
            for (int k = 0; k < 3; ++k) ASSERT_NEAR(result.rgba[4 * i + k], expected[k], 1e-5) << "pixel " << i;
        }
        settings.view = View::Normals;
        result = render(scene, settings);
        for (size_t i = 0; i < result.triangleIds.size(); ++i) {
            if (result.triangleIds[i] == 0) continue;
            ASSERT_NEAR(result.rgba[4 * i + 1], 0.0, 1e-5) << "normal y is not -1";
        }
    }
}

// The same with a specular term and point lights, against the reference, in
// every method and term: Gouraud's flipped vertex sums included.
TEST_F(FacesTest, DoubleSidedBackFacesMatchTheReference) {
    for (bool below : {true, false}) {
        Scene scene = planeSeenFrom(below, sided(true, {0.6f, 0.6f, 0.6f}));
        scene.lights.push_back(pointLight({0.4f, below ? -1.0f : 1.0f, 0.2f}, {1.5f, 1.2f, 1.0f}, {1.0f, 0.0f, 0.5f}));
        for (Shading shading : kMethods)
            for (Specular specular : {Specular::Blinn, Specular::Phong})
            for (GBuffer gbuffer : kGBufferLayouts) {
                SCOPED_TRACE(std::string(below ? "below " : "above ") + nameOf(kShadingNames, shading) + " " +
                             nameOf(kSpecularNames, specular) + " " + gbufferName(gbuffer));
                RenderSettings settings{64, 48, shading, specular, View::Shaded, Culling::None, gbuffer};
                RenderResult result = render(scene, settings);
                Comparison c = compareWithReference(scene, settings, result);
                EXPECT_GT(c.covered, size_t(900));
                EXPECT_EQ(c.badIds, size_t(0)) << c.describe();
                EXPECT_LE(c.maxError, 2e-3) << c.describe();
            }
    }
}

// Single- and double-sided materials in one scene: the fragment shader culls
// (FACE_TESTS), not the pipeline. Two planes side by side, seen from below.
TEST_F(FacesTest, MixedSidesAreCulledPerMaterial) {
    SceneBuilder builder;
    builder.addModel(modelOf(makePlane(2)), glm::translate(glm::mat4(1.0f), glm::vec3(-1.1f, 0.0f, 0.0f)), sided(false));
    builder.addModel(modelOf(makePlane(2)), glm::translate(glm::mat4(1.0f), glm::vec3(1.1f, 0.0f, 0.0f)), sided(true));
    Scene scene = planeSeenFrom(true, sided(false));
    scene.vertices.clear();
    scene.indices.clear();
    scene.materials.clear();
    builder.finish(scene);
    scene.camera.eye = {0.0f, -5.0f, 0.3f};
    const uint32_t firstDoubleSided = uint32_t(scene.triangleCount() / 2);
    for (Shading shading : kMethods)
    for (GBuffer gbuffer : kGBufferLayouts) {
        SCOPED_TRACE(std::string(shadingName(shading)) + " " + gbufferName(gbuffer));
        RenderSettings settings{96, 48, shading, Specular::Blinn, View::Shaded, Culling::None, gbuffer};
        RenderResult result = render(scene, settings);
        size_t doubleSided = 0;
        for (uint32_t id : result.triangleIds) {
            ASSERT_TRUE(id == 0 || id - 1 >= firstDoubleSided) << "a single-sided face seen from behind was drawn";
            doubleSided += id != 0;
        }
        EXPECT_GT(doubleSided, size_t(400));
        Comparison c = compareWithReference(scene, settings, result);
        EXPECT_LE(c.maxError, 2e-3) << c.describe();
    }
}

// Closed built-in meshes wind counter-clockwise outward: culling their back
// faces leaves the picture exactly as drawing both sides does.
TEST_F(FacesTest, BuiltinMeshesFaceOutward) {
    for (const char* mesh : {"builtin:sphere", "builtin:cube", "builtin:torus"}) {
        SCOPED_TRACE(mesh);
        Scene single = sceneOf(builtinMesh(mesh), glm::mat4(1.0f), sided(false, glm::vec3(0.5f)));
        single.camera.eye = {1.5f, 2.0f, 3.0f};
        single.lights = {pointLight({2.0f, 3.0f, 2.0f}, glm::vec3(1.0f))};
        Scene both = single;
        both.materials[0].doubleSided = true;
        RenderSettings settings{64, 48, Shading::Phong, Specular::Blinn};
        RenderResult a = render(single, settings), b = render(both, settings);
        EXPECT_GT(coveredPixels(a), size_t(300));
        EXPECT_EQ(a.triangleIds, b.triangleIds);
        EXPECT_EQ(a.rgba, b.rgba);
    }
}

// A plane seen from above whose base colour texture's alpha rises from 0 at
// u = 0.25 to 1 at u = 0.75 (two texels, clamped, bilinear), times
// `vertexAlpha` at the vertices (COLOR_0) and the factor's alpha.
Scene alphaPlane(AlphaMode mode, float cutoff, float factor) {
    Model model = modelOf(makePlane(4));
    for (const glm::vec3& p : model.parts[0].positions)
        model.parts[0].colours.push_back(glm::vec4(1.0f, 1.0f, 1.0f, 0.6f + 0.4f * (p.z * 0.5f + 0.5f)));
    model.textures.push_back(Texture{2, 1, {0x00ffffffu, 0xffffffffu}});
    Material m = sided(false, glm::vec3(0.3f));
    m.baseColorTexture = {0, 0, glm::mat3x2(1.0f), Wrap::ClampToEdge, Wrap::ClampToEdge};
    m.alphaMode = mode;
    m.alphaCutoff = cutoff;
    m.alpha = factor;
    model.materials = {m};
    model.parts[0].material = 0;
    Scene scene = sceneOf(model);
    Scene lit = planeSeenFrom(false, m);
    scene.camera = lit.camera;
    scene.ambient = lit.ambient;
    scene.background = lit.background;
    scene.lights = {pointLight({0.3f, 1.0f, 0.2f}, glm::vec3(1.5f))};
    return scene;
}

// Every pixel the opaque plane covers is kept, or dropped, as the
// reference's alpha says (pixels within kAlphaSlack of the test are not
// judged: the G-buffer's derivatives and the reference's ray differentials
// pick nearly, not exactly, the same footprint). Returns {kept, dropped}.
std::pair<size_t, size_t> expectCoverageFollowsAlpha(const Scene& scene, const RenderSettings& settings,
                                                    const RenderResult& opaque, const RenderResult& result) {
    size_t kept = 0, dropped = 0;
    for (uint32_t y = 0; y < settings.height; ++y)
        for (uint32_t x = 0; x < settings.width; ++x) {
            size_t i = size_t(y) * settings.width + x;
            if (opaque.triangleIds[i] == 0) continue;
            double margin = alphaMargin(scene, settings, x, y, opaque.triangleIds[i] - 1);
            if (margin > Comparison::kAlphaSlack) {
                EXPECT_EQ(result.triangleIds[i], opaque.triangleIds[i]) << "dropped at (" << x << ", " << y << ")";
                ++kept;
            } else if (margin < -Comparison::kAlphaSlack) {
                EXPECT_EQ(result.triangleIds[i], 0u) << "kept at (" << x << ", " << y << ")";
                ++dropped;
            }
        }
    return {kept, dropped};
}

// `scene` (an alpha plane) against the same plane opaque: coverage as the
// reference's alpha says, at least `least` pixels kept and as many dropped,
// and the kept ones shaded as the reference.
void expectAlphaMatchesReference(const Scene& scene, const RenderSettings& settings, size_t least,
                                 RenderResult (*render)(const Scene&, const RenderSettings&)) {
    Scene opaque = scene;
    opaque.materials[0].alphaMode = AlphaMode::Opaque;
    RenderResult result = render(scene, settings);
    auto [kept, dropped] = expectCoverageFollowsAlpha(scene, settings, render(opaque, settings), result);
    EXPECT_GT(kept, least);
    EXPECT_GT(dropped, least);
    Comparison c = compareWithReference(scene, settings, result);
    EXPECT_EQ(c.badIds, size_t(0)) << c.describe();
    EXPECT_LE(c.maxError, 2e-3) << c.describe();
}

TEST_F(FacesTest, MaskKeepsThePixelsWhoseAlphaReachesTheCutoff) {
    for (float cutoff : {0.3f, 0.5f, 0.7f}) {
        SCOPED_TRACE(cutoff);
        Scene scene = alphaPlane(AlphaMode::Mask, cutoff, 0.95f);
        for (Shading shading : kMethods)
            for (GBuffer gbuffer : kGBufferLayouts)
                expectAlphaMatchesReference(
                    scene, RenderSettings{64, 48, shading, Specular::Blinn, View::Shaded, Culling::None, gbuffer}, 150,
                    &render);
    }
}

TEST_F(FacesTest, BlendKeepsEachPixelAgainstItsThreshold) {
    expectAlphaMatchesReference(alphaPlane(AlphaMode::Blend, 0.5f, 0.9f),
                                RenderSettings{64, 48, Shading::Phong, Specular::Blinn}, 300, &render);
}

// Stochastic transparency composites in expectation: a blended unlit plane
// (alpha a, colour F) over an opaque unlit one (colour B) averages a F +
// (1 - a) B, and supersampling (as --samples 16) brings each pixel near it.
TEST_F(FacesTest, BlendAveragesToAlphaCompositing) {
    auto unlit = [](glm::vec3 colour, AlphaMode mode, float alpha) {
        Material m;
        m.kind = MaterialKind::Unlit;
        m.baseColor = colour;
        m.alphaMode = mode;
        m.alpha = alpha;
        return m;
    };
    const glm::vec3 front(0.9f, 0.1f, 0.0f), back(0.0f, 0.6f, 0.3f);
    const float alpha = 0.3f;
    SceneBuilder builder;
    builder.addModel(modelOf(makePlane(1)), glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.5f, 0.0f)),
                     unlit(front, AlphaMode::Blend, alpha));
    builder.addModel(modelOf(makePlane(1)), glm::scale(glm::mat4(1.0f), glm::vec3(3.0f)),
                     unlit(back, AlphaMode::Opaque, 1.0f));
    Scene scene;
    builder.finish(scene);
    scene.camera.eye = {0.0f, 4.0f, 0.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.up = {0.0f, 0.0f, -1.0f};
    scene.camera.orthoHeight = 4.0f;
    const glm::dvec3 expected = double(alpha) * glm::dvec3(front) + (1.0 - alpha) * glm::dvec3(back);

    const uint32_t width = 32, height = 32, factor = 4;
    RenderSettings large{width * factor, height * factor, Shading::Phong, Specular::Blinn};
    RenderResult result = render(scene, large);
    std::vector<float> resolved = boxDownsample(result.rgba, large.width, large.height, factor);
    // The front plane spans x, z in [-1, 1]: the middle half of the image.
    glm::dvec3 mean(0.0);
    double worst = 0.0, worstSingle = 0.0;
    size_t n = 0;
    for (uint32_t y = height / 4 + 1; y < 3 * height / 4 - 1; ++y)
        for (uint32_t x = width / 4 + 1; x < 3 * width / 4 - 1; ++x, ++n) {
            glm::dvec3 pixel(resolved[4 * (y * width + x)], resolved[4 * (y * width + x) + 1],
                             resolved[4 * (y * width + x) + 2]);
            mean += pixel;
            worst = std::max(worst, std::abs(pixel.g - expected.g));
            size_t single = size_t(y * factor) * large.width + x * factor;
            worstSingle = std::max(worstSingle, std::abs(double(result.rgba[4 * single + 1]) - expected.g));
        }
    mean /= double(n);
    // 196 pixels of 16 samples: the mean's standard deviation is under 0.005 here.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(mean[k], expected[k], 0.02) << "channel " << k;
    // One pixel of 16 samples: sqrt(a (1 - a) / 16) (B - F) ~ 0.07 for green; 4 sigma.
    EXPECT_LT(worst, 0.3);
    EXPECT_GT(worstSingle, 0.1);  // a single sample is one surface or the other
}

}  // namespace
}  // namespace illum::test
