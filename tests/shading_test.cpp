// The GPU passes against the CPU reference of the model, pixel by pixel, for
// every shading method, specular term and light type, and the facts that tell
// the methods apart.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <map>
#include <string>

#include "camera.h"
#include "errors.h"
#include "gpu_test.h"
#include "gpu_types.h"
#include "reference_render.h"
#include "builtin_scenes.h"
#include "test_scenes.h"

namespace illum::test {
namespace {

// Relative to max(1, |reference|) per channel. The GPU works in float; the
// worst seen on lavapipe is about 2e-5 (sharp highlights, ns = 24).
constexpr double kTolerance = 1e-3;

struct LightCase {
    const char* name;
    std::vector<Light> lights;
    bool orthographic = false;
};

std::vector<LightCase> lightCases() {
    return {
        {"point_unattenuated", {pointLight({2.0f, 3.0f, 2.0f}, {0.9f, 0.8f, 0.7f})}},
        {"point_radial", {pointLight({-1.5f, 2.5f, 1.5f}, {3.0f, 3.0f, 3.0f}, {0.5f, 0.3f, 0.2f})}},
        {"point_range_window", {pointLight({0.5f, 1.5f, 1.5f}, {2.0f, 1.5f, 1.0f}, {1.0f, 0.0f, 0.1f}, 2.5f)}},
        {"spot_exponent", {spotLight({0.0f, 4.0f, 1.0f}, {0.0f, -1.0f, -0.2f}, 30.0f, 8.0f, {1.5f, 1.4f, 1.2f},
                                     {1.0f, 0.05f, 0.0f})}},
        {"spot_hard_edge_range", {spotLight({1.0f, 3.0f, 2.0f}, {-0.3f, -1.0f, -0.6f}, 20.0f, 0.0f,
                                            {1.0f, 1.0f, 1.0f}, {1.0f, 0.0f, 0.0f}, 5.0f)}},
        {"directional", {directionalLight({-1.0f, -1.0f, -0.5f}, {0.8f, 0.8f, 0.9f})}},
        {"three_types_orthographic",
         {pointLight({2.0f, 3.0f, 2.0f}, {0.6f, 0.5f, 0.4f}, {1.0f, 0.0f, 0.05f}),
          spotLight({0.0f, 4.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 30.0f, 8.0f, {1.0f, 0.9f, 0.8f}),
          directionalLight({-1.0f, -1.0f, -1.0f}, {0.3f, 0.3f, 0.3f})},
         true},
        {"no_lights_ambient_emission_only", {}},
    };
}

struct ModelCase {
    size_t light;
    Shading shading;
    Specular specular;
    GBuffer gbuffer;
};

void PrintTo(const ModelCase& c, std::ostream* out) {
    *out << lightCases()[c.light].name << ", " << shadingName(c.shading) << ", " << specularName(c.specular) << ", "
         << gbufferName(c.gbuffer);
}

std::string caseName(const testing::TestParamInfo<ModelCase>& info) {
    return std::string(lightCases()[info.param.light].name) + "_" + shadingName(info.param.shading) + "_" +
           specularName(info.param.specular) + "_" + gbufferName(info.param.gbuffer);
}

std::vector<ModelCase> allModelCases() {
    std::vector<ModelCase> cases;
    for (size_t l = 0; l < lightCases().size(); ++l)
        for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong})
            for (Specular t : {Specular::Blinn, Specular::Phong})
                for (GBuffer g : kGBufferLayouts) cases.push_back({l, s, t, g});
    return cases;
}

class ModelTest : public GpuTest, public testing::WithParamInterface<ModelCase> {};

TEST_P(ModelTest, MatchesReferencePixelByPixel) {
    const LightCase lc = lightCases()[GetParam().light];
    Scene scene = sphereOnFloor(lc.lights, lc.orthographic);
    RenderSettings settings{72, 48, GetParam().shading, GetParam().specular};
    settings.gbuffer = GetParam().gbuffer;
    RenderResult result = render(scene, settings);
    Comparison c = compareWithReference(scene, settings, result);
    EXPECT_GT(c.covered, size_t(1000));
    EXPECT_EQ(c.badIds, size_t(0)) << c.describe();
    EXPECT_LE(c.maxError, kTolerance) << c.describe();
}

INSTANTIATE_TEST_SUITE_P(AllLightsMethodsAndTerms, ModelTest, testing::ValuesIn(allModelCases()), caseName);

class ShadingTest : public GpuTest {};

// The reference comparison above would pass a shader that ignores the lights
// if the reference did too; these pin the model's facts to hand-worked values.
TEST_F(ShadingTest, BackFacingLightGivesAmbientAndEmissionOnly) {
    // Light from straight below the floor: N.L < 0 everywhere on its top side.
    Scene scene = sphereOnFloor({directionalLight({0.0f, 1.0f, 0.0f}, {5.0f, 5.0f, 5.0f})});
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        RenderSettings settings{48, 32, shading, Specular::Phong};
        RenderResult result = render(scene, settings);
        const Material& floor = scene.materials[1];
        glm::vec3 expected = floor.emission + floor.ka * scene.ambient;
        // Bottom-centre pixel: the floor.
        size_t i = size_t(31) * 48 + 24;
        ASSERT_NE(result.triangleIds[i], 0u);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(result.rgba[4 * i + k], expected[k], 1e-6) << shadingName(shading);
    }
}

