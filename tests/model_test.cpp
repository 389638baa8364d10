// CPU-only tests: the reference model against hand-worked values (so that
// the GPU comparison has a reference worth trusting), cameras, meshes, the
// scene-file parser and the image encoders.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "builtin_meshes.h"
#include "builtin_scenes.h"
#include "camera.h"
#include "errors.h"
#include "image_output.h"
#include "reference_model.h"
#include "scene_builder.h"
#include "scene_loader.h"
#include "test_scenes.h"

namespace illum::test {
namespace {

using reference::SpecularTerm;

TEST(ReferenceModel, RadialAttenuationAndRangeWindow) {
    Light l = pointLight({0, 0, 0}, {1, 1, 1}, {1.0f, 0.5f, 0.25f});
    EXPECT_DOUBLE_EQ(reference::radialAttenuation(l, 2.0), 1.0 / (1.0 + 1.0 + 1.0));
    l.range = 4.0f;
    double window = std::pow(1.0 - std::pow(0.5, 4.0), 2.0);  // (1 - (2/4)^4)^2
    EXPECT_DOUBLE_EQ(reference::radialAttenuation(l, 2.0), window / 3.0);
    EXPECT_DOUBLE_EQ(reference::radialAttenuation(l, 4.0), 0.0);
    EXPECT_DOUBLE_EQ(reference::radialAttenuation(l, 9.0), 0.0);
}

TEST(ReferenceModel, SpotConeAndExponent) {
    Light l = spotLight({0, 0, 0}, {0, -1, 0}, 30.0f, 2.0f, {1, 1, 1});
    EXPECT_DOUBLE_EQ(reference::angularAttenuation(l, {0, -1, 0}), 1.0);
    double c = std::cos(glm::radians(20.0));
    EXPECT_NEAR(reference::angularAttenuation(l, {std::sin(glm::radians(20.0)), -c, 0}), c * c, 1e-12);
    EXPECT_DOUBLE_EQ(reference::angularAttenuation(l, {std::sin(glm::radians(31.0)), -std::cos(glm::radians(31.0)), 0}), 0.0);
}

TEST(ReferenceModel, DiffuseAndBothSpecularTerms) {
    // N = +y, light at 45 degrees in the x-y plane, eye straight above.
    glm::dvec3 P(0.0), N(0, 1, 0), V(0, 1, 0);
    double r = std::sqrt(0.5);
    std::vector<Light> lights = {directionalLight({-1.0f, -1.0f, 0.0f}, {2.0f, 2.0f, 2.0f})};
    auto blinn = reference::lightSums(lights, P, N, V, 4.0, SpecularTerm::Blinn);
    EXPECT_NEAR(blinn.diffuse.x, 2.0 * r, 1e-7);
    // H = normalize(L + V), N.H = cos(22.5 degrees).
    EXPECT_NEAR(blinn.specular.x, 2.0 * std::pow(std::cos(glm::pi<double>() / 8.0), 4.0), 1e-6);
    // R = 2 (N.L) N - L = (-r, r, 0); V.R = r.
    auto phong = reference::lightSums(lights, P, N, V, 4.0, SpecularTerm::Phong);
    EXPECT_NEAR(phong.specular.x, 2.0 * std::pow(r, 4.0), 1e-6);
}

TEST(ReferenceModel, NoDiffuseNoSpecularWhenLightIsBehind) {
    std::vector<Light> lights = {directionalLight({0.0f, 1.0f, 0.0f}, {1, 1, 1})};
    for (SpecularTerm t : {SpecularTerm::Blinn, SpecularTerm::Phong}) {
        auto sums = reference::lightSums(lights, glm::dvec3(0), {0, 1, 0}, {0, 1, 0}, 1.0, t);
        EXPECT_EQ(sums.diffuse, glm::dvec3(0.0));
        EXPECT_EQ(sums.specular, glm::dvec3(0.0));
    }
}

TEST(ReferenceModel, EmissionAmbientAndSums) {
    Material m = testMaterial({0.5f, 0.5f, 0.5f}, {0.25f, 0.25f, 0.25f}, 1.0f, {0.5f, 0.5f, 0.5f}, {0.125f, 0, 0});
    reference::LightSums sums{{1.0, 2.0, 0.0}, {4.0, 0.0, 0.0}};
    glm::dvec3 I = reference::intensity(m, {0.5, 0.5, 0.5}, sums);
    EXPECT_DOUBLE_EQ(I.x, 0.125 + 0.25 + 0.5 + 1.0);
    EXPECT_DOUBLE_EQ(I.y, 0.25 + 1.0);
    EXPECT_DOUBLE_EQ(I.z, 0.25);
}

TEST(Camera, PixelRaysMatchTheProjection) {
    Camera camera;
    camera.eye = {1, 2, 5};
    camera.target = {0, 0, 0};
    for (float ortho : {0.0f, 3.0f}) {
        camera.orthoHeight = ortho;
        CameraRays rays = cameraRays(camera, 40, 30);
        glm::dvec3 origin, direction;
        pixelRay(rays, 40, 30, 7, 21, origin, direction);
        glm::dvec4 clip = rays.viewProjection * glm::dvec4(origin + 3.0 * direction, 1.0);
        EXPECT_NEAR((clip.x / clip.w * 0.5 + 0.5) * 40, 7.5, 1e-9);
        EXPECT_NEAR((clip.y / clip.w * 0.5 + 0.5) * 30, 21.5, 1e-9);
    }
}

// The extent in normalised device coordinates of the scene's vertices seen
// by `camera` in a width x height view: the largest |x| and the largest |y|.
glm::dvec2 ndcExtent(const Camera& camera, const Scene& scene, uint32_t width, uint32_t height) {
    glm::dmat4 viewProjection = cameraRays(camera, width, height).viewProjection;
    glm::dvec2 extent(0.0);
    for (const Vertex& v : scene.vertices) {
        glm::dvec4 clip = viewProjection * glm::dvec4(glm::dvec3(v.position), 1.0);
        extent = glm::max(extent, glm::abs(glm::dvec2(clip) / clip.w));
    }
    return extent;
}

// A scene of the eight corners of a box (the fit reads only the vertices).
Scene boxCorners(const Bounds& box) {
    Scene scene;
    scene.bounds = box;
    for (int corner = 0; corner < 8; ++corner) {
        Vertex v;
        v.position = {(corner & 1) ? box.max.x : box.min.x, (corner & 2) ? box.max.y : box.min.y,
                      (corner & 4) ? box.max.z : box.min.z};
        scene.vertices.push_back(v);
    }
    return scene;
}

// A fitted camera frames the vertices in a view of any shape, tall ones
// included, once fittedToView has refitted it to that view: they span 90%
// of the width or the height, whichever they fill first, centred.
TEST(Camera, FittedCameraFramesTheVerticesInAnyViewShape) {
    for (Bounds box : {Bounds{{-1.0f, 0.0f, -0.5f}, {2.0f, 1.0f, 0.5f}}, Bounds{{0.0f, -3.0f, 2.0f}, {0.5f, 3.0f, 9.0f}}}) {
        Scene scene = boxCorners(box);
        for (uint32_t width : {30u, 50u, 100u, 178u, 300u}) {
            SCOPED_TRACE(std::to_string(width) + " wide, box from z " + std::to_string(box.min.z));
            Camera camera = fittedToView(fitCamera(scene), scene, width, 100);
            glm::dvec2 extent = ndcExtent(camera, scene, width, 100);
            EXPECT_NEAR(std::max(extent.x, extent.y), 0.9, 1e-5);
            EXPECT_LE(std::min(extent.x, extent.y), 0.9 + 1e-5);
            // Centred: the vertices reach as far left as right, and as far up as down.
            glm::dmat4 viewProjection = cameraRays(camera, width, 100).viewProjection;
            glm::dvec2 low(HUGE_VAL), high(-HUGE_VAL);
            for (const Vertex& v : scene.vertices) {
                glm::dvec4 clip = viewProjection * glm::dvec4(glm::dvec3(v.position), 1.0);
                low = glm::min(low, glm::dvec2(clip) / clip.w);
                high = glm::max(high, glm::dvec2(clip) / clip.w);
            }
            EXPECT_NEAR(low.x + high.x, 0.0, 1e-5);
            EXPECT_NEAR(low.y + high.y, 0.0, 1e-5);
            // From the front, 10 degrees above.
            glm::dvec3 view = glm::normalize(glm::dvec3(camera.target - camera.eye));
            EXPECT_NEAR(view.x, 0.0, 1e-6);
            EXPECT_NEAR(std::asin(-view.y), glm::radians(10.0), 1e-6);
            EXPECT_GT(camera.nearPlane, 0.0f);
        }
    }
    Scene scene = boxCorners({{-1.0f, 0.0f, -0.5f}, {2.0f, 1.0f, 0.5f}});
    EXPECT_GT(ndcExtent(fitCamera(scene), scene, 30, 100).x, 1.0);  // fitted for a square view, cut off in a tall one
    Camera own;
    own.eye = {0.0f, 0.0f, 9.0f};
    EXPECT_EQ(fittedToView(own, scene, 30, 100).eye, own.eye);  // a camera that was not fitted stays
    Scene empty;
    EXPECT_TRUE(fitCamera(empty).fitted);  // no vertices: the bounding sphere's fit
}

TEST(Meshes, BuiltinsAreClosedUnitAndFaceOutward) {
    for (const char* spec : {"builtin:sphere?segments=12&rings=8", "builtin:cube", "builtin:torus", "builtin:plane?subdivisions=3"}) {
        Model model = builtinMesh(spec);
        const MeshPart& part = model.parts.at(0);
        ASSERT_EQ(part.indices.size() % 3, 0u) << spec;
        for (const glm::vec3& n : part.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f) << spec;
        // Each face's winding agrees with its vertex normals (counter-clockwise outside).
        for (size_t i = 0; i < part.indices.size(); i += 3) {
            const glm::vec3 &a = part.positions[part.indices[i]], &b = part.positions[part.indices[i + 1]],
                            &c = part.positions[part.indices[i + 2]];
            glm::vec3 face = glm::cross(b - a, c - a);
            if (glm::length(face) < 1e-6f) continue;  // the sphere's degenerate pole triangles
            glm::vec3 n = part.normals[part.indices[i]] + part.normals[part.indices[i + 1]] + part.normals[part.indices[i + 2]];
            EXPECT_GT(glm::dot(face, n), 0.0f) << spec << " face " << i / 3;
        }
    }
    EXPECT_EQ(builtinMesh("builtin:plane?subdivisions=1").parts[0].indices.size(), 6u);
}

TEST(Meshes, BadBuiltinSpecsAreErrors) {
    EXPECT_THROW(builtinMesh("builtin:teapot"), Error);
    EXPECT_THROW(builtinMesh("builtin:sphere?segments=2"), Error);
    EXPECT_THROW(builtinMesh("builtin:sphere?segments=x"), Error);
    EXPECT_THROW(builtinMesh("builtin:sphere?sides=8"), Error);
    EXPECT_THROW(builtinMesh("builtin:plane?subdivisions"), Error);
}

TEST(Meshes, MirroredTransformKeepsFacingAndNormalsFollow) {
    MeshPart part = makeCube();
    transformPart(part, glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 2.0f, 1.0f)));
    for (size_t i = 0; i < part.indices.size(); i += 3) {
        const glm::vec3 &a = part.positions[part.indices[i]], &b = part.positions[part.indices[i + 1]],
                        &c = part.positions[part.indices[i + 2]];
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), part.normals[part.indices[i]]), 0.0f);
    }
}

