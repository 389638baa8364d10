// glTF loading: the shared real-world models (when ../shared/gltf exists),
// and broken files, each of which must give its own clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

#include "errors.h"
#include "gltf_files.h"
#include "gltf_loader.h"
#include "gpu_test.h"
#include "material_mapping.h"
#include "reference_render.h"
#include "scene_builder.h"
#include "scene_loader.h"
#include "shared_types.h"
#include "test_tiers.h"

namespace illum::test {
namespace {

namespace fs = std::filesystem;

std::string sharedGltf() { return ILLUM_SHARED_DIR "/gltf"; }

// Every .gltf and .glb under ../shared/gltf.
std::vector<std::string> sharedModels() {
    std::vector<std::string> models;
    std::error_code ec;
    if (!fs::is_directory(sharedGltf(), ec)) return models;
    for (const auto& entry : fs::recursive_directory_iterator(sharedGltf())) {
        std::string ext = entry.path().extension().string();
        if (ext == ".gltf" || ext == ".glb") models.push_back(entry.path().string());
    }
    std::sort(models.begin(), models.end());
    return models;
}

#define SKIP_WITHOUT_SHARED()                                                                     \
    if (!fs::is_directory(sharedGltf())) GTEST_SKIP() << sharedGltf() << " is not there: skipped"

class SharedModels : public GpuTest {
protected:
    static void rendersInAllThreeMethods(const std::string& path);
};

// Each model loads, is seen by its camera, and renders finite pixels in all
// three methods, Phong's equal to the reference.
void SharedModels::rendersInAllThreeMethods(const std::string& path) {
    SCOPED_TRACE(path);
    Scene scene;
    ASSERT_NO_THROW(scene = loadScene(path));
    EXPECT_GT(scene.triangleCount(), size_t(0));
    // As the commands show it: a fitted camera refitted to the view.
    scene.camera = fittedToView(scene.camera, scene, 48, 32);
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        RenderSettings settings{48, 32, shading, Specular::Blinn};
        RenderResult result = render(scene, settings);
        size_t covered = std::count_if(result.triangleIds.begin(), result.triangleIds.end(), [](uint32_t id) { return id; });
        EXPECT_GT(covered, size_t(20)) << "the fitted or given camera should see the model";
        for (float v : result.rgba) ASSERT_TRUE(std::isfinite(v));
        if (shading == Shading::Phong) {
            Comparison c = compareWithReference(scene, settings, result);
            EXPECT_LE(c.maxError, 1e-3) << c.describe();
        }
    }
}

// The full tier's test (tests/README.md, "Tiers").
TEST_F(SharedModels, EveryModelLoadsAndRendersInAllThreeMethods) {
    SKIP_WITHOUT_SHARED();
    std::vector<std::string> models = sharedModels();
    EXPECT_GE(models.size(), size_t(15));
    for (const std::string& path : models) rendersInAllThreeMethods(path);
}

// The quick tier's sample of it: every 7th model from an offset chosen by
// the seed (test_tiers.h), and every binary .glb, the one container the
// others do not go through.
TEST_F(SharedModels, SampledModelsLoadAndRenderInAllThreeMethods) {
    SKIP_WITHOUT_SHARED();
    std::vector<std::string> models = sharedModels();
    ASSERT_GE(models.size(), size_t(15));
    constexpr size_t kEvery = 7;
    size_t offset = sweepSeed() % kEvery, tried = 0;
    for (size_t i = 0; i < models.size(); ++i) {
        if (i % kEvery != offset && fs::path(models[i]).extension() != ".glb") continue;
        rendersInAllThreeMethods(models[i]);
        ++tried;
    }
    std::printf("shared models: %zu of %zu tried (every %zuth from seed %u, and each .glb)\n", tried, models.size(),
                kEvery, sweepSeed());
}

TEST_F(SharedModels, ModelWithoutNormalsGetsAveragedFaceNormals) {
    SKIP_WITHOUT_SHARED();
    Model model = loadGltf(sharedGltf() + "/Duck-NoNormals/glTF/Duck.gltf");
    ASSERT_FALSE(model.parts.empty());
    EXPECT_TRUE(model.parts[0].normals.empty());
    Scene scene = sceneFromModel(model);
    std::vector<glm::vec3> expected = averagedFaceNormals(model.parts[0].positions, model.parts[0].indices);
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(glm::dot(scene.vertices[i].normal, expected[i]), 1.0f, 1e-4f);

    // It shades like the original Duck (which has authored normals), not like flat.
    Scene original = loadScene(sharedGltf() + "/Duck/glTF/Duck.gltf");
    original.environment = nullptr;  // as sceneFromModel leaves `scene`: the room is loadScene's default
    RenderSettings settings{96, 72, Shading::Phong, Specular::Blinn};
    RenderResult a = render(scene, settings), b = render(original, settings);
    double difference = 0.0;
    size_t both = 0;
    for (size_t i = 0; i < a.triangleIds.size(); ++i)
        if (a.triangleIds[i] && b.triangleIds[i]) {
            ++both;
            for (int k = 0; k < 3; ++k) difference += std::abs(a.rgba[4 * i + k] - b.rgba[4 * i + k]);
        }
    ASSERT_GT(both, size_t(200));
    EXPECT_LT(difference / (3.0 * both), 0.05);
    Comparison c = compareWithReference(scene, settings, a);
    EXPECT_LE(c.maxError, 1e-3) << c.describe();
}

// glTF's sample of every alpha mode: each material's mode, cutoff and sides
// as the file gives them, and the note that blending is stochastic.
TEST_F(SharedModels, AlphaBlendModeTestReadsEveryAlphaMode) {
    SKIP_WITHOUT_SHARED();
    Model model = loadGltf(sharedGltf() + "/AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf");
    ASSERT_EQ(model.materials.size(), 6u);  // MatBed, MatBlend, MatCutoff25, MatCutoff75, MatCutoffDefault, MatOpaque
    const AlphaMode modes[] = {AlphaMode::Opaque, AlphaMode::Blend, AlphaMode::Mask, AlphaMode::Mask, AlphaMode::Mask, AlphaMode::Opaque};
    const float cutoffs[] = {0.5f, 0.5f, 0.25f, 0.75f, 0.5f, 0.5f};
    for (size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(model.materials[i].alphaMode, modes[i]) << "material " << i;
        EXPECT_FLOAT_EQ(model.materials[i].alphaCutoff, cutoffs[i]) << "material " << i;
        EXPECT_EQ(model.materials[i].doubleSided, i != 0) << "material " << i;
    }
    ASSERT_EQ(model.notes.size(), 1u);
    EXPECT_NE(model.notes[0].find("stochastic transparency"), std::string::npos) << model.notes[0];
}

// MeshPrimitiveModes draws one shape in each of glTF's seven modes: all
// seven points, every segment of its LINES, LINE_LOOP and LINE_STRIP, and
// each of its three triangle shapes show in the fitted view.
TEST_F(SharedModels, MeshPrimitiveModesShowsItsSevenShapes) {
    SKIP_WITHOUT_SHARED();
    Scene scene = loadScene(sharedGltf() + "/MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf");
    EXPECT_EQ(scene.points.size(), 7u);
    EXPECT_EQ(scene.lines.size(), 6u + 7u + 6u);  // LINES' 12 indices, the loop's 7 closed, the strip's 7
    for (const std::string& note : scene.notes) EXPECT_EQ(note.find("points"), std::string::npos) << note;
    RenderSettings settings{320, 240, Shading::Phong, Specular::Blinn};
    scene.camera = fittedToView(scene.camera, scene, settings.width, settings.height);
    RenderResult result = render(scene, settings);
    std::set<uint32_t> points, lines, triangleShapes;
    for (uint32_t id : result.triangleIds) {
        if (id & ILLUM_ID_POINT) points.insert(id);
        else if (id & ILLUM_ID_LINE) lines.insert(id);
        else if (id) triangleShapes.insert(uint32_t(scene.vertices[scene.indices[3 * size_t(id - 1)]].position.x + 3.0f) / 2);
    }
    EXPECT_EQ(points.size(), 7u);
    EXPECT_EQ(lines.size(), 19u);
    EXPECT_EQ(triangleShapes, (std::set<uint32_t>{0, 1, 2}));  // x near -2, 0 and 2
    Comparison c = compareWithReference(scene, settings, result);
    EXPECT_EQ(c.badIds, 0u) << c.describe();
    EXPECT_LE(c.maxError, 1e-3) << c.describe();
}

// The fitted camera frames a model as glTF viewers do: from the front, the
// model spanning at least 85% of the image's width or height (the fit aims
// at 90%), centred, and nowhere cut off, in a wide view and a tall one.
TEST_F(SharedModels, FittedCameraFramesEachModelInWideAndTallViews) {
    SKIP_WITHOUT_SHARED();
    for (const char* model : {"Fox/glTF/Fox.gltf", "Duck/glTF/Duck.gltf", "DamagedHelmet/glTF/DamagedHelmet.gltf",
                              "Avocado/glTF/Avocado.gltf", "WaterBottle/glTF/WaterBottle.gltf"}) {
        Scene scene = loadScene(sharedGltf() + "/" + model, {"fit", std::nullopt});
        Renderer renderer(*context_, scene);
        for (glm::uvec2 size : {glm::uvec2(160, 120), glm::uvec2(90, 160)}) {
            SCOPED_TRACE(std::string(model) + " at " + std::to_string(size.x) + "x" + std::to_string(size.y));
            renderer.setCamera(fittedToView(scene.camera, scene, size.x, size.y));
            RenderResult result = renderer.render(RenderSettings{size.x, size.y, Shading::Flat, Specular::Blinn},
                                                  Renderer::Readback::ColourAndTriangleIds);
            glm::uvec2 low(size), high(0);
            for (uint32_t y = 0; y < size.y; ++y)
                for (uint32_t x = 0; x < size.x; ++x)
                    if (result.triangleIds[size_t(y) * size.x + x]) {
                        low = glm::min(low, glm::uvec2(x, y));
                        high = glm::max(high, glm::uvec2(x, y));
                    }
            ASSERT_LE(low.x, high.x) << "the model is not in view";
            glm::dvec2 span = glm::dvec2(high - low + 1u) / glm::dvec2(size);
            EXPECT_GE(std::max(span.x, span.y), 0.85) << "spans " << span.x << " of the width, " << span.y << " of the height";
            EXPECT_GT(low.x, 0u);
            EXPECT_GT(low.y, 0u);
            EXPECT_LT(high.x, size.x - 1);
            EXPECT_LT(high.y, size.y - 1);
            // Centred, to a pixel or two either way.
            EXPECT_NEAR(double(low.x) + double(high.x), double(size.x - 1), 3.0);
            EXPECT_NEAR(double(low.y) + double(high.y), double(size.y - 1), 3.0);
        }
    }
}

TEST_F(SharedModels, LightsPunctualGivesItsThreeLights) {
    SKIP_WITHOUT_SHARED();
    Scene scene = loadScene(sharedGltf() + "/Duck-LightsPunctual/glTF/Duck.gltf");
    ASSERT_EQ(scene.lights.size(), 3u);
    int point = 0, spot = 0, directional = 0;
    for (const Light& l : scene.lights) {
        point += l.type == LightType::Point;
        spot += l.type == LightType::Spot;
        directional += l.type == LightType::Directional;
    }
    EXPECT_EQ(point, 1);
    EXPECT_EQ(spot, 1);
    EXPECT_EQ(directional, 1);
    // The light nodes are scene roots: positions as written, directions along each node's -z.
    for (const Light& l : scene.lights) {
        if (l.type == LightType::Point) {
            EXPECT_NEAR(l.position.y, 2.0f, 1e-5f);
            EXPECT_NEAR(l.intensity.g, 0.85f * 20.0f / float(M_PI), 1e-5f);  // glTF's colour x intensity / pi
        }
        if (l.type == LightType::Directional) {
            EXPECT_NEAR(l.intensity.r, 2.0f / float(M_PI), 1e-6f);
        }
        if (l.type == LightType::Spot) {
            EXPECT_NEAR(l.direction.y, -1.0f, 1e-5f);  // -z turned -90 degrees about x
        }
    }
    RenderSettings settings{64, 48, Shading::Phong, Specular::Phong};
    RenderResult result = render(scene, settings);
    Comparison c = compareWithReference(scene, settings, result);
    EXPECT_LE(c.maxError, 1e-3) << c.describe();
    // Each light changes the image: drop one, the pixels differ.
    for (size_t drop = 0; drop < 3; ++drop) {
        Scene fewer = scene;
        fewer.lights.erase(fewer.lights.begin() + long(drop));
        RenderResult r = render(fewer, settings);
        EXPECT_NE(r.rgba, result.rgba) << "light " << drop << " has no effect";
    }
}

TEST(GltfLoader, ValidTriangleInAllContainers) {
    std::string dir = testing::TempDir() + "/gltf_valid";
    fs::create_directories(dir);
    Model gltf = loadGltf(writeGltf(dir, "triangle", triangleGltf()));
    ASSERT_EQ(gltf.parts.size(), 1u);
    EXPECT_EQ(gltf.parts[0].indices, (std::vector<uint32_t>{0, 1, 2}));
    writeBytes(dir + "/triangle.glb", glbBytes(triangleGltf()));
    Model glb = loadGltf(dir + "/triangle.glb");
    EXPECT_EQ(glb.parts[0].positions, gltf.parts[0].positions);
}

// Every attribute encoding illum reads, in one triangle: quantized positions
// and normals (KHR_mesh_quantization), sparse TEXCOORD_0, normalised
// TEXCOORD_1 and COLOR_0; and a material with both sets, a texture
// transform, a sampler, emissive strength, and an optional extension illum
// ignores.
TEST(GltfLoader, ReadsEveryAttributeEncodingAndMaterialExtension) {
    using nlohmann::json;
    TriangleGltf t = triangleGltf();
    json& attributes = t.json["meshes"][0]["primitives"][0]["attributes"];
    attributes["POSITION"] = addAccessor(t, bytesOf<int16_t>({0, 0, 0, 32767, 0, 0, 0, -32767, 0, 0}),
                                         {{"componentType", 5122}, {"normalized", true}, {"count", 3}, {"type", "VEC3"}});
    attributes["NORMAL"] = addAccessor(t, bytesOf<int8_t>({0, 0, 127, 0, 0, 127, 0, 0, -127, 0, 0, 0}),
                                       {{"componentType", 5120}, {"normalized", true}, {"count", 3}, {"type", "VEC3"},
                                        {"byteOffset", 0}});
    t.json["bufferViews"].back()["byteStride"] = 4;
    addSparseTexcoords(t, {1, 2}, {1.0f, 0.0f, 0.0f, 1.0f});
    attributes["TEXCOORD_1"] = addAccessor(t, bytesOf<uint8_t>({0, 255, 255, 0, 51, 102, 0, 0}),
                                           {{"componentType", 5121}, {"normalized", true}, {"count", 3}, {"type", "VEC2"}});
    attributes["COLOR_0"] = addAccessor(t, bytesOf<uint16_t>({65535, 0, 0, 65535, 0, 65535, 0, 65535, 0, 0, 65535, 0}),
                                        {{"componentType", 5123}, {"normalized", true}, {"count", 3}, {"type", "VEC4"}});
    json transform = {{"offset", {0.5, 0.0}}, {"rotation", 0.5}, {"scale", {2.0, 3.0}}, {"texCoord", 0}};
    json material = {
        {"pbrMetallicRoughness",
         {{"baseColorTexture", {{"index", 0}, {"texCoord", 1}, {"extensions", {{"KHR_texture_transform", transform}}}}},
          {"metallicRoughnessTexture", {{"index", 0}, {"texCoord", 1}}}}},
        {"emissiveFactor", {0.5, 0.25, 1.0}},
        {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}}};
    t.json["materials"] = json::array({material, json{{"extensions", {{"KHR_materials_unlit", json::object()}}}}});
    t.json["textures"] = json::array({json{{"source", 0}, {"sampler", 0}}});
    t.json["samplers"] = json::array({json{{"wrapS", 33648}, {"wrapT", 33071}, {"magFilter", 9728}}});
    t.json["images"] = json::array({json{{"uri", std::string("data:image/png;base64,") + kOnePixelPng}}});
    t.json["meshes"][0]["primitives"][0]["material"] = 0;
    t.json["extensionsUsed"] = {"KHR_mesh_quantization", "KHR_texture_transform", "KHR_materials_emissive_strength",
                                "KHR_materials_unlit", "EXT_illum_test_optional"};
    t.json["extensionsRequired"] = {"KHR_mesh_quantization", "KHR_texture_transform", "KHR_materials_unlit"};
    std::string dir = testing::TempDir() + "/gltf_encodings";
    fs::create_directories(dir);
    Model model = loadGltf(writeGltf(dir, "encodings", t));