TEST_F(ShadingTest, HandWorkedDiffuseAndSpecular) {
    // Orthographic view straight down onto the floor; a directional light at
    // 60 degrees from the normal: N.L = 0.5; k_s = 0.
    SceneBuilder builder;
    builder.addModel(modelOf(makePlane(1)), glm::mat4(1.0f),
                     testMaterial({0.8f, 0.4f, 0.2f}, {0.0f, 0.0f, 0.0f}, 10.0f, {0.5f, 0.5f, 0.5f}, {0.1f, 0.0f, 0.0f}));
    Scene scene;
    builder.finish(scene);
    scene.camera.eye = {0.0f, 5.0f, 0.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.up = {0.0f, 0.0f, -1.0f};
    scene.camera.orthoHeight = 1.0f;
    scene.ambient = {0.2f, 0.2f, 0.2f};
    float s = std::sin(glm::radians(60.0f)), c = std::cos(glm::radians(60.0f));
    scene.lights = {directionalLight({s, -c, 0.0f}, {1.0f, 1.0f, 1.0f})};
    RenderResult result = render(scene, {8, 8, Shading::Phong, Specular::Blinn});
    // I = Ie + ka Ia + kd (N.L) = (0.1 + 0.1 + 0.4, 0.1 + 0.2, 0.1 + 0.1)
    size_t i = 4 * (4 * 8 + 4);
    EXPECT_NEAR(result.rgba[i + 0], 0.6, 1e-5);
    EXPECT_NEAR(result.rgba[i + 1], 0.3, 1e-5);
    EXPECT_NEAR(result.rgba[i + 2], 0.2, 1e-5);
}

TEST_F(ShadingTest, FlatGivesExactlyOneColourPerTriangle) {
    Scene scene = sphereOnFloor({pointLight({2.0f, 3.0f, 2.0f}, {1.0f, 1.0f, 1.0f}),
                                 spotLight({0.0f, 4.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 40.0f, 4.0f, {1.0f, 1.0f, 1.0f})});
    RenderResult result = render(scene, {96, 64, Shading::Flat, Specular::Blinn});
    std::map<uint32_t, glm::vec3> colours;
    size_t checked = 0;
    for (size_t i = 0; i < result.triangleIds.size(); ++i) {
        uint32_t id = result.triangleIds[i];
        if (id == 0) continue;
        glm::vec3 c(result.rgba[4 * i], result.rgba[4 * i + 1], result.rgba[4 * i + 2]);
        auto [it, inserted] = colours.emplace(id, c);
        if (!inserted) {
            EXPECT_EQ(it->second, c) << "triangle " << id - 1 << " has two colours";
            ++checked;
        }
    }
    EXPECT_GT(colours.size(), size_t(50));
    EXPECT_GT(checked, size_t(1000));
}

TEST_F(ShadingTest, GouraudLosesTheSpotHighlightBetweenFloorVerticesPhongShowsIt) {
    Scene scene = builtinScene("builtin:default");
    RenderSettings settings{160, 90, Shading::Gouraud, Specular::Blinn};
    // Where the spot's axis meets the floor (y = 0), projected to a pixel.
    const Light& spot = scene.lights.front();
    ASSERT_EQ(spot.type, LightType::Spot);
    glm::vec3 aim = spot.position + spot.direction * (-spot.position.y / spot.direction.y);
    glm::dvec4 clip = cameraRays(scene.camera, settings.width, settings.height).viewProjection * glm::dvec4(aim, 1.0);
    uint32_t px = uint32_t((clip.x / clip.w * 0.5 + 0.5) * settings.width);
    uint32_t py = uint32_t((clip.y / clip.w * 0.5 + 0.5) * settings.height);
    size_t i = size_t(py) * settings.width + px;

    RenderResult gouraud = render(scene, settings);
    settings.shading = Shading::Phong;
    RenderResult phong = render(scene, settings);
    ASSERT_EQ(gouraud.triangleIds[i], phong.triangleIds[i]);
    double g = gouraud.rgba[4 * i + 1], p = phong.rgba[4 * i + 1];
    // No floor vertex is inside the 25-degree cone: Gouraud has no spot at all there.
    EXPECT_GT(p, g + 0.4) << "phong " << p << " gouraud " << g;
    Comparison cg = compareWithReference(scene, {160, 90, Shading::Gouraud, Specular::Blinn}, gouraud);
    EXPECT_LE(cg.maxError, kTolerance) << cg.describe();
}

// shared/docs/illumination.md's worked example: V1 = (2, 6) I = 0.9,
// V2 = (0, 1) I = 0.1, V3 = (5, 0) I = 0.5; at P = (2, 3) the scanline
// interpolation gives 49/90.
TEST_F(ShadingTest, GouraudReproducesTheWorkedExampleInScreenSpace) {
    const float intensities[3] = {0.9f, 0.1f, 0.5f};
    MeshPart triangle;
    triangle.positions = {{2.0f, 6.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {5.0f, 0.0f, 0.0f}};
    // A light along -z and k_d = 1: tilting each normal so that N.L = I makes
    // the model's vertex intensity exactly I.
    for (float intensity : intensities)
        triangle.normals.emplace_back(std::sqrt(1.0f - intensity * intensity), 0.0f, intensity);
    triangle.indices = {0, 1, 2};
    Scene scene = sceneOf(modelOf(triangle), glm::mat4(1.0f), testMaterial({1, 1, 1}, {0, 0, 0}, 1.0f, {0, 0, 0}));
    scene.ambient = glm::vec3(0.0f);
    scene.lights = {directionalLight({0.0f, 0.0f, -1.0f}, {1.0f, 1.0f, 1.0f})};
    // 16 x 16 pixels of 0.5 units over [-0.25, 7.75]^2: pixel centres at
    // multiples of 0.5, so that (2, 3) is the centre of column 4, row 9.
    scene.camera.eye = {3.75f, 3.75f, 5.0f};
    scene.camera.target = {3.75f, 3.75f, 0.0f};
    scene.camera.orthoHeight = 8.0f;
    RenderResult result = render(scene, {16, 16, Shading::Gouraud, Specular::Blinn});
    size_t p = 9 * 16 + 4;
    ASSERT_NE(result.triangleIds[p], 0u);
    EXPECT_NEAR(result.rgba[4 * p], 49.0 / 90.0, 1e-3);

    // And at every covered pixel, the screen-space scanline formula.
    size_t covered = 0;
    for (int row = 0; row < 16; ++row)
        for (int col = 0; col < 16; ++col) {
            size_t i = size_t(row) * 16 + col;
            if (!result.triangleIds[i]) continue;
            ++covered;
            double x = 0.5 * col, y = 7.5 - 0.5 * row;
            // Barycentrics in screen space (the notes' two linear interpolations).
            double det = (1 - 0) * (2 - 5) - (6 - 0) * (0 - 5);  // (y2-y3)(x1-x3) + (x3-x2)(y1-y3)
            double b1 = ((1 - 0) * (x - 5) + (5 - 0) * (y - 0)) / det;
            double b2 = ((0 - 6) * (x - 5) + (2 - 5) * (y - 0)) / det;
            double expected = b1 * 0.9 + b2 * 0.1 + (1 - b1 - b2) * 0.5;
            EXPECT_NEAR(result.rgba[4 * i], expected, 1e-3) << "pixel " << col << ", " << row;
        }
    EXPECT_GT(covered, size_t(40));
}

TEST_F(ShadingTest, TexturesScaleKdAndEmissionPerPixelInEveryMethod) {
    Texture checker;
    checker.width = 4;
    checker.height = 4;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            checker.texels.push_back(((x + y) % 2) ? 0xff2040e0u : 0xffe0c040u);  // RGBA8, R in the low byte
    Model model = modelOf(makePlane(2));
    model.textures.push_back(checker);
    Material m = testMaterial({0.9f, 0.9f, 0.9f}, {0.3f, 0.3f, 0.3f}, 16.0f, {0.4f, 0.4f, 0.4f});
    m.baseColorTexture.index = 0;
    m.emission = {0.2f, 0.1f, 0.3f};
    m.emissionTexture.index = 1;
    model.textures.push_back(Texture{2, 1, {0xff0000ffu, 0xff00ff00u}});  // red, green
    model.materials.push_back(m);
    model.parts[0].material = 0;
    Scene scene = sceneOf(model, glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)));
    scene.camera.eye = {0.0f, 3.0f, 3.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.lights = {pointLight({1.0f, 2.0f, 1.0f}, {1.0f, 1.0f, 1.0f}), directionalLight({0, -1, 0}, {0.3f, 0.3f, 0.3f})};
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        RenderSettings settings{64, 48, shading, Specular::Blinn};
        RenderResult result = render(scene, settings);
        Comparison c = compareWithReference(scene, settings, result);
        EXPECT_GT(c.covered, size_t(1000));
        EXPECT_LE(c.maxError, kTolerance) << shadingName(shading) << ": " << c.describe();
    }
}

TEST_F(ShadingTest, DebugViewsShowOnePartOfTheModel) {
    Scene scene = sphereOnFloor({pointLight({2.0f, 3.0f, 2.0f}, {1.0f, 0.9f, 0.8f}, {1.0f, 0.0f, 0.05f}),
                                 spotLight({0.0f, 4.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 30.0f, 8.0f, {1.0f, 1.0f, 1.0f})});
    for (View view : {View::Normals, View::Positions, View::Ambient, View::Diffuse, View::Specular})
        for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong})
            for (GBuffer gbuffer : kGBufferLayouts) {
                RenderSettings settings{48, 32, shading, Specular::Blinn, view, Culling::None, gbuffer};
                RenderResult result = render(scene, settings);
                Comparison c = compareWithReference(scene, settings, result);
                EXPECT_LE(c.maxError, kTolerance)
                    << viewName(view) << " " << shadingName(shading) << " " << gbufferName(gbuffer) << ": " << c.describe();
            }
}