TEST(Meshes, AveragedFaceNormals) {
    // Two faces meeting at a right angle along the x axis.
    std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}};
    std::vector<uint32_t> indices = {0, 1, 2, 0, 1, 3};  // normals +y and +z
    std::vector<glm::vec3> n = averagedFaceNormals(positions, indices);
    EXPECT_NEAR(n[0].y, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(n[0].z, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(n[1].y, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(n[2].y, 1.0f, 1e-6f);
    EXPECT_NEAR(n[3].z, 1.0f, 1e-6f);
}

TEST(SceneFile, ParsesASceneWithEachLightType) {
    const char* text = R"({
      "camera": {"eye": [0,1,5], "target": [0,0,0], "up": [0,1,0], "fov_y_deg": 45, "near": 0.1, "far": 100},
      "ambient": [0.1, 0.1, 0.1],
      "background": [0, 0, 0],
      "objects": [
        {"mesh": "builtin:sphere?segments=12&rings=8", "translate": [1,0,0], "rotate_deg": [0,30,0], "scale": [1,1,1],
         "material": {"ka": [0.2,0.2,0.2], "kd": [0.8,0.1,0.1], "ks": [1,1,1], "ns": 32, "emission": [0,0,0]}},
        {"mesh": "builtin:plane"}
      ],
      "lights": [
        {"type": "point", "position": [2,3,2], "intensity": [1,1,1], "attenuation": [1,0,0.05], "range": 0},
        {"type": "spot", "position": [0,4,0], "direction": [0,-1,0], "cutoff_deg": 30, "exponent": 8, "intensity": [1,0.9,0.8], "attenuation": [1,0,0]},
        {"type": "directional", "direction": [-1,-1,-1], "intensity": [0.3,0.3,0.3]}
      ]
    })";
    Scene scene = parseSceneJson(text, "example.json");
    EXPECT_EQ(scene.triangleCount(), size_t(12 * 8 * 2 + 2));
    ASSERT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.lights[1].type, LightType::Spot);
    EXPECT_FLOAT_EQ(scene.lights[1].cutoffDeg, 30.0f);
    EXPECT_NEAR(glm::length(scene.lights[2].direction), 1.0f, 1e-6f);
    EXPECT_FLOAT_EQ(scene.materials[0].kd.r, 0.8f);
    EXPECT_NEAR(scene.bounds.max.x, 2.0f, 0.05f);  // the sphere moved by +1 in x
}