    ASSERT_EQ(model.parts.size(), 1u);
    const MeshPart& part = model.parts[0];
    EXPECT_EQ(part.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, -1, 0}}));
    EXPECT_EQ(part.normals, (std::vector<glm::vec3>{{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}));  // 4 bytes apart (byteStride)
    EXPECT_EQ(part.texcoords, (std::vector<glm::vec2>{{0, 0}, {1, 0}, {0, 1}}));
    ASSERT_EQ(part.texcoords1.size(), 3u);
    EXPECT_NEAR(part.texcoords1[2].x, 0.2f, 1e-6f);
    EXPECT_NEAR(part.texcoords1[2].y, 0.4f, 1e-6f);
    EXPECT_EQ(part.colours, (std::vector<glm::vec4>{{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0}}));

    ASSERT_EQ(model.materials.size(), 2u);
    const Material& m = model.materials[0];
    EXPECT_EQ(m.kind, MaterialKind::MetallicRoughness);
    EXPECT_EQ(m.emission, glm::vec3(2.0f, 1.0f, 4.0f));
    EXPECT_EQ(m.baseColorTexture.texCoord, 0);  // the transform's override
    EXPECT_EQ(m.metallicRoughnessTexture.texCoord, 1);
    EXPECT_EQ(m.baseColorTexture.wrapU, Wrap::MirroredRepeat);
    EXPECT_EQ(m.baseColorTexture.wrapV, Wrap::ClampToEdge);
    EXPECT_TRUE(m.baseColorTexture.magnifyNearest);
    // uv' = T R S uv: (1, 0) -> (0.5 + 2 cos 0.5, -2 sin 0.5), (0, 1) -> (0.5 + 3 sin 0.5, 3 cos 0.5).
    glm::vec2 u = m.baseColorTexture.transform * glm::vec3(1, 0, 1), v = m.baseColorTexture.transform * glm::vec3(0, 1, 1);
    EXPECT_NEAR(u.x, 0.5f + 2.0f * std::cos(0.5f), 1e-6f);
    EXPECT_NEAR(u.y, -2.0f * std::sin(0.5f), 1e-6f);
    EXPECT_NEAR(v.x, 0.5f + 3.0f * std::sin(0.5f), 1e-6f);
    EXPECT_NEAR(v.y, 3.0f * std::cos(0.5f), 1e-6f);
    EXPECT_EQ(model.materials[1].kind, MaterialKind::Unlit);
    EXPECT_EQ(model.notes, (std::vector<std::string>{dir + "/encodings.gltf: ignores the optional extension EXT_illum_test_optional"}));
}