TEST_F(ShadingTest, LightsMaterialsAndCameraChangeBetweenFrames) {
    Scene scene = sphereOnFloor({pointLight({2.0f, 3.0f, 2.0f}, {1.0f, 1.0f, 1.0f})});
    Renderer renderer(*context_, scene);
    RenderSettings settings{40, 30, Shading::Phong, Specular::Blinn};
    renderer.render(settings);
    // Change everything a window may change, then compare with a renderer made afresh.
    scene.lights.push_back(spotLight({0.0f, 4.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 30.0f, 8.0f, {1.0f, 0.5f, 0.5f}));
    scene.lights.push_back(directionalLight({-1.0f, -1.0f, 0.0f}, {0.3f, 0.3f, 0.3f}));
    scene.materials[0].kd = {0.1f, 0.9f, 0.1f};
    scene.camera.eye = {-2.0f, 3.0f, 4.0f};
    scene.ambient = {0.3f, 0.0f, 0.0f};
    renderer.setLights(scene.lights);
    renderer.setMaterials(scene.materials);
    renderer.setCamera(scene.camera);
    renderer.setAmbient(scene.ambient);
    RenderResult changed = renderer.render(settings, Renderer::Readback::ColourAndTriangleIds);
    Comparison c = compareWithReference(scene, settings, changed);
    EXPECT_LE(c.maxError, kTolerance) << c.describe();
    EXPECT_EQ(changed.rgba, render(scene, settings).rgba);
}

TEST_F(ShadingTest, PickingReadsTheLastFramesVisibilityBuffer) {
    Scene scene = builtinScene("builtin:default");
    Renderer renderer(*context_, scene);
    RenderSettings settings{64, 36, Shading::Phong, Specular::Blinn};
    RenderResult result = renderer.render(settings, Renderer::Readback::ColourAndTriangleIds);
    EXPECT_TRUE(renderer.render(settings).triangleIds.empty()) << "the ids are read back only when asked for";
    size_t objects = 0;
    for (uint32_t y = 0; y < 36; y += 5)
        for (uint32_t x = 0; x < 64; x += 7) {
            uint32_t id = renderer.triangleAt(x, y);
            EXPECT_EQ(id, result.triangleIds[size_t(y) * 64 + x]) << x << ", " << y;
            objects += id != 0;
        }
    EXPECT_GT(objects, 10u);
    EXPECT_EQ(renderer.triangleAt(64, 0), 0u);  // outside: background
}

// The largest difference of any channel of any pixel between two renders of one size.
double largestDifference(const RenderResult& a, const RenderResult& b) {
    double worst = 0.0;
    for (size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, double(std::abs(a.rgba[i] - b.rgba[i])));
    return worst;
}

TEST_F(ShadingTest, TiledCullingChangesNoPixel) {
    Scene scene = builtinScene("builtin:shapes");
    scene.lights.clear();
    addProceduralLights(scene, 512, 11);
    for (Light& l : scene.lights) l.range = 1.2f;  // each light reaches a small part of the scene
    scene.lights.push_back(directionalLight({-1.0f, -1.0f, -1.0f}, {0.2f, 0.2f, 0.2f}));  // no range: every tile
    Renderer renderer(*context_, scene);
    // Phong culls per screen tile (cull.comp); flat and Gouraud per face or
    // vertex, with the world-space light grid (lightSumsInCell).
    // The cull pass reads the points shade.comp shades, from either layout.
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (Specular specular : {Specular::Blinn, Specular::Phong})
        for (GBuffer gbuffer : kGBufferLayouts) {
            SCOPED_TRACE(std::string(shadingName(shading)) + ", " + specularName(specular) + ", " + gbufferName(gbuffer));
            RenderSettings settings{100, 70, shading, specular, View::Shaded, Culling::None, gbuffer};
            RenderResult all = renderer.render(settings);
            settings.culling = Culling::Tiled;
            RenderResult tiled = renderer.render(settings, Renderer::Readback::ColourAndTriangleIds);
            EXPECT_LE(largestDifference(all, tiled), 1e-5);
            Comparison c = compareWithReference(scene, settings, tiled);
            EXPECT_LE(c.maxError, kTolerance) << c.describe();
            if (shading != Shading::Phong) continue;
            Renderer::TileStats stats = renderer.tileStats();
            EXPECT_GT(stats.meanLightsPerPixel, 1.0);
            EXPECT_LT(stats.meanLightsPerPixel, 200.0);
            EXPECT_LE(stats.maxLightsPerTile, 513u);
            EXPECT_EQ(stats.overflowingTiles, 0u);
        }
}

// Renders `settings` with tiled culling after a frame of other colours (the
// normals), so that a pixel the culled frame leaves unwritten shows, and
// returns the largest difference from the same frame unculled.
double worstTiledDifference(Renderer& renderer, RenderSettings settings) {
    settings.culling = Culling::None;
    RenderResult all = renderer.render(settings);
    RenderSettings other = settings;
    other.view = View::Normals;
    renderer.render(other);
    settings.culling = Culling::Tiled;
    return largestDifference(all, renderer.render(settings, Renderer::Readback::ColourAndTriangleIds));
}

TEST_F(ShadingTest, OverflowingTilesTakeEveryLight) {
    Scene scene = sphereOnFloor({});
    addProceduralLights(scene, ILLUM_TILE_CAPACITY + 500, 5);  // each reaches (nearly) every tile: they overflow
    // From above, so that the floor covers every tile (a background tile lists no light).
    scene.camera.eye = {0.0f, 3.0f, 0.5f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    Renderer renderer(*context_, scene);
    // Likewise every grid cell holds more than a chunk of lights: flat and Gouraud take them all too.
    // 17 x 16 tiles, nearly all overflowing: more than one row of the
    // overflow dispatch's slots (ILLUM_OVERFLOW_ROW).
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        RenderSettings settings{17 * ILLUM_TILE_SIZE, 16 * ILLUM_TILE_SIZE, shading};
        EXPECT_LE(worstTiledDifference(renderer, settings), 1e-5) << shadingName(shading);
        if (shading == Shading::Phong) {
            EXPECT_GT(renderer.tileStats().overflowingTiles, ILLUM_OVERFLOW_ROW);
        }
    }
}

// Tiles that overflow beside tiles that do not: each pixel shaded once, by
// its tile's list or by the dispatch over the overflowing tiles.
TEST_F(ShadingTest, OnlySomeTilesOverflow) {
    std::vector<Light> lights;
    // A cluster of short-range lights over the floor's front left corner, and
    // two lights without a range, in every list.
    for (uint32_t i = 0; i < ILLUM_TILE_CAPACITY + 100; ++i) {
        float a = float(i) * 0.37f;
        lights.push_back(pointLight({-2.0f + 0.2f * std::cos(a), 0.4f, 2.0f + 0.2f * std::sin(a)},
                                    {0.0004f, 0.0003f, 0.0002f}, {1, 0, 0}, 1.0f));
    }
    lights.push_back(spotLight({0, 4, 1}, {0, -1, -0.2f}, 35.0f, 8.0f, {0.6f, 0.6f, 0.5f}));
    lights.push_back(directionalLight({-1.0f, -1.0f, -1.0f}, {0.2f, 0.2f, 0.2f}));
    Scene scene = sphereOnFloor(lights);
    Renderer renderer(*context_, scene);
    for (GBuffer gbuffer : kGBufferLayouts) {
        SCOPED_TRACE(gbufferName(gbuffer));
        RenderSettings settings{10 * ILLUM_TILE_SIZE, 7 * ILLUM_TILE_SIZE, Shading::Phong, Specular::Blinn,
                                View::Shaded, Culling::None, gbuffer};
        EXPECT_LE(worstTiledDifference(renderer, settings), 1e-5);
        Renderer::TileStats stats = renderer.tileStats();
        EXPECT_GT(stats.overflowingTiles, 0u);
        EXPECT_LT(stats.overflowingTiles, 10u * 7u / 2u);
    }
}

// The tile lists are large; only a frame that culls needs them, so a size
// whose lists would exceed the device's storage buffer range still renders
// unculled, and culling there is a clear error.
TEST_F(ShadingTest, TileListsAreOnlyMadeWhenAFrameCulls) {
    uint64_t limit = context_->properties.limits.maxStorageBufferRange;
    uint64_t tilesNeeded = limit / (ILLUM_TILE_CAPACITY * 4) + 1;
    uint32_t width = 2048, height = uint32_t((tilesNeeded + 127) / 128) * ILLUM_TILE_SIZE;
    if (uint64_t(width) * height > (1ull << 26) || height > context_->properties.limits.maxImageDimension2D)
        GTEST_SKIP() << "this device's storage buffers are too large for the case to arise";
    Scene scene = sphereOnFloor({directionalLight({0.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 1.0f})});
    Renderer renderer(*context_, scene);
    EXPECT_NO_THROW(renderer.render({width, height, Shading::Phong, Specular::Blinn}));
    try {
        renderer.render({width, height, Shading::Phong, Specular::Blinn, View::Shaded, Culling::Tiled});
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("tile light lists"), std::string::npos) << e.what();
    }
}