TEST(SceneFile, OrthographicCameraAndDefaults) {
    Scene scene = parseSceneJson(R"({"camera": {"eye": [0,0,5], "ortho_height": 3}, "objects": [{"mesh": "builtin:cube"}]})", "o.json");
    EXPECT_FLOAT_EQ(scene.camera.orthoHeight, 3.0f);
    ASSERT_EQ(scene.lights.size(), 1u);  // the default light
    EXPECT_EQ(scene.lights[0].type, LightType::Directional);
}

// double_sided sets the sides of the object's materials, and only its own;
// without it, a built-in mesh is single-sided (glTF's default).
TEST(SceneFile, DoubleSidedIsPerObject) {
    Scene scene = parseSceneJson(R"({"objects": [{"mesh": "builtin:cube", "double_sided": true},
                                                 {"mesh": "builtin:plane", "material": {"kd": [1,0,0]}},
                                                 {"mesh": "builtin:plane", "double_sided": false}]})",
                                 "sides.json");
    size_t cube = builtinMesh("builtin:cube").parts[0].positions.size();
    auto doubleSided = [&](size_t vertex) { return scene.materials[scene.vertices[vertex].material].doubleSided; };
    EXPECT_TRUE(doubleSided(0));
    EXPECT_TRUE(doubleSided(cube - 1));
    EXPECT_FALSE(doubleSided(cube));  // the second object, its material given
    EXPECT_FALSE(doubleSided(scene.vertices.size() - 1));
}

