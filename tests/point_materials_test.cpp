// Flat and Gouraud take the material inputs that enter the model
// nonlinearly, n_s and the (n_s + 2) / 8 of k_s, from the roughness texture
// at the points where they evaluate it, a face's centroid or a vertex
// (docs/design.md, "Textures at the points"): so a uniform texture renders
// as its factor would in every method, and a varying one matches the CPU
// reference, which follows the same rule.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "explain.h"
#include "gpu_test.h"
#include "material_mapping.h"
#include "reference_pixel.h"
#include "reference_render.h"
#include "test_scenes.h"

namespace illum::test {
namespace {

class PointMaterialsTest : public GpuTest {};

// Gold, metallic 1 (docs/gltf.md's F0 for a metal is its base colour).
Material gold(float roughness) {
    Material m;
    m.kind = MaterialKind::MetallicRoughness;
    m.baseColor = {1.0f, 0.766f, 0.336f};
    m.metallic = 1.0f;
    m.roughness = roughness;
    return m;
}

// One gold sphere under a point light and a dim fill, seen from the front.
// `roughnessTexture`: its metallic-roughness texture (B metallic, G
// roughness, RGBA8 with R in the low byte), or none.
Scene goldSphere(float roughnessFactor, std::optional<Texture> roughnessTexture) {
    Model model = modelOf(makeSphere(24, 12));
    Material m = gold(roughnessFactor);
    if (roughnessTexture) {
        model.textures.push_back(*roughnessTexture);
        m.metallicRoughnessTexture.index = 0;
    }
    model.materials = {m};
    model.parts[0].material = 0;
    Scene scene = sceneOf(model);
    scene.camera.eye = {0.0f, 0.6f, 3.2f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.ambient = glm::vec3(0.05f);
    scene.lights = {pointLight({1.5f, 2.0f, 2.5f}, {1.2f, 1.2f, 1.2f}), directionalLight({0.5f, -0.3f, -1.0f}, glm::vec3(0.2f))};
    return scene;
}

// 8-bit PSNR of two renders' colours, clipped to [0, 1], over every pixel.
double psnr(const std::vector<float>& a, const std::vector<float>& b) {
    double squares = 0.0;
    size_t channels = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        if (i % 4 == 3) continue;
        double d = 255.0 * (std::clamp(double(a[i]), 0.0, 1.0) - std::clamp(double(b[i]), 0.0, 1.0));
        squares += d * d;
        ++channels;
    }
    return squares == 0.0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 * double(channels) / squares);
}

// The two spheres: roughness factor 1 times a uniform texture of
// roughness 77/255, and factor 77/255 without a texture, are the same
// material. Under the old rule (flat and Gouraud ignored the roughness
// texture) flat rendered them 14.4 dB apart and Gouraud 14.6 dB.
TEST_F(PointMaterialsTest, AUniformRoughnessTextureRendersAsItsFactorInEveryMethod) {
    Texture uniform{2, 2, std::vector<uint32_t>(4, 0xffff4d00u)};  // B 255 (metallic 1), G 77
    Scene textured = goldSphere(1.0f, uniform), plain = goldSphere(77.0f / 255.0f, std::nullopt);
    Scene rough = goldSphere(1.0f, std::nullopt);  // the factor alone, as the old rule read the textured one
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (Specular specular : {Specular::Blinn, Specular::Phong}) {
            SCOPED_TRACE(std::string(nameOf(kShadingNames, shading)) + " " + std::string(nameOf(kSpecularNames, specular)));
            RenderSettings settings{160, 120, shading, specular};
            RenderResult a = render(textured, settings), b = render(plain, settings);
            double decibels = psnr(a.rgba, b.rgba);
            std::printf("[ spheres  ] %s, %s: %.1f dB\n", shadingName(shading),
                        std::string(nameOf(kSpecularNames, specular)).c_str(), decibels);
            EXPECT_GE(decibels, 50.0);
            // The two roughnesses do differ there, so the comparison above can fail.
            EXPECT_LT(psnr(a.rgba, render(rough, settings).rgba), 30.0);
        }
}

// A roughness that varies across the sphere, from mirror-like to matte, in
// flat and Gouraud against the reference evaluated by the same rule.
TEST_F(PointMaterialsTest, AVaryingRoughnessTextureMatchesTheReferenceAtThePoints) {
    Texture gradient{16, 1, {}};
    for (uint32_t x = 0; x < 16; ++x) gradient.texels.push_back(0xffff0000u | ((20u + 14u * x) << 8));  // G 20 to 230
    Scene scene = goldSphere(1.0f, gradient);
    Renderer renderer(*context_, scene);
    for (Shading shading : {Shading::Flat, Shading::Gouraud})
        for (Specular specular : {Specular::Blinn, Specular::Phong}) {
            SCOPED_TRACE(std::string(nameOf(kShadingNames, shading)) + " " + std::string(nameOf(kSpecularNames, specular)));
            expectRenderMatchesReference(renderer, scene, RenderSettings{160, 120, shading, specular}, 5000, 1e-3);
        }
    // The texture matters there: the factor alone renders a different picture.
    Scene factorOnly = scene;
    factorOnly.materials[0].metallicRoughnessTexture.index = -1;
    for (Shading shading : {Shading::Flat, Shading::Gouraud}) {
        RenderSettings settings{160, 120, shading, Specular::Blinn};
        EXPECT_LT(psnr(render(scene, settings).rgba, render(factorOnly, settings).rgba), 30.0)
            << shadingName(shading);
    }
}

// explain names, at each Gouraud vertex and at flat's centroid, the n_s and
// k_s it used and the texel it read; both follow from the roughness there.
TEST_F(PointMaterialsTest, ExplainPrintsEachPointsShininessAndTexel) {
    Texture gradient{16, 1, {}};
    for (uint32_t x = 0; x < 16; ++x) gradient.texels.push_back(0xffff0000u | ((20u + 14u * x) << 8));
    Scene scene = goldSphere(0.9f, gradient);
    for (Shading shading : {Shading::Flat, Shading::Gouraud}) {
        SCOPED_TRACE(shadingName(shading));
        RenderSettings settings{160, 120, shading, Specular::Blinn};
        RenderResult result = render(scene, settings);
        const uint32_t x = 80, y = 60;
        ExplainedPixel p;
        p.x = x, p.y = y, p.settings = settings;
        size_t i = size_t(y) * settings.width + x;
        ASSERT_NE(result.triangleIds[i], 0u);
        p.model = reference::explainPixel(scene, reference::mipChains(scene), settings, true, x, y, result.triangleIds[i], true);
        ASSERT_EQ(p.model.evaluations.size(), shading == Shading::Flat ? 1u : 3u);
        std::string text = explanationText(scene, p);
        nlohmann::json doc = explanationJson(scene, p);
        for (size_t k = 0; k < p.model.evaluations.size(); ++k) {
            const reference::Evaluation& e = p.model.evaluations[k];
            ASSERT_TRUE(e.texel.has_value());
            double ns = shininessForRoughness(double(0.9f) * e.texel->value.g);
            EXPECT_NEAR(e.material.c.ns, ns, 1e-9);
            EXPECT_NEAR(e.specularScale, (ns + 2.0) / 8.0, 1e-12);
            EXPECT_NEAR(e.material.c.ks.r, 1.0 * (ns + 2.0) / 8.0, 1e-9);  // gold's F0.r is 1
            EXPECT_NE(text.find("n_s " + std::to_string(ns).substr(0, 4)), std::string::npos) << text;
            const nlohmann::json& evaluation = doc["evaluations"][k];
            EXPECT_NEAR(evaluation["ns"].get<double>(), ns, 1e-6);
            EXPECT_EQ(evaluation["texel"]["texture"], 0);
        }
        EXPECT_NE(text.find("from texture 0's roughness"), std::string::npos) << text;
        EXPECT_NE(text.find(shading == Shading::Flat ? "over the face" : "over its fan"), std::string::npos) << text;
    }
}

}  // namespace
}  // namespace illum::test