// The renderer sorts the lights by type and loops over each type apart: a
// scene that lists them interleaved, both in the uniform-buffer path (at
// most ILLUM_UNIFORM_LIGHTS) and in the storage-buffer path, must still
// light every pixel as the reference does, in all three methods.
TEST_F(ShadingTest, InterleavedLightTypesMatchTheReference) {
    for (uint32_t groups : {5u, 400u}) {  // 15 lights, then 1,200
        Scene scene = sphereOnFloor({});
        for (uint32_t i = 0; i < groups; ++i) {
            float a = float(i) * 0.7f, s = 0.3f / float(groups);
            scene.lights.push_back(spotLight({std::cos(a) * 2.0f, 2.5f, std::sin(a) * 2.0f}, {-std::cos(a), -1.5f, -std::sin(a)},
                                             40.0f, 4.0f, glm::vec3(3.0f * s)));
            scene.lights.push_back(directionalLight({std::sin(a), -1.0f, std::cos(a)}, glm::vec3(s)));
            scene.lights.push_back(pointLight({std::sin(a) * 1.5f, 1.8f, std::cos(a) * 1.5f}, glm::vec3(2.0f * s)));
        }
        for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
            RenderSettings settings{24, 16, shading, Specular::Phong};
            Comparison c = compareWithReference(scene, settings, render(scene, settings));
            EXPECT_LE(c.maxError, kTolerance) << groups * 3 << " lights, " << shadingName(shading) << ": " << c.describe();
            EXPECT_GT(c.covered, size_t(100));
        }
    }
}