// A light casts shadows where its file says so; --shadows on or off decides for all.
TEST(SceneFile, LightsCastShadowsAsTheFileOrTheFlagSays) {
    Scene scene = parseSceneJson(R"({"objects": [{"mesh": "builtin:cube"}],
                                     "lights": [{"type": "point", "position": [0,3,0], "shadows": true},
                                                {"type": "directional"}]})",
                                 "shadows.json");
    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_TRUE(scene.lights[0].shadows);
    EXPECT_FALSE(scene.lights[1].shadows);
    auto flags = [](const std::vector<Light>& lights) { return std::vector<bool>{lights[0].shadows, lights[1].shadows}; };
    EXPECT_EQ(flags(withShadows(scene.lights, ShadowChoice::Scene)), (std::vector<bool>{true, false}));
    EXPECT_EQ(flags(withShadows(scene.lights, ShadowChoice::On)), (std::vector<bool>{true, true}));
    EXPECT_EQ(flags(withShadows(scene.lights, ShadowChoice::Off)), (std::vector<bool>{false, false}));
}

TEST(SceneFile, ErrorsNameTheFileAndTheKey) {
    struct Case {
        const char* text;
        const char* expected;
    } cases[] = {
        {R"({"objects": [], "colour": 1})", "bad.json: unknown key 'colour'"},
        {R"({"objects": [{"mesh": "builtin:cube", "material": {"kx": [1,1,1]}}]})", "bad.json: objects[0].material: unknown key 'kx'"},
        {R"({"objects": [{"mesh": "builtin:cube", "material": {"ns": -1}}]})", "objects[0].material.ns: must be >= 0"},
        {R"({"objects": [], "lights": [{"type": "spot", "cutoff_deg": 95}]})", "lights[0].cutoff_deg: must be in (0, 90]"},
        {R"({"objects": [], "lights": [{"type": "spot", "exponent": -2}]})", "lights[0].exponent: must be >= 0"},
        {R"({"objects": [], "lights": [{"type": "directional", "direction": [0,0,0]}]})", "must not be a zero vector"},
        {R"({"objects": [], "lights": [{"type": "area"}]})", "unknown light type 'area'"},
        {R"({"objects": [], "lights": [{"type": "point", "attenuation": [0,0,0]}]})", "must not be all zero"},
        {R"({"objects": [{"mesh": "builtin:cube", "scale": [1,0,1]}]})", "objects[0].scale: must not be zero"},
        {R"({"objects": [{"mesh": "missing.gltf"}]})", "missing.gltf: no such file"},
        {R"({"objects": [{"mesh": "builtin:cone"}]})", "unknown built-in mesh 'cone'"},
        {R"({"objects": [{"mesh": 3}]})", "objects[0].mesh: must be a string"},
        {R"({"objects": [{"mesh": "builtin:cube", "double_sided": 1}]})", "bad.json: objects[0].double_sided: must be true or false"},
        {R"({"camera": {"eye": [0,0,0], "target": [0,0,0]}, "objects": []})", "eye and target must differ"},
        {R"({"camera": {"ortho_height": -1}, "objects": []})", "camera.ortho_height: must be > 0"},
        {R"({"ambient": [1, 2], "objects": []})", "ambient: must be an array of 3 numbers"},
        {R"({"objects": {}})", "'objects' must be an array"},
        {R"({"objects": [})", "bad.json: malformed JSON"},
        {R"([1, 2])", "bad.json: must be an object"},
    };
    for (const Case& c : cases) {
        try {
            parseSceneJson(c.text, "bad.json");
            ADD_FAILURE() << "no error for " << c.text;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "not one line: " << e.what();
        }
    }
}

