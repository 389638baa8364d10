// Shadows (docs/design.md, "Shadows"): each light's visibility S, cast per
// pixel (Phong), per vertex (Gouraud) or at the face centroid (flat),
// against the CPU reference's own shadow rays, and hand-worked cases. Each
// test runs on both ray paths: through the BVH in compute (any device) and
// by ray queries, which only a device with VK_KHR_ray_query has (Mesa 25's
// lavapipe: the Debian 13 run, or scripts/mesa25.sh on Debian 12); those
// skip with the reason elsewhere.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "errors.h"
#include "gpu_test.h"
#include "reference_render.h"
#include "test_scenes.h"
#include "test_tiers.h"

namespace illum::test {
namespace {

class ShadowsTest : public RayPathTest {
protected:
    static void sphereOverAFloorMatchesTheReference(Sweep kind);
};

constexpr Shading kMethods[] = {Shading::Flat, Shading::Gouraud, Shading::Phong};

// Every pixel of the floor (triangles 1 to `floorTriangles`: the floor went
// into the scene first) is `expected` within 1e-5, and more than
// `minPixels` of them are seen.
void expectFloorIs(const RenderResult& result, uint32_t floorTriangles, const glm::vec3& expected, size_t minPixels) {
    size_t floorPixels = 0;
    for (size_t i = 0; i < result.triangleIds.size(); ++i) {
        if (result.triangleIds[i] == 0 || result.triangleIds[i] > floorTriangles) continue;
        ++floorPixels;
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(result.rgba[4 * i + k], expected[k], 1e-5) << "pixel " << i;
    }
    EXPECT_GT(floorPixels, minPixels);
}

std::vector<Light> casting(std::vector<Light> lights) {
    for (Light& l : lights) l.shadows = true;
    return lights;
}

// sphereOnFloor, finely divided: Gouraud decides a shadow per vertex, and a
// vertex whose ray grazes an edge (where float and double may decide
// differently) then colours only a few pixels, not a quarter of the floor.
Scene sphereOnFineFloor(std::vector<Light> lights) {
    Scene scene = sphereOnFloor(casting(std::move(lights)));
    Scene fine = scene;
    SceneBuilder builder;
    builder.addModel(modelOf(makeSphere(40, 24)), glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
                     scene.materials[0]);
    builder.addModel(modelOf(makePlane(32)), glm::scale(glm::mat4(1.0f), glm::vec3(3.0f)),
                     scene.materials[scene.vertices.back().material]);
    fine.vertices.clear();
    fine.indices.clear();
    fine.materials.clear();
    builder.finish(fine);
    return fine;
}

// A sphere over a floor, under each light type, every method, culling on
// and off, both G-buffer layouts: the sphere's shadow on the floor, and its
// own dark side. `Sweep::Every` (the full tier) renders every combination,
// 36 of them; `Sweep::Sample` (the quick tier) each light type in each
// method once, 9, with the culling and the layout taking turns so that each
// method meets both of each. Each combination compiles its own pipelines
// with ray queries: about 3 s apiece on Mesa 25's lavapipe.
void ShadowsTest::sphereOverAFloorMatchesTheReference(Sweep kind) {
    const std::vector<std::pair<const char*, Light>> lights = {
        {"point", pointLight({0.8f, 3.0f, 0.6f}, {2.0f, 2.0f, 2.0f}, {1.0f, 0.0f, 0.1f}, 12.0f)},
        {"spot", spotLight({-0.5f, 3.5f, 0.5f}, {0.2f, -1.0f, -0.1f}, 40.0f, 4.0f, {2.5f, 2.2f, 2.0f})},
        {"directional", directionalLight({-0.4f, -1.0f, -0.3f}, {1.0f, 1.0f, 0.9f})}};
    Scene scene = sphereOnFineFloor({lights[0].second});
    Renderer renderer(*context_, scene);
    int combination = 0;
    for (const auto& [name, light] : lights) {
        scene.lights = casting({light});
        renderer.setLights(scene.lights);
        for (Shading shading : kMethods) {
            for (Culling culling : {Culling::None, Culling::Tiled})
                for (GBuffer gbuffer : kGBufferLayouts) {
                    bool sampled = (culling == Culling::Tiled) == (combination % 2 == 1) &&
                                   (gbuffer == kGBufferLayouts[1]) == (combination / 2 % 2 == 1);
                    if (kind == Sweep::Sample && !sampled) continue;
                    SCOPED_TRACE(std::string(name) + " " + nameOf(kShadingNames, shading) +
                                 (culling == Culling::Tiled ? " tiled " : " plain ") + gbufferName(gbuffer));
                    RenderSettings settings{72, 48, shading, Specular::Blinn, View::Shaded, culling, gbuffer};
                    expectRenderMatchesReference(renderer, scene, settings, 1000, 2e-3);
                }
            ++combination;
        }
    }
}

TEST_P(ShadowsTest, SphereOverAFloorMatchesTheReferenceUnderEveryLight) {
    sphereOverAFloorMatchesTheReference(Sweep::Every);
}
TEST_P(ShadowsTest, SphereOverAFloorMatchesTheReferenceUnderEachLightInEachMethod) {
    sphereOverAFloorMatchesTheReference(Sweep::Sample);
}

// The shadows change the picture: the same scene without them differs
// (so the comparison above cannot pass with the rays ignored).
TEST_P(ShadowsTest, ShadowsDarkenTheFloorUnderTheSphere) {
    Scene lit = sphereOnFloor({directionalLight({0.0f, -1.0f, 0.0f}, glm::vec3(1.0f))});
    Scene shadowed = lit;
    shadowed.lights = casting(lit.lights);
    RenderSettings settings{72, 48, Shading::Phong, Specular::Blinn};
    RenderResult a = render(lit, settings), b = render(shadowed, settings);
    size_t darker = 0;
    for (size_t i = 0; i < a.triangleIds.size(); ++i) darker += b.rgba[4 * i] < a.rgba[4 * i] - 0.05f;
    EXPECT_GT(darker, size_t(50));
}

// A light above a roof over the whole floor: every floor pixel is in shadow,
// k_a I_a + I_e and nothing else, in every method.
TEST_P(ShadowsTest, ALightBehindAnOccluderLeavesTheWholeFloorInShadow) {
    SceneBuilder builder;
    Material floor = testMaterial({0.6f, 0.6f, 0.6f}, {0.5f, 0.5f, 0.5f}, 16.0f, {0.3f, 0.2f, 0.1f}, {0.01f, 0.02f, 0.03f});
    builder.addModel(modelOf(makePlane(4)), glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)), floor);
    builder.addModel(modelOf(makePlane(1)),
                     glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f)) * glm::scale(glm::mat4(1.0f), glm::vec3(20.0f)),
                     testMaterial(glm::vec3(0.5f), glm::vec3(0.0f), 1.0f));
    Scene scene;
    builder.finish(scene);
    scene.camera.eye = {0.0f, 0.8f, 3.0f};  // under the roof
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.ambient = {0.2f, 0.3f, 0.4f};
    scene.lights = casting({pointLight({0.0f, 3.0f, 0.0f}, glm::vec3(3.0f)), directionalLight({0.1f, -1.0f, 0.0f}, glm::vec3(1.0f))});
    const glm::vec3 expected = floor.ka * scene.ambient + floor.emission;
    const uint32_t floorTriangles = 2 * 4 * 4;
    for (Shading shading : kMethods) {
        SCOPED_TRACE(nameOf(kShadingNames, shading));
        expectFloorIs(render(scene, RenderSettings{64, 48, shading, Specular::Blinn}), floorTriangles, expected, 500);
    }
}

