// glTF loading: the shared real-world models (when ../shared/gltf exists),
// and broken files, each of which must give its own clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "errors.h"
#include "gltf_files.h"
#include "gltf_loader.h"
#include "gpu_test.h"
#include "reference_render.h"
#include "scene_builder.h"
#include "scene_loader.h"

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

class SharedModels : public GpuTest {};

TEST_F(SharedModels, EveryModelLoadsAndRendersInAllThreeMethods) {
    SKIP_WITHOUT_SHARED();
    std::vector<std::string> models = sharedModels();
    EXPECT_GE(models.size(), size_t(15));
    for (const std::string& path : models) {
        SCOPED_TRACE(path);
        Scene scene;
        ASSERT_NO_THROW(scene = loadScene(path));
        EXPECT_GT(scene.triangleCount(), size_t(0));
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