// More lights than lavapipe lets one loop run (65,535 iterations in all):
// every light must still count.
TEST_F(ShadingTest, ManyMoreLightsThanOneLoopMayRun) {
    Scene scene = sphereOnFloor({});
    addProceduralLights(scene, 100000, 7);
    ASSERT_EQ(scene.lights.size(), size_t(100000));
    RenderSettings settings{12, 8, Shading::Phong, Specular::Blinn};
    RenderResult result = render(scene, settings);
    Comparison c = compareWithReference(scene, settings, result);
    EXPECT_LE(c.maxError, kTolerance) << c.describe();
    EXPECT_GT(c.covered, size_t(50));
}

TEST_F(ShadingTest, SameRenderTwiceGivesIdenticalValues) {
    Scene scene = builtinScene("builtin:shapes");
    RenderSettings settings{80, 60, Shading::Phong, Specular::Phong};
    RenderResult a = render(scene, settings);
    RenderResult b = render(scene, settings);
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_EQ(a.triangleIds, b.triangleIds);
}

// Two parallel planes 100 units away and 5 mm apart, with a near plane of
// 0.05 and a far one of 1e6 (2CylinderEngine's camera). A [0, 1] depth with
// near at 0 cannot tell them apart there (2.5e-8 apart, under one float step
// near 1); reversed depth can (about 400 steps). Each order of drawing must
// show the nearer plane at every pixel.
TEST_F(ShadingTest, DepthSeparatesSurfacesFarFromANearNearPlane) {
    for (bool nearerFirst : {true, false}) {
        SCOPED_TRACE(nearerFirst ? "nearer plane drawn first" : "nearer plane drawn last");
        SceneBuilder builder;
        glm::mat4 facing = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0));  // the plane faces +z
        for (float z : nearerFirst ? std::vector<float>{0.005f, 0.0f} : std::vector<float>{0.0f, 0.005f})
            builder.addModel(modelOf(makePlane(1)), glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, z)) * facing,
                             testMaterial({0.5f, 0.5f, 0.5f}, {0.0f, 0.0f, 0.0f}, 1.0f));
        Scene scene;
        builder.finish(scene);
        scene.camera.eye = {0.0f, 0.0f, 100.0f};
        scene.camera.target = {0.0f, 0.0f, 0.0f};
        scene.camera.fovYDeg = 0.5f;  // the planes fill the view
        scene.camera.nearPlane = 0.05f;
        scene.camera.farPlane = 1e6f;
        scene.lights = {directionalLight({0, 0, -1}, {1, 1, 1})};
        RenderResult result = render(scene, {32, 32, Shading::Flat, Specular::Blinn});
        uint32_t nearerFirstTriangle = nearerFirst ? 1u : 3u;  // ids are triangle + 1; two triangles a plane
        for (uint32_t id : result.triangleIds) {
            ASSERT_NE(id, 0u) << "the planes should fill the view";
            EXPECT_TRUE(id == nearerFirstTriangle || id == nearerFirstTriangle + 1) << "id " << id;
        }
    }
}