// A point light at the centre of a closed cube, floating over the floor:
// every floor pixel is in shadow. Seen straight down, the floor's diagonal
// pixels send their rays through the cube's vertical edges, where two faces
// meet, and others cross the faces' own diagonals: none may pass between
// two triangles (the watertight test, on both paths).
TEST_P(ShadowsTest, ALightInsideAClosedCubeLeavesTheWholeFloorInShadow) {
    SceneBuilder builder;
    Material floor = testMaterial({0.6f, 0.6f, 0.6f}, {0.5f, 0.5f, 0.5f}, 16.0f, {0.3f, 0.2f, 0.1f});
    builder.addModel(modelOf(makePlane(8)), glm::scale(glm::mat4(1.0f), glm::vec3(3.0f)), floor);
    builder.addModel(modelOf(makeCube()),
                     glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.4f)),
                     testMaterial(glm::vec3(0.5f), glm::vec3(0.0f), 1.0f));
    Scene scene;
    builder.finish(scene);
    scene.camera.eye = {0.0f, 4.0f, 0.0f};  // straight down: the floor around the cube
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.up = {0.0f, 0.0f, -1.0f};
    scene.ambient = {0.2f, 0.3f, 0.4f};
    scene.lights = casting({pointLight({0.0f, 1.0f, 0.0f}, glm::vec3(4.0f))});
    const glm::vec3 expected = floor.ka * scene.ambient;
    const uint32_t floorTriangles = 2 * 8 * 8;
    for (Shading shading : kMethods) {
        SCOPED_TRACE(nameOf(kShadingNames, shading));
        // Odd: a pixel's centre on each axis of the floor.
        expectFloorIs(render(scene, RenderSettings{97, 97, shading, Specular::Blinn}), floorTriangles, expected, 4000);
    }
}