// --camera and --scene: a file with two scenes, the first placing cameras
// 'a' (index 0, at z = 5) and 'b' (index 1, at z = 7), the second none.
// Points and lines become strokes: loops closed, strips chained, in the
// node's place, in glTF's default material (white) where they name none;
// a material with textures gets a note that they are not read.
TEST(GltfLoader, PointsAndLinesBecomeStrokes) {
    TriangleGltf t = triangleGltf();
    nlohmann::json& primitives = t.json["meshes"][0]["primitives"];
    primitives.push_back({{"attributes", {{"POSITION", 0}}}, {"mode", 0}});
    primitives.push_back({{"attributes", {{"POSITION", 0}}}, {"mode", 2}, {"material", 0}});
    primitives.push_back({{"attributes", {{"POSITION", 0}}}, {"mode", 3}, {"indices", 1}});
    t.json["nodes"][0]["translation"] = {0.0, 0.0, 2.0};
    t.json["materials"] = nlohmann::json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    t.json["textures"] = nlohmann::json::array({{{"source", 0}}});
    t.json["images"] = nlohmann::json::array({{{"uri", std::string("data:image/png;base64,") + kOnePixelPng}}});
    std::string dir = testing::TempDir() + "/gltf_strokes";
    fs::create_directories(dir);
    std::string path = writeGltf(dir, "strokes", t);
    Model model = loadGltf(path);
    ASSERT_EQ(model.parts.size(), 1u);
    ASSERT_EQ(model.strokes.size(), 3u);
    EXPECT_EQ(model.strokes[0].kind, StrokeKind::Points);
    EXPECT_EQ(model.strokes[0].indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(model.strokes[1].kind, StrokeKind::Lines);
    EXPECT_EQ(model.strokes[1].indices, (std::vector<uint32_t>{0, 1, 1, 2, 2, 0}));
    EXPECT_EQ(model.strokes[2].indices, (std::vector<uint32_t>{0, 1, 1, 2}));
    EXPECT_EQ(model.strokes[0].positions[1], glm::vec3(1.0f, 0.0f, 2.0f));
    EXPECT_EQ(model.strokes[1].material, 0);
    ASSERT_EQ(model.strokes[0].material, 1);  // glTF's default material, made for them
    EXPECT_EQ(strokeColour(model.materials[1]), glm::vec3(1.0f));
    ASSERT_EQ(model.notes.size(), 1u);
    EXPECT_EQ(model.notes[0], path + ": draws points and lines in their material's factors and COLOR_0, without its textures");

    Scene scene = sceneFromModel(model);
    EXPECT_EQ(scene.points.size(), 3u);
    EXPECT_EQ(scene.lines.size(), 5u);
    EXPECT_EQ(scene.vertices.size(), 3u + 3u + 2u * 5u);  // each point and segment end a vertex of its own
    EXPECT_EQ(scene.vertices[scene.lines[0] + 1].position, glm::vec3(1.0f, 0.0f, 2.0f));
}

TEST(GltfLoader, CamerasAndScenesAreChosenByIndexOrName) {
    using nlohmann::json;
    TriangleGltf t = triangleGltf();
    json perspective = {{"yfov", 0.8}, {"znear", 0.1}};
    t.json["cameras"] = json::array({json{{"type", "perspective"}, {"name", "a"}, {"perspective", perspective}},
                                     json{{"type", "perspective"}, {"name", "b"}, {"perspective", perspective}}});
    t.json["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 5}}});
    t.json["nodes"].push_back({{"camera", 1}, {"translation", {0, 0, 7}}});
    t.json["scenes"] = json::array({json{{"nodes", {0, 1, 2}}}, json{{"nodes", json::array({0})}}});
    std::string dir = testing::TempDir() + "/gltf_cameras";
    fs::create_directories(dir);
    std::string path = writeGltf(dir, "cameras", t);

    auto eyeZ = [&](SceneOptions options) { return loadScene(path, options).camera.eye.z; };
    EXPECT_FLOAT_EQ(eyeZ({}), 5.0f);  // the first placed
    EXPECT_FLOAT_EQ(eyeZ({"1", std::nullopt}), 7.0f);
    EXPECT_FLOAT_EQ(eyeZ({"b", std::nullopt}), 7.0f);
    Scene fitted = loadScene(path, {"fit", std::nullopt});
    EXPECT_EQ(fitted.camera.eye, fitCamera(fitted).eye);
    EXPECT_EQ(loadScene(path, {"", 1u}).camera.eye, fitted.camera.eye);  // scene 1 places no camera

    auto error = [&](SceneOptions options) {
        try {
            loadScene(path, options);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error({"2", std::nullopt}),
              path + ": --camera 2: no camera of that index is placed in the scene (placed: 0 'a', 1 'b')");
    EXPECT_EQ(error({"c", std::nullopt}),
              path + ": --camera c: no camera of that name is placed in the scene (placed: 0 'a', 1 'b')");
    EXPECT_EQ(error({"a", 1u}), path + ": --camera a: the scene places no camera to choose (use fit, or leave --camera out)");
    EXPECT_EQ(error({"", 2u}), path + ": --scene 2: the file has 2 scene(s)");
    EXPECT_EQ(error({"", 0u}), "no error");
    // A scene file: fit replaces its own camera; a glTF object's camera can be chosen by name.
    std::string sceneFile = dir + "/scene.json";
    std::ofstream(sceneFile) << R"({"camera": {"eye": [0, 0, 9], "target": [0, 0, 0]}, "objects": [{"mesh": "cameras.gltf"}]})";
    EXPECT_FLOAT_EQ(loadScene(sceneFile).camera.eye.z, 9.0f);
    EXPECT_FLOAT_EQ(loadScene(sceneFile, {"b", std::nullopt}).camera.eye.z, 7.0f);
    EXPECT_EQ(loadScene(sceneFile, {"fit", std::nullopt}).camera.eye, fitted.camera.eye);
    EXPECT_EQ(loadScene("builtin:default", {"fit", std::nullopt}).camera.eye,
              fitCamera(loadScene("builtin:default")).eye);
}

// The three quads of VertexColours-Generated (float, normalised byte and
// normalised short COLOR_0) get the same colours, and render as the reference.
TEST_F(SharedModels, VertexColoursInEveryEncodingLookTheSame) {
    SKIP_WITHOUT_SHARED();
    std::string path = sharedGltf() + "/VertexColours-Generated/glTF/VertexColours.gltf";
    Model model = loadGltf(path);
    ASSERT_EQ(model.parts.size(), 3u);
    for (const MeshPart& part : model.parts) {
        ASSERT_EQ(part.colours.size(), model.parts[0].colours.size());
        for (size_t i = 0; i < part.colours.size(); ++i)
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(part.colours[i][k], model.parts[0].colours[i][k], 1.0f / 255.0f);
    }
    Scene scene = loadScene(path);
    RenderSettings settings{96, 48, Shading::Gouraud, Specular::Blinn};
    RenderResult result = render(scene, settings);
    Comparison c = compareWithReference(scene, settings, result);
    EXPECT_LE(c.maxError, 1e-3) << c.describe();
}

// One defect each; every one must be an Error naming the file, with its own message.
TEST(GltfLoader, BrokenFilesGiveClearErrors) {
    std::string dir = testing::TempDir() + "/gltf_broken";
    for (const BrokenGltf& c : brokenGltfFiles(dir)) {
        const std::string& path = c.path;
        try {
            loadGltf(path);
            ADD_FAILURE() << c.name << ": no error";
        } catch (const Error& e) {
            std::string message = e.what();
            EXPECT_EQ(message.rfind(path, 0), 0u) << c.name << ": does not start with the file: " << message;
            EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << c.name << ": not one line";
        }
    }
}

}  // namespace
}  // namespace illum::test