// The reference tests above hold both layouts to the model; this one shows
// that the attributes layout is a different computation, not the visibility
// buffer's under another name. Flat takes the triangle under either layout,
// so its pixels are the same bits; Phong shades from the rasteriser's
// interpolated position and normal, and untextured Gouraud copies the
// vertices' colours as the rasteriser interpolated them, which round
// differently from the camera ray's intersection, by a float's rounding,
// not more.
TEST_F(ShadingTest, TheAttributesLayoutShadesFromTheInterpolatedSurface) {
    Scene scene = sphereOnFloor({pointLight({2.0f, 3.0f, 2.0f}, {0.9f, 0.8f, 0.7f}),
                                 spotLight({0.0f, 4.0f, 1.0f}, {0.0f, -1.0f, -0.2f}, 30.0f, 8.0f, {1.5f, 1.4f, 1.2f})});
    Renderer renderer(*context_, scene);
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        SCOPED_TRACE(shadingName(shading));
        RenderSettings settings{96, 64, shading, Specular::Blinn, View::Shaded, Culling::None, GBuffer::Visibility};
        RenderResult visibility = renderer.render(settings, Renderer::Readback::ColourAndTriangleIds);
        settings.gbuffer = GBuffer::Attributes;
        RenderResult attributes = renderer.render(settings, Renderer::Readback::ColourAndTriangleIds);
        EXPECT_EQ(visibility.triangleIds, attributes.triangleIds);
        size_t differing = 0;
        double worst = 0.0;
        for (size_t i = 0; i < visibility.rgba.size(); ++i) {
            double d = std::abs(double(visibility.rgba[i]) - attributes.rgba[i]);
            differing += d > 0.0;
            worst = std::max(worst, d);
        }
        if (shading != Shading::Flat) {
            EXPECT_GT(differing, 0u);
            EXPECT_LE(worst, kTolerance);
        } else {
            EXPECT_EQ(differing, 0u);
        }
    }
}

TEST_F(ShadingTest, EmptySceneGivesBackground) {
    Scene scene;
    scene.background = {0.25f, 0.5f, 0.75f};
    scene.materials.push_back(Material{});
    RenderResult result = render(scene, {8, 4, Shading::Gouraud, Specular::Blinn});
    for (size_t i = 0; i < 32; ++i) {
        EXPECT_EQ(result.triangleIds[i], 0u);
        EXPECT_FLOAT_EQ(result.rgba[4 * i + 2], 0.75f);
    }
}

}  // namespace
}  // namespace illum::test