// An occluder beyond a point light (above it, the floor below): the ray ends
// at the light, so the floor is lit exactly as without shadows. And a floor
// lit from below faces away: no ray is cast, and nothing changes either.
TEST_P(ShadowsTest, OccludersBeyondTheLightAndReceiversFacingAwayCastNothing) {
    SceneBuilder builder;
    builder.addModel(modelOf(makePlane(4)), glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)),
                     testMaterial({0.6f, 0.6f, 0.6f}, {0.5f, 0.5f, 0.5f}, 16.0f));
    builder.addModel(modelOf(makePlane(1)),
                     glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 2.0f, 0.0f)) * glm::scale(glm::mat4(1.0f), glm::vec3(20.0f)),
                     testMaterial(glm::vec3(0.5f), glm::vec3(0.0f), 1.0f));
    Scene base;
    builder.finish(base);
    base.camera.eye = {0.0f, 1.5f, 3.0f};
    base.camera.target = {0.0f, 0.0f, 0.0f};
    for (const Light& light : {pointLight({0.3f, 1.2f, 0.2f}, glm::vec3(2.0f)), directionalLight({0.0f, 1.0f, 0.0f}, glm::vec3(2.0f))}) {
        Scene plain = base, shadowed = base;
        plain.lights = {light};
        shadowed.lights = casting({light});
        for (Shading shading : kMethods) {
            SCOPED_TRACE(nameOf(kShadingNames, shading));
            RenderSettings settings{64, 48, shading, Specular::Blinn};
            EXPECT_EQ(render(shadowed, settings).rgba, render(plain, settings).rgba);
        }
    }
}

// Alpha-masked occluders stop shadow rays where their alpha reaches the
// cutoff only: a masked plane (alpha rising across it) between a
// directional light and the floor, against the reference.
TEST_P(ShadowsTest, AlphaMaskedOccludersShadowByTheirMask) {
    Model roof = modelOf(makePlane(2));
    roof.textures.push_back(Texture{2, 1, {0x00ffffffu, 0xffffffffu}});
    Material mask = testMaterial(glm::vec3(0.5f), glm::vec3(0.0f), 1.0f);
    mask.baseColorTexture = {0, 0, glm::mat3x2(1.0f), Wrap::ClampToEdge, Wrap::ClampToEdge};
    mask.alphaMode = AlphaMode::Mask;
    mask.doubleSided = true;
    roof.materials = {mask};
    roof.parts[0].material = 0;
    SceneBuilder builder;
    builder.addModel(modelOf(makePlane(4)), glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)),
                     testMaterial({0.6f, 0.6f, 0.6f}, {0.5f, 0.5f, 0.5f}, 16.0f));
    builder.addModel(roof, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f)), std::nullopt);
    Scene scene;
    builder.finish(scene);
    scene.camera.eye = {0.0f, 3.0f, 3.5f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.lights = casting({directionalLight({0.05f, -1.0f, 0.02f}, glm::vec3(1.0f))});
    Renderer renderer(*context_, scene);
    for (Shading shading : kMethods) {
        SCOPED_TRACE(nameOf(kShadingNames, shading));
        expectRenderMatchesReference(renderer, scene, RenderSettings{72, 48, shading, Specular::Blinn}, 1000, 2e-3);
    }
}