TEST(SceneFile, ProceduralLightsAreDeterministic) {
    Scene a = builtinScene("builtin:default"), b = builtinScene("builtin:default");
    addProceduralLights(a, 100, 42);
    addProceduralLights(b, 100, 42);
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (size_t i = 0; i < a.lights.size(); ++i) EXPECT_EQ(a.lights[i].position, b.lights[i].position);
    Scene c = builtinScene("builtin:default");
    addProceduralLights(c, 100, 43);
    EXPECT_NE(c.lights.back().position, a.lights.back().position);
    // Inside the scene's bounds, widened a little.
    for (size_t i = 3; i < a.lights.size(); ++i) {
        EXPECT_GE(a.lights[i].position.x, a.bounds.min.x - 1.0f);
        EXPECT_LE(a.lights[i].position.x, a.bounds.max.x + 1.0f);
    }
}

// The Khronos PBR Neutral specification (KhronosGroup/ToneMapping, PBR_Neutral/README.md):
// its guarantees, and values worked by hand from its equations.
TEST(ToneMapping, KhronosPbrNeutralKeepsItsGuarantees) {
    auto expectNear = [](glm::dvec3 got, glm::dvec3 want, const char* what) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-9) << what << " channel " << c;
    };
    // Every channel in [0.08, 0.8]: the colour less F90 = 0.04, exactly.
    expectNear(khronosPbrNeutral({0.5, 0.2, 0.08}), {0.46, 0.16, 0.04}, "base colour");
    expectNear(khronosPbrNeutral({0.8, 0.8, 0.8}), {0.76, 0.76, 0.76}, "the compression's start");
    // Dark: f = x - x^2 / (4 F90) = 0.04 - 0.0016 / 0.16 = 0.03.
    expectNear(khronosPbrNeutral({0.04, 0.04, 0.04}), {0.01, 0.01, 0.01}, "dark grey");
    expectNear(khronosPbrNeutral({0.0, 0.0, 0.0}), {0.0, 0.0, 0.0}, "black");
    // White: p = 0.96, p_n = 1 - 0.24^2 / 0.44 = 0.8690909..., and a grey maps to p_n.
    expectNear(khronosPbrNeutral({1.0, 1.0, 1.0}), glm::dvec3(1.0 - 0.0576 / 0.44), "white");
    // (2, 1, 0.5): f = 0.04, p = 1.96, p_n = 1 - 0.0576 / 1.44 = 0.96, g = 1 / 1.15;
    // out = (c - f) (p_n / p) g + p_n (1 - g).
    const double g = 1.0 / 1.15, scale = 0.96 / 1.96 * g, white = 0.96 * (1.0 - g);
    expectNear(khronosPbrNeutral({2.0, 1.0, 0.5}), {1.96 * scale + white, 0.96 * scale + white, 0.46 * scale + white},
               "orange");
    // No hue shift: the result stays in the plane of the colour and white;
    // the brightest channel stays the brightest, however strong (EmissiveStrengthTest's blue).
    for (double strength : {1.0, 4.0, 16.0, 256.0, 1e6}) {
        glm::dvec3 in = strength * glm::dvec3(0.1, 0.3, 1.0), out = khronosPbrNeutral(in);
        EXPECT_NEAR(glm::dot(glm::cross(in, glm::dvec3(1.0)), out), 0.0, 1e-9 * strength) << strength;
        EXPECT_GT(out.b, out.g) << strength;
        EXPECT_GT(out.g, out.r) << strength;
        EXPECT_LE(out.b, 1.0) << strength;
        EXPECT_GE(out.r, 0.0) << strength;
    }
    // Monotonic and continuous along the grey axis, through both branches' joins (0.08 and 0.8).
    double previous = -1.0;
    for (double v = 0.0; v <= 4.0; v += 1.0 / 1024.0) {
        double out = khronosPbrNeutral(glm::dvec3(v)).r;
        EXPECT_GT(out, previous) << v;
        if (previous >= 0.0) {
            EXPECT_LT(out - previous, 1.0 / 1024.0 + 1e-12) << v;
        }
        previous = out;
    }
    // Negative and NaN channels count as 0.
    expectNear(khronosPbrNeutral({-1.0, std::nan(""), 0.5}), khronosPbrNeutral({0.0, 0.0, 0.5}), "negative, NaN");
}

