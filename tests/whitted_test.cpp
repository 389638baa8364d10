// Whitted ray tracing (docs/design.md, "Whitted ray tracing"): depth 0 is
// Phong; mirrors, glass and total internal reflection against the CPU
// reference's ray tree (src/reference/reference_rays.h); and hand-worked
// values: a perfect mirror, Snell's law through a slab, and total internal
// reflection that brings nothing. Each test runs on both ray paths
// (RayPathTest).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "builtin_scenes.h"
#include "camera.h"
#include "errors.h"
#include "gpu_test.h"
#include "reference_render.h"
#include "reference_textures.h"
#include "test_scenes.h"
#include "test_tiers.h"

namespace illum::test {
namespace {

class WhittedTest : public RayPathTest {};

// The reference comparison within 1e-3 (expectRenderMatchesReference).
void expectMatchesReference(Renderer& renderer, const Scene& scene, const RenderSettings& settings, size_t minCovered) {
    expectRenderMatchesReference(renderer, scene, settings, minCovered, 1e-3);
}

Material mirror(glm::vec3 kr, glm::vec3 kd = glm::vec3(0.05f)) {
    Material m = testMaterial(kd, glm::vec3(0.6f), 64.0f, kd * 0.5f);
    m.reflect = kr;
    return m;
}

Material glass(float ior, glm::vec3 kt = glm::vec3(0.9f), glm::vec3 kr = glm::vec3(0.1f)) {
    Material m = testMaterial(glm::vec3(0.0f), glm::vec3(0.8f), 96.0f, glm::vec3(0.0f));
    m.transmit = kt;
    m.reflect = kr;
    m.ior = ior;
    return m;
}

// A material that only emits (k_a, k_d, k_s 0) or, with `emission` 0, is black but for its rays.
Material emitter(glm::vec3 emission) { return testMaterial(glm::vec3(0.0f), glm::vec3(0.0f), 1.0f, glm::vec3(0.0f), emission); }

glm::mat4 placed(glm::vec3 at, glm::vec3 scale = glm::vec3(1.0f), float degreesAboutX = 0.0f,
                 float degreesAboutZ = 0.0f) {
    glm::mat4 t = glm::translate(glm::mat4(1.0f), at);
    t = glm::rotate(t, glm::radians(degreesAboutZ), glm::vec3(0, 0, 1));
    t = glm::rotate(t, glm::radians(degreesAboutX), glm::vec3(1, 0, 0));
    return glm::scale(t, scale);
}

Scene finished(SceneBuilder& builder, glm::vec3 eye, glm::vec3 target, std::vector<Light> lights) {
    Scene scene;
    builder.finish(scene);
    scene.camera.eye = eye;
    scene.camera.target = target;
    scene.camera.fovYDeg = 45.0f;
    scene.ambient = {0.1f, 0.12f, 0.15f};
    scene.background = {0.05f, 0.0f, 0.1f};
    scene.lights = std::move(lights);
    return scene;
}

Light shadowing(Light l) {
    l.shadows = true;
    return l;
}

// A mirror sphere over a floor of two colours, one light casting shadows.
Scene mirrorSphereOverTwoColouredFloor() {
    SceneBuilder builder;
    builder.addModel(modelOf(makeSphere(32, 16)), placed({0.0f, 1.0f, 0.0f}), mirror(glm::vec3(0.8f)));
    builder.addModel(modelOf(makePlane(4)), placed({-1.5f, 0.0f, 0.0f}, {1.5f, 1.0f, 3.0f}),
                     testMaterial({0.8f, 0.2f, 0.1f}, {0.3f, 0.3f, 0.3f}, 8.0f));
    builder.addModel(modelOf(makePlane(4)), placed({1.5f, 0.0f, 0.0f}, {1.5f, 1.0f, 3.0f}),
                     testMaterial({0.1f, 0.3f, 0.8f}, {0.3f, 0.3f, 0.3f}, 8.0f));
    return finished(builder, {0.5f, 2.5f, 5.0f}, {0.0f, 0.7f, 0.0f},
                    {shadowing(pointLight({1.5f, 3.5f, 1.5f}, {1.5f, 1.4f, 1.3f}, {1.0f, 0.0f, 0.05f}))});
}

// A glass sphere (ior 1.5) in front of a red and a green box.
Scene glassSphereBeforeBoxes() {
    SceneBuilder builder;
    builder.addModel(modelOf(makeSphere(32, 16)), placed({0.0f, 0.8f, 1.2f}, glm::vec3(0.8f)), glass(1.5f));
    builder.addModel(modelOf(makeCube()), placed({-0.7f, 0.5f, -0.8f}, glm::vec3(0.5f)),
                     testMaterial({0.8f, 0.1f, 0.1f}, {0.4f, 0.4f, 0.4f}, 16.0f));
    builder.addModel(modelOf(makeCube()), placed({0.8f, 0.6f, -1.0f}, glm::vec3(0.6f)),
                     testMaterial({0.1f, 0.8f, 0.2f}, {0.4f, 0.4f, 0.4f}, 16.0f));
    builder.addModel(modelOf(makePlane(4)), placed({0.0f, 0.0f, 0.0f}, glm::vec3(3.0f)),
                     testMaterial({0.6f, 0.6f, 0.5f}, {0.2f, 0.2f, 0.2f}, 8.0f));
    return finished(builder, {0.3f, 1.8f, 5.0f}, {0.0f, 0.6f, 0.0f},
                    {pointLight({2.0f, 4.0f, 3.0f}, {1.2f, 1.2f, 1.1f}), directionalLight({-0.3f, -1.0f, -0.4f}, {0.3f, 0.3f, 0.3f})});
}

// Two mirrors facing each other across a sphere: the rays go back and forth.
Scene facingMirrors() {
    SceneBuilder builder;
    builder.addModel(modelOf(makePlane(2)), placed({-1.6f, 1.2f, 0.0f}, {1.2f, 1.0f, 2.0f}, 0.0f, -90.0f),
                     mirror(glm::vec3(0.85f, 0.9f, 0.95f)));
    builder.addModel(modelOf(makePlane(2)), placed({1.6f, 1.2f, 0.0f}, {1.2f, 1.0f, 2.0f}, 0.0f, 90.0f),
                     mirror(glm::vec3(0.9f, 0.85f, 0.8f)));
    builder.addModel(modelOf(makeSphere(24, 12)), placed({0.0f, 1.0f, 0.0f}, glm::vec3(0.5f)),
                     testMaterial({0.8f, 0.5f, 0.2f}, {0.6f, 0.6f, 0.6f}, 32.0f));
    builder.addModel(modelOf(makePlane(4)), placed({0.0f, 0.0f, 0.0f}, glm::vec3(3.0f)),
                     testMaterial({0.4f, 0.4f, 0.45f}, {0.2f, 0.2f, 0.2f}, 8.0f));
    // Looking into the left mirror at a slant, which the right one faces.
    return finished(builder, {1.2f, 1.5f, 1.8f}, {-1.6f, 1.0f, -0.2f},
                    {pointLight({0.0f, 2.3f, 1.5f}, {1.2f, 1.2f, 1.2f}, {1.0f, 0.0f, 0.1f})});
}

// A glass cube (ior 1.5, no k_r) turned over a floor: inside it, many rays
// meet the next face beyond the critical angle (in a sphere, none would:
// the angle inside is the angle it entered at).
Scene glassCubeOnAFloor() {
    SceneBuilder builder;
    glm::mat4 turned = glm::rotate(placed({0.0f, 0.8f, 0.0f}), glm::radians(35.0f), glm::vec3(0, 1, 0));
    builder.addModel(modelOf(makeCube()), glm::scale(turned, glm::vec3(0.7f)), glass(1.5f, glm::vec3(0.95f), glm::vec3(0.0f)));
    builder.addModel(modelOf(makePlane(4)), placed({0.0f, 0.0f, 0.0f}, glm::vec3(3.0f)),
                     testMaterial({0.7f, 0.6f, 0.3f}, {0.2f, 0.2f, 0.2f}, 8.0f));
    return finished(builder, {0.0f, 2.2f, 3.5f}, {0.0f, 0.6f, 0.0f},
                    {pointLight({1.0f, 3.0f, 2.0f}, {1.4f, 1.4f, 1.4f}), directionalLight({0.2f, -1.0f, -0.5f}, {0.3f, 0.3f, 0.3f})});
}

// A reflective floor under a spot light, with a box that shadows it.
Scene reflectiveFloorUnderASpot() {
    SceneBuilder builder;
    builder.addModel(modelOf(makeCube()), placed({0.0f, 1.2f, 0.0f}, glm::vec3(0.4f)),
                     testMaterial({0.7f, 0.7f, 0.2f}, {0.5f, 0.5f, 0.5f}, 24.0f));
    builder.addModel(modelOf(makeSphere(24, 12)), placed({-1.2f, 0.5f, -0.6f}, glm::vec3(0.5f)),
                     testMaterial({0.3f, 0.5f, 0.8f}, {0.5f, 0.5f, 0.5f}, 24.0f));
    builder.addModel(modelOf(makePlane(8)), placed({0.0f, 0.0f, 0.0f}, glm::vec3(3.0f)),
                     mirror(glm::vec3(0.5f), glm::vec3(0.4f)));
    return finished(builder, {0.5f, 2.5f, 4.5f}, {0.0f, 0.5f, 0.0f},
                    {shadowing(spotLight({0.2f, 3.5f, 0.3f}, {0.0f, -1.0f, -0.1f}, 35.0f, 4.0f, {2.5f, 2.3f, 2.0f}))});
}

// Depth 0 renders the same image as Phong with the same shadows, and depth
// 1 does not. `kind`: the shading tests' scenes (the sphere over a floor
// under either camera, builtin:default and builtin:shapes) with shadows,
// and the mirrors' with and without, in both layouts (the full tier); or
// the mirrors' with shadows in auto's layout (the quick tier).
void expectDepthZeroIsPhong(const VulkanContext& context, Sweep kind) {
    std::vector<Scene> scenes = {mirrorSphereOverTwoColouredFloor()};
    if (kind == Sweep::Every) {
        const std::vector<Light> lights = {pointLight({0.8f, 3.0f, 0.6f}, {2.0f, 2.0f, 2.0f}, {1.0f, 0.0f, 0.1f}, 12.0f),
                                           directionalLight({-0.4f, -1.0f, -0.3f}, {0.5f, 0.5f, 0.4f})};
        scenes.push_back(sphereOnFloor(lights));
        scenes.push_back(sphereOnFloor(lights, true));
        scenes.push_back(builtinScene("builtin:default"));  // its floor reflects
        scenes.push_back(builtinScene("builtin:shapes"));
        // Rays that each scene's first material would cast at any depth above 0.
        for (Scene& scene : scenes)
            if (scene.materials[0].reflect == glm::vec3(0.0f)) scene.materials[0].reflect = glm::vec3(0.5f);
    }
    for (Scene& scene : scenes) {
        Renderer renderer(context, scene);
        for (ShadowChoice shadows : {ShadowChoice::On, ShadowChoice::Off}) {
            // Without shadows, the mirrors' scene only: the other scenes' pipelines take seconds each.
            if (shadows == ShadowChoice::Off && (kind == Sweep::Sample || &scene != &scenes.front())) continue;
            renderer.setLights(withShadows(scene.lights, shadows));
            for (GBuffer gbuffer : kGBufferLayouts) {
                if (kind == Sweep::Sample && gbuffer != layoutOf(RenderSettings{}, false)) continue;  // auto's
                SCOPED_TRACE(std::string(gbufferName(gbuffer)) + (shadows == ShadowChoice::On ? ", shadows" : ""));
                RenderSettings phong{64, 48, Shading::Phong, Specular::Blinn, View::Shaded, Culling::None, gbuffer};
                RenderSettings whitted = phong;
                whitted.shading = Shading::Whitted;
                whitted.depth = 0;
                RenderResult a = renderer.render(phong), b = renderer.render(whitted);
                float worst = 0.0f;
                for (size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, std::abs(a.rgba[i] - b.rgba[i]));
                EXPECT_LE(worst, 1e-6f);
                whitted.depth = 1;
                RenderResult c = renderer.render(whitted);
                float added = 0.0f;
                for (size_t i = 0; i < a.rgba.size(); ++i) added = std::max(added, std::abs(c.rgba[i] - a.rgba[i]));
                EXPECT_GT(added, 0.05f) << "what the mirror shows";
            }
        }
    }
}

TEST_P(WhittedTest, DepthZeroIsPhong) { expectDepthZeroIsPhong(*context_, Sweep::Sample); }
TEST_P(WhittedTest, DepthZeroIsPhongOnEveryScene) {
    expectDepthZeroIsPhong(*context_, Sweep::Every);
}

TEST_P(WhittedTest, AMirrorSphereOverATwoColouredFloorMatchesTheReference) {
    Scene scene = mirrorSphereOverTwoColouredFloor();
    Renderer renderer(*context_, scene);
    expectMatchesReference(renderer, scene, RenderSettings{80, 60, Shading::Whitted}, 2500);
}

// Under tiled culling, the pixel's own hit takes its tile's lights and the
// other hits their light-grid cell's.
TEST_P(WhittedTest, AMirrorSphereMatchesTheReferenceUnderTiledCulling) {
    Scene scene = mirrorSphereOverTwoColouredFloor();
    for (Light& l : scene.lights) l.range = 8.0f;
    Renderer renderer(*context_, scene);
    expectMatchesReference(renderer, scene, RenderSettings{80, 60, Shading::Whitted, Specular::Blinn, View::Shaded, Culling::Tiled},
                           2500);
}

TEST_P(WhittedTest, AGlassSphereBeforeColouredBoxesMatchesTheReference) {
    Scene scene = glassSphereBeforeBoxes();
    Renderer renderer(*context_, scene);
    RenderSettings settings{80, 60, Shading::Whitted, Specular::Phong, View::Shaded, Culling::None, GBuffer::Visibility};
    expectMatchesReference(renderer, scene, settings, 2500);
}

TEST_P(WhittedTest, FacingMirrorsMatchTheReferenceAndDeeperRaysAddMore) {
    Scene scene = facingMirrors();
    Renderer renderer(*context_, scene);
    RenderSettings shallow{80, 60, Shading::Whitted, Specular::Blinn};
    shallow.depth = 1;
    RenderSettings deep = shallow;
    deep.depth = 4;
    expectMatchesReference(renderer, scene, shallow, 3000);
    expectMatchesReference(renderer, scene, deep, 3000);
    RenderResult a = renderer.render(shallow), b = renderer.render(deep);
    size_t differing = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
        differing += std::abs(a.rgba[i] - b.rgba[i]) + std::abs(a.rgba[i + 1] - b.rgba[i + 1]) > 1e-2f;
    EXPECT_GT(differing, size_t(500)) << "the mirrors' second and later reflections";
}

TEST_P(WhittedTest, TotalInternalReflectionInAGlassCubeMatchesTheReference) {
    Scene scene = glassCubeOnAFloor();
    Renderer renderer(*context_, scene);
    RenderSettings settings{80, 60, Shading::Whitted, Specular::Blinn};
    settings.depth = 4;
    expectMatchesReference(renderer, scene, settings, 2500);
    // The case is there: rays inside the sphere that refract no further.
    RenderResult result = renderer.render(settings, Renderer::Readback::ColourAndTriangleIds);
    const reference::MipChains chains = reference::mipChains(scene);
    size_t totallyReflected = 0;
    for (uint32_t y = 0; y < settings.height; ++y)
        for (uint32_t x = 0; x < settings.width; ++x) {
            reference::PixelExplanation px = reference::explainPixel(
                scene, chains, settings, false, x, y, result.triangleIds[size_t(y) * settings.width + x], false);
            for (size_t r = 1; r < px.rays.size(); ++r) {
                const reference::TracedRay& ray = px.rays[r];
                if (!ray.hit || ray.material != 0 || ray.depth >= settings.depth) continue;
                bool refracted = false;
                for (const reference::TracedRay& child : px.rays) refracted |= child.parent == int(r);
                totallyReflected += !refracted;
            }
        }
    EXPECT_GT(totallyReflected, size_t(30));
}

TEST_P(WhittedTest, AReflectiveFloorUnderAShadowingSpotMatchesTheReference) {
    Scene scene = reflectiveFloorUnderASpot();
    Renderer renderer(*context_, scene);
    expectMatchesReference(renderer, scene, RenderSettings{80, 60, Shading::Whitted}, 2500);
}

// Mesa 22.3's lavapipe ends a shader's loops after 65,535 iterations: a
// tree that may trace more rays than its budget is refused with the reason,
// before anything renders; elsewhere it renders.
TEST_P(WhittedTest, ADeepTreeRendersOrNamesTheDriversLimit) {
    Scene scene = glassSphereBeforeBoxes();  // glass reflects and refracts: 2 + 4 + ... + 1024 rays at depth 10
    Renderer renderer(*context_, scene);
    RenderSettings settings{48, 32, Shading::Whitted};
    settings.depth = 10;
    if (context_->quirks.maxShadowingLights > 0 && !context_->rayQueries) {
        try {
            renderer.render(settings);
            FAIL() << "a tree of 2046 rays was taken";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("--depth 10 traces up to 2046 rays a pixel"), std::string::npos) << e.what();
        }
        settings.depth = 3;  // 14 rays: within it
    }
    RenderResult result = renderer.render(settings);
    EXPECT_EQ(result.rgba.size(), size_t(4 * 48 * 32));
}

// Hand-worked: a perfect mirror (k_r 1, nothing else) under an orthographic
// camera shows, at every pixel, the emission of the quad behind the camera
// that its reflected rays meet: exactly, since nothing else adds.
TEST_P(WhittedTest, APerfectMirrorShowsAnEmissiveQuadsEmissionExactly) {
    const glm::vec3 emission(0.3f, 0.6f, 0.9f);
    Material perfect = emitter(glm::vec3(0.0f));
    perfect.reflect = glm::vec3(1.0f);
    SceneBuilder builder;
    builder.addModel(modelOf(makePlane(1)), placed({0.0f, 0.0f, 0.0f}, glm::vec3(3.0f), 90.0f), perfect);
    builder.addModel(modelOf(makePlane(1)), placed({0.0f, 0.0f, 8.0f}, glm::vec3(12.0f), -90.0f), emitter(emission));
    Scene scene = finished(builder, {0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, 0.0f}, {pointLight({1.0f, 1.0f, 3.0f}, glm::vec3(1.0f))});
    scene.camera.orthoHeight = 2.0f;
    RenderResult result = render(scene, RenderSettings{48, 32, Shading::Whitted});
    for (size_t i = 0; i < result.triangleIds.size(); ++i) {
        ASSERT_NE(result.triangleIds[i], 0u) << "the mirror fills the view";
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(result.rgba[4 * i + k], emission[k], 1e-6) << "pixel " << i;
    }
}

// Hand-worked: a glass slab (k_t 1, ior 1.5, nothing else) 2 thick before a
// backdrop whose left part emits A and right part B. A ray through the slab
// leaves it parallel to itself, moved sideways by Snell's law: inside, it
// runs at sin(t) = sin(i) / 1.5 to the normal. Where it meets the slab's
// side instead, it is beyond the critical angle there (cos <= 1/1.5 to the
// side's normal), and total internal reflection brings nothing: 0 exactly.
TEST_P(WhittedTest, AGlassSlabShiftsAnEdgeBySnellsLawAndTotalInternalReflectionBringsNothing) {
    const glm::vec3 left(1.0f, 0.8f, 0.6f), right(0.1f, 0.2f, 0.4f);
    const float edge = -1.5f, slabSide = 1.0f, front = 1.0f, back = -1.0f, backdrop = -2.5f;
    Material slab = emitter(glm::vec3(0.0f));
    slab.transmit = glm::vec3(1.0f);
    slab.ior = 1.5f;
    SceneBuilder builder;
    builder.addModel(modelOf(makeCube()), placed({-1.0f, 0.0f, 0.0f}, {2.0f, 3.0f, 1.0f}), slab);
    builder.addModel(modelOf(makePlane(1)), placed({-3.75f, 0.0f, backdrop}, {2.25f, 1.0f, 6.0f}, 90.0f), emitter(left));
    builder.addModel(modelOf(makePlane(1)), placed({2.25f, 0.0f, backdrop}, {3.75f, 1.0f, 6.0f}, 90.0f), emitter(right));
    Scene scene = finished(builder, {0.5f, 0.0f, 5.0f}, {0.5f, 0.0f, 0.0f}, {directionalLight({0, 0, -1}, glm::vec3(1.0f))});
    scene.camera.fovYDeg = 40.0f;
    RenderSettings settings{128, 96, Shading::Whitted};
    RenderResult result = render(scene, settings);
    CameraRays camera = cameraRays(scene.camera, settings.width, settings.height);
    size_t checked = 0, shifted = 0, totallyReflected = 0;
    for (uint32_t y = 0; y < settings.height; ++y)
        for (uint32_t x = 0; x < settings.width; ++x) {
            glm::dvec3 origin, d;
            pixelRay(camera, settings.width, settings.height, x, y, origin, d);
            const double run = d.x / -d.z;  // x travelled per unit of -z, outside the glass
            const double xFront = origin.x + run * (origin.z - front);
            glm::vec3 expected;
            const double margin = 0.02;
            if (xFront > slabSide + margin) {  // past the slab: the backdrop, straight
                const double xBackdrop = origin.x + run * (origin.z - backdrop);
                if (std::abs(xBackdrop - edge) < margin) continue;
                expected = xBackdrop < edge ? left : right;
            } else if (xFront < slabSide - margin) {
                const double horizontal = std::hypot(d.x, d.y);
                const double sinInside = horizontal / 1.5;
                const double tanInside = sinInside / std::sqrt(1.0 - sinInside * sinInside);
                const double xBack = xFront + (d.x / horizontal) * tanInside * (front - back);
                if (std::abs(xBack - slabSide) < margin) continue;
                if (xBack > slabSide) {
                    expected = glm::vec3(0.0f);
                    ++totallyReflected;
                } else {
                    const double xBackdrop = xBack + run * (back - backdrop);
                    const double straight = origin.x + run * (origin.z - backdrop);
                    if (std::abs(xBackdrop - edge) < margin) continue;
                    expected = xBackdrop < edge ? left : right;
                    shifted += (xBackdrop < edge) != (straight < edge);
                }
            } else {
                continue;
            }
            ++checked;
            const size_t i = size_t(y) * settings.width + x;
            for (int k = 0; k < 3; ++k)
                ASSERT_NEAR(result.rgba[4 * i + k], expected[k], 1e-5) << "pixel (" << x << ", " << y << ")";
        }
    EXPECT_GT(checked, size_t(10000));
    EXPECT_GT(shifted, size_t(50)) << "pixels where the slab moves the edge";
    EXPECT_GT(totallyReflected, size_t(50)) << "pixels whose ray meets the slab's side";
}

INSTANTIATE_TEST_SUITE_P(Rays, WhittedTest, kBothRayPaths, rayPathName);

}  // namespace
}  // namespace illum::test