// Mesa 22.3's loop budget bounds the rays a pixel may cast through the
// BVH (DriverQuirks::maxShadowingLights): past it, setting the lights is a
// one-line error that names the driver and the limit; elsewhere as many
// lights cast shadows and the frame is rendered.
TEST_P(ShadowsTest, ManyShadowingLightsRenderOrNameTheDriversLimit) {
    std::vector<Light> lights;
    for (int i = 0; i < 600; ++i)
        lights.push_back(pointLight({0.01f * float(i % 30) - 0.15f, 3.0f, 0.01f * float(i / 30) - 0.1f}, glm::vec3(0.004f)));
    Scene scene = sphereOnFloor(casting(lights));
    const uint32_t limit = context_->quirks.maxShadowingLights;
    if (!context_->rayQueries && limit > 0 && limit < lights.size()) {
        try {
            Renderer renderer(*context_, scene);
            FAIL() << "600 shadowing lights were taken";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("at most " + std::to_string(limit)), std::string::npos) << e.what();
        }
        return;
    }
    RenderResult result = render(scene, RenderSettings{48, 32, Shading::Phong, Specular::Blinn});
    EXPECT_EQ(result.triangleIds.size(), size_t(48 * 32));
}

// The two paths on the same device give the same images but at shadow
// edges, where float rays may decide a grazing hit either way: at most 0.5%
// of the covered pixels differ, in each method, under three lights of each
// type at once. Needs ray queries (Mesa 25's lavapipe).
class RayPaths : public GpuTest {};

TEST_F(RayPaths, ComputeAndQueryImagesAgreeButAtShadowEdges) {
    if (!context_->chosenDevice().rayQueriesLack.empty())
        GTEST_SKIP() << context_->chosenDevice().name << " has " << context_->chosenDevice().rayQueriesLack
                     << ": only one path to compare (Mesa 25's lavapipe has both)";
    VulkanContext compute(ContextOptions{true, "", RayPath::Compute});
    VulkanContext query(ContextOptions{true, "", RayPath::Query});
    ASSERT_FALSE(compute.rayQueries);
    ASSERT_TRUE(query.rayQueries);
    Scene scene = sphereOnFineFloor({pointLight({0.8f, 3.0f, 0.6f}, {1.0f, 1.0f, 1.0f}),
                                     spotLight({-0.5f, 3.5f, 0.5f}, {0.2f, -1.0f, -0.1f}, 40.0f, 4.0f, {1.5f, 1.2f, 1.0f}),
                                     directionalLight({-0.4f, -1.0f, -0.3f}, {0.6f, 0.6f, 0.5f})});
    Renderer byCompute(compute, scene), byQuery(query, scene);
    for (Shading shading : kMethods) {
        SCOPED_TRACE(nameOf(kShadingNames, shading));
        RenderSettings settings{96, 64, shading, Specular::Blinn};
        RenderResult a = byCompute.render(settings, Renderer::Readback::ColourAndTriangleIds);
        RenderResult b = byQuery.render(settings, Renderer::Readback::ColourAndTriangleIds);
        ASSERT_EQ(a.triangleIds, b.triangleIds);
        size_t covered = 0, differing = 0;
        for (size_t i = 0; i < a.triangleIds.size(); ++i) {
            if (a.triangleIds[i] == 0) continue;
            ++covered;
            float d = 0.0f;
            for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a.rgba[4 * i + k] - b.rgba[4 * i + k]));
            differing += d > 1e-3f;
        }
        EXPECT_GT(covered, size_t(2000));
        EXPECT_LE(double(differing), 0.005 * double(covered)) << differing << " of " << covered << " pixels differ";
    }
}

INSTANTIATE_TEST_SUITE_P(Rays, ShadowsTest, kBothRayPaths, rayPathName);

}  // namespace
}  // namespace illum::test