TEST(ToneMapping, ExposureScalesBeforeTheMap) {
    EXPECT_EQ(toneMapped({0.25, 0.5, 3.0}, Tone{ToneMap::Clip, 1.0}), glm::dvec3(0.5, 1.0, 6.0));
    EXPECT_EQ(toneMapped({0.25, 0.5, 3.0}, Tone{ToneMap::Clip, -2.0}), glm::dvec3(0.0625, 0.125, 0.75));
    EXPECT_EQ(toneMapped({0.3, 0.6, 0.9}, Tone{ToneMap::Neutral, 1.0}), khronosPbrNeutral({0.6, 1.2, 1.8}));
    EXPECT_TRUE(Tone{}.identity());
    EXPECT_EQ(ToneChoice{}.resolved(true).map, ToneMap::Neutral);
    EXPECT_EQ(ToneChoice{}.resolved(false).map, ToneMap::Clip);
    EXPECT_EQ((ToneChoice{ToneMap::Clip, 0.5}.resolved(true).map), ToneMap::Clip);
}

TEST(ImageOutput, EncodingsAndAtomicWrite) {
    EXPECT_EQ(encodeChannel(0.5f, Encoding::Linear), 128);
    EXPECT_EQ(encodeChannel(0.5f, Encoding::Srgb), 188);  // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354
    EXPECT_EQ(encodeChannel(2.0f, Encoding::Srgb), 255);
    EXPECT_EQ(encodeChannel(-1.0f, Encoding::Linear), 0);
    std::string dir = testing::TempDir();
    std::string pfm = dir + "/illum_test.pfm";
    std::vector<float> rgba = {0.25f, 2.5f, -1.0f, 1.0f, 1.0f, 0.0f, 0.5f, 1.0f};
    writeImage(pfm, 1, 2, rgba, Encoding::Srgb);
    uint32_t w, h;
    std::vector<float> rgb;
    ASSERT_TRUE(readPfm(pfm, w, h, rgb));
    EXPECT_EQ(w, 1u);
    EXPECT_EQ(h, 2u);
    EXPECT_EQ(rgb, (std::vector<float>{0.25f, 2.5f, -1.0f, 1.0f, 0.0f, 0.5f}));
    // A PNG takes the tone; a PFM the linear sum whatever the tone.
    std::string mapped = dir + "/illum_tone.pfm";
    writeImage(mapped, 1, 2, rgba, Encoding::Srgb, Tone{ToneMap::Neutral, 3.0});
    ASSERT_TRUE(readPfm(mapped, w, h, rgb));
    EXPECT_EQ(rgb, (std::vector<float>{0.25f, 2.5f, -1.0f, 1.0f, 0.0f, 0.5f}));
    EXPECT_THROW(writeImage(dir + "/x.bmp", 1, 1, rgba, Encoding::Srgb), Error);
    EXPECT_THROW(writeImage(dir + "/no/such/dir/x.png", 1, 1, rgba, Encoding::Srgb), Error);
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace illum::test
