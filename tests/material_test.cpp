// glTF's metallic-roughness materials on the model (docs/gltf.md): the
// mapping against glTF's own BRDF, generated tangents, and the per-pixel
// inputs (textures, both TEXCOORD sets, texture transforms, samplers, vertex
// colours, occlusion, normal maps, unlit) against the CPU reference in every
// method.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "camera.h"
#include "colour_encoding.h"
#include "gpu_test.h"
#include "gpu_types.h"
#include "material_mapping.h"
#include "mipmaps.h"
#include "model.h"
#include "reference_render.h"
#include "test_scenes.h"
#include "test_tiers.h"

namespace illum::test {
namespace {

class MaterialTest : public GpuTest {
protected:
    static void perPixelInputsMatchTheReference(Sweep kind);
};

// glTF 2.0's BRDF (its Appendix B, the implementation it gives): Lambert
// diffuse and a GGX lobe with the height-correlated Smith term, mixed by
// Schlick's Fresnel. Returns the radiance pi f (N.L) for an irradiance of pi,
// which is what the model computes for a light of I_l = 1 (docs/gltf.md).
glm::dvec3 gltfRadiance(glm::dvec3 base, double metallic, double roughness, glm::dvec3 N, glm::dvec3 L, glm::dvec3 V) {
    double NdotL = glm::dot(N, L), NdotV = std::max(glm::dot(N, V), 1e-4);
    if (NdotL <= 0.0) return glm::dvec3(0.0);
    glm::dvec3 H = glm::normalize(L + V);
    double NdotH = std::max(glm::dot(N, H), 0.0), VdotH = std::max(glm::dot(V, H), 0.0);
    double alpha = std::max(roughness * roughness, 1e-4), a2 = alpha * alpha;
    glm::dvec3 f0 = glm::mix(glm::dvec3(0.04), base, metallic);
    glm::dvec3 F = f0 + (1.0 - f0) * std::pow(1.0 - VdotH, 5.0);
    double D = a2 / (M_PI * std::pow(NdotH * NdotH * (a2 - 1.0) + 1.0, 2.0));
    double visibility = 0.5 / (NdotL * std::sqrt(NdotV * NdotV * (1.0 - a2) + a2) +
                               NdotV * std::sqrt(NdotL * NdotL * (1.0 - a2) + a2));
    glm::dvec3 diffuse = (1.0 - F) * base * (1.0 - metallic) / M_PI;
    return M_PI * (diffuse + F * D * visibility) * NdotL;
}

Material metallicRoughness(glm::vec3 base, float metallic, float roughness) {
    Material m;
    m.kind = MaterialKind::MetallicRoughness;
    m.baseColor = base;
    m.metallic = metallic;
    m.roughness = roughness;
    return m;
}

// Whitted's terms of a glTF material: k_r = F0 (1 - roughness)^2, k_t the
// transmission times the base colour, the ior as given.
TEST(MaterialMapping, WhittedsTermsByHand) {
    const glm::dvec3 base(0.8, 0.6, 0.2);
    PhongCoefficients metal = metallicRoughnessCoefficients(base, 1.0, 0.5, 1.0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(metal.kr[k], base[k] * 0.25, 1e-12);
    EXPECT_EQ(metal.kt, glm::dvec3(0.0));
    PhongCoefficients rough = metallicRoughnessCoefficients(base, 0.0, 1.0, 1.0);
    EXPECT_EQ(rough.kr, glm::dvec3(0.0));
    PhongCoefficients glass = metallicRoughnessCoefficients(base, 0.0, 0.0, 1.0, 0.75, 1.33);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(glass.kr[k], kDielectricF0, 1e-12);
        EXPECT_NEAR(glass.kt[k], 0.75 * base[k], 1e-12);
    }
    EXPECT_DOUBLE_EQ(glass.ior, 1.33);
}

TEST(MaterialMapping, HandWorkedCoefficients) {
    glm::dvec3 base(0.5, 0.25, 1.0);
    // A rough dielectric: n_s 1 (2 / 1 - 2, clamped), k_s = 0.04 * 3 / 8.
    PhongCoefficients rough = metallicRoughnessCoefficients(base, 0.0, 1.0, 1.0);
    EXPECT_DOUBLE_EQ(rough.ns, 1.0);
    EXPECT_NEAR(rough.ks.r, 0.015, 1e-12);
    EXPECT_NEAR(rough.kd.g, 0.25, 1e-12);
    EXPECT_NEAR(rough.ka.g, 0.25 * 0.96 + 0.04, 1e-12);
    // A metal of roughness 0.5: alpha 0.25, n_s = 2 / 0.0625 - 2 = 30, k_s = base * 32 / 8.
    PhongCoefficients metal = metallicRoughnessCoefficients(base, 1.0, 0.5, 0.5);
    EXPECT_NEAR(metal.ns, 30.0, 1e-9);
    EXPECT_NEAR(metal.ks.b, 4.0, 1e-9);
    EXPECT_NEAR(metal.kd.b, 0.0, 1e-12);
    EXPECT_NEAR(metal.ka.r, 0.25, 1e-12);  // base * occlusion
    // Smooth ends at the cap.
    EXPECT_DOUBLE_EQ(shininessForRoughness(0.0), 2048.0);
}

// A row of dielectric and a row of metal spheres, roughness across, under one
// directional light, seen orthographically. Each sphere's mean colour is
// compared with glTF's BRDF evaluated on the exact sphere at the same
// pixels. Tolerances, per channel: 10% on the dielectrics (diffuse-dominated;
// measured within 4%), 20% on the metals (measured 3% to 19% low: GGX's long
// tails hold more than the Blinn-Phong lobe of the same peak; docs/gltf.md).
// Roughness 0 and 0.1 are left out: glTF's lobe there is narrower than a
// pixel, so neither mean means much.
TEST_F(MaterialTest, MetalRoughnessSpheresMatchGltfsBrdf) {
    const std::vector<float> roughnesses = {0.2f, 0.35f, 0.5f, 0.75f, 1.0f};
    const glm::vec3 base(0.9f, 0.6f, 0.3f);
    const float spacing = 2.5f;
    SceneBuilder builder;
    std::vector<glm::vec3> centres;
    std::vector<Material> materials;
    for (int row = 0; row < 2; ++row)
        for (size_t column = 0; column < roughnesses.size(); ++column) {
            glm::vec3 centre(spacing * float(column), -spacing * float(row), 0.0f);
            Material m = metallicRoughness(base, float(row), roughnesses[column]);
            builder.addModel(modelOf(makeSphere(96, 48)), glm::translate(glm::mat4(1.0f), centre), m);
            centres.push_back(centre);
            materials.push_back(m);
        }
    Scene scene;
    builder.finish(scene);
    glm::vec3 middle = (centres.front() + centres.back()) * 0.5f;
    scene.camera.eye = middle + glm::vec3(0.0f, 0.0f, 10.0f);
    scene.camera.target = middle;
    scene.camera.orthoHeight = 2.0f * spacing;
    scene.ambient = glm::vec3(0.0f);
    glm::dvec3 L = glm::normalize(glm::dvec3(0.4, 0.5, 1.0));  // towards the light
    scene.lights = {directionalLight(-glm::vec3(L), glm::vec3(1.0f))};

    RenderSettings settings{400, 160, Shading::Phong, Specular::Blinn};
    RenderResult result = render(scene, settings);
    CameraRays camera = cameraRays(scene.camera, settings.width, settings.height);
    std::vector<glm::dvec3> gpuSum(centres.size(), glm::dvec3(0.0)), gltfSum(centres.size(), glm::dvec3(0.0));
    std::vector<size_t> pixels(centres.size(), 0);
    for (uint32_t y = 0; y < settings.height; ++y)
        for (uint32_t x = 0; x < settings.width; ++x) {
            size_t i = size_t(y) * settings.width + x;
            if (!result.triangleIds[i]) continue;
            glm::dvec3 origin, direction;
            pixelRay(camera, settings.width, settings.height, x, y, origin, direction);
            for (size_t s = 0; s < centres.size(); ++s) {
                glm::dvec3 toCentre = glm::dvec3(centres[s]) - origin;
                double along = glm::dot(toCentre, direction);
                double miss2 = glm::dot(toCentre, toCentre) - along * along;
                if (miss2 >= 0.98) continue;  // off this sphere, or on its tessellated rim
                glm::dvec3 P = origin + direction * (along - std::sqrt(1.0 - miss2));
                glm::dvec3 N = glm::normalize(P - glm::dvec3(centres[s]));
                // V as the model has it: towards the eye's position, also under an orthographic camera.
                glm::dvec3 V = glm::normalize(glm::dvec3(scene.camera.eye) - P);
                const Material& m = materials[s];
                gltfSum[s] += gltfRadiance(glm::dvec3(m.baseColor), m.metallic, m.roughness, N, L, V);
                gpuSum[s] += glm::dvec3(result.rgba[4 * i], result.rgba[4 * i + 1], result.rgba[4 * i + 2]);
                ++pixels[s];
            }
        }
    for (size_t s = 0; s < centres.size(); ++s) {
        SCOPED_TRACE("metallic " + std::to_string(materials[s].metallic) + ", roughness " +
                     std::to_string(materials[s].roughness));
        ASSERT_GT(pixels[s], size_t(2000));
        glm::dvec3 gpu = gpuSum[s] / double(pixels[s]), gltf = gltfSum[s] / double(pixels[s]);
        double tolerance = materials[s].metallic > 0.5f ? 0.20 : 0.10;
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(gpu[k] / gltf[k], 1.0, tolerance) << "channel " << k << ": illum " << gpu[k] << ", glTF " << gltf[k];
        std::printf("[ sphere   ] metallic %.0f roughness %.2f: illum / glTF = %.3f %.3f %.3f\n", materials[s].metallic,
                    materials[s].roughness, gpu.r / gltf.r, gpu.g / gltf.g, gpu.b / gltf.b);
    }
}

// A quad in the xy plane, facing +z, with glTF's texture coordinates (v down
// the image, so up the quad): the tangent is +x, and the bitangent (+y, the
// normal map's green) is cross(N, T), so w = 1. Mirrored in u, the tangent
// turns to -x and w to -1; a mirroring transform flips w back.
TEST(Tangents, GeneratedAlongTheTextureDirections) {
    std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    std::vector<glm::vec3> normals(4, glm::vec3(0, 0, 1));
    std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
    std::vector<glm::vec2> uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    for (const glm::vec4& t : generatedTangents(positions, normals, uvs, indices)) EXPECT_EQ(t, glm::vec4(1, 0, 0, 1));
    std::vector<glm::vec2> mirrored = {{1, 1}, {0, 1}, {0, 0}, {1, 0}};
    MeshPart part;
    part.positions = positions;
    part.normals = normals;
    part.indices = indices;
    part.tangents = generatedTangents(positions, normals, mirrored, indices);
    for (const glm::vec4& t : part.tangents) EXPECT_EQ(t, glm::vec4(-1, 0, 0, -1));
    transformPart(part, glm::scale(glm::mat4(1.0f), glm::vec3(-2.0f, 1.0f, 1.0f)));
    for (const glm::vec4& t : part.tangents) EXPECT_EQ(t, glm::vec4(1, 0, 0, 1));
    // A face without texture-space directions still gets a unit tangent perpendicular to N.
    for (const glm::vec4& t : generatedTangents(positions, normals, std::vector<glm::vec2>(4), indices)) {
        EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-6f);
        EXPECT_NEAR(t.z, 0.0f, 1e-6f);
    }
}

// Level 1 of a 2 x 2 colour texture is the mean in linear light, encoded
// again: black and white give sRGB(0.5) = 188, not 128. A data texture's
// mean is plain (128). An odd edge averages what there is.
TEST(Mipmaps, LevelsAverageInLinearLightForColour) {
    Texture t{2, 2, {0xff000000u, 0xffffffffu, 0xffffffffu, 0xff000000u}};
    std::vector<Texture> colour = mipChain(t, true), data = mipChain(t, false);
    ASSERT_EQ(colour.size(), 2u);
    EXPECT_EQ(colour[1].width, 1u);
    EXPECT_EQ(colour[1].texels[0], 0xffbcbcbcu);
    EXPECT_EQ(data[1].texels[0], 0xff808080u);
    Texture odd{3, 1, {0xff000000u, 0xff0000ffu, 0xffffffffu}};
    std::vector<Texture> chain = mipChain(odd, false);
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_EQ(chain[1].width, 1u);
    EXPECT_EQ(chain[1].texels[0], 0xff000080u);  // texels 0 and 1: R (255 + 0) / 2, rounded
}

// The chain written back to back (where the GPU buffer's bytes go) is
// mipChain's levels, texel for texel, where textureLayout says they start,
// for colour and data, odd and even sizes, wide and tall.
TEST(Mipmaps, AChainWrittenBackToBackIsTheLevelsOneAfterAnother) {
    for (auto [width, height] : {std::pair{5u, 3u}, std::pair{8u, 8u}, std::pair{1u, 7u}, std::pair{1u, 1u}})
        for (bool srgb : {true, false}) {
            Texture t{width, height, {}};
            for (uint32_t i = 0; i < width * height; ++i) t.texels.push_back(0x9e3779b9u * (i + 1));
            const std::vector<Texture> levels = mipChain(t, srgb);
            std::vector<uint32_t> expected;
            for (const Texture& level : levels) expected.insert(expected.end(), level.texels.begin(), level.texels.end());
            const TextureLayout layout = textureLayout({t});
            ASSERT_EQ(layout.texels, expected.size()) << width << "x" << height;
            ASSERT_EQ(layout.infos.size(), levels.size()) << width << "x" << height;
            for (size_t i = 0, start = 0; i < levels.size(); start += levels[i].texels.size(), ++i)
                EXPECT_EQ(layout.infos[i].offsetSize, glm::uvec4(start, levels[i].width, levels[i].height, levels.size()));
            std::vector<uint32_t> written(expected.size() + 1, 0xdeadbeefu);  // one past the end, untouched
            writeMipChain(t, srgb, written.data());
            EXPECT_EQ(written.back(), 0xdeadbeefu) << width << "x" << height;
            written.pop_back();
            EXPECT_EQ(written, expected) << width << "x" << height << (srgb ? " colour" : " data");
        }
}

// A black and white checker of 64 x 64 texels, `cell` texels a square,
// repeated `repeats` times across a 40 x 40 floor, white (k_d 1, no k_a or
// k_s) under a light from straight above, seen from `eye`.
Scene checkerFloor(uint32_t cell, float repeats, glm::vec3 eye, glm::vec3 target) {
    Texture checker{64, 64, {}};
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x)
            checker.texels.push_back(((x / cell + y / cell) % 2) ? 0xffffffffu : 0xff000000u);
    Model model = modelOf(makePlane(1));
    for (glm::vec2& uv : model.parts[0].texcoords) uv *= repeats;
    model.textures.push_back(checker);
    Material m = testMaterial({1.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 0.0f}, 1.0f, {0.0f, 0.0f, 0.0f});
    m.baseColorTexture.index = 0;
    model.materials.push_back(m);
    model.parts[0].material = 0;
    Scene scene = sceneOf(model, glm::scale(glm::mat4(1.0f), glm::vec3(20.0f)));
    scene.camera.eye = eye;
    scene.camera.target = target;
    scene.camera.farPlane = 100.0f;
    scene.ambient = glm::vec3(0.0f);
    scene.lights = {directionalLight({0, -1, 0}, {1, 1, 1})};
    return scene;
}

// A checker floor seen towards the horizon, every filter: against the
// reference in all three methods, and, with mipmaps, the far rows are near
// the checker's mean rather than moire.
TEST_F(MaterialTest, MipmapsFollowTheFootprintAndRemoveMoire) {
    Scene scene = checkerFloor(4, 8.0f, {0.0f, 1.0f, 20.0f}, {0.0f, 0.0f, 0.0f});
    auto farRowSpread = [](const RenderResult& r) {  // mean absolute deviation of the top covered rows
        std::vector<float> values;
        for (uint32_t y = 0; y < r.height / 2; ++y)
            for (uint32_t x = 0; x < r.width; ++x)
                if (r.triangleIds[size_t(y) * r.width + x]) values.push_back(r.rgba[4 * (size_t(y) * r.width + x)]);
        double mean = 0.0, spread = 0.0;
        for (float v : values) mean += v;
        mean /= double(values.size());
        for (float v : values) spread += std::abs(v - mean);
        return values.size() > 100 ? spread / double(values.size()) : -1.0;
    };
    double spread[3] = {0, 0, 0};
    for (MipFilter mipmaps : {MipFilter::None, MipFilter::Nearest, MipFilter::Linear})
        for (bool nearest : {false, true})
            for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
                SCOPED_TRACE("mip filter " + std::to_string(int(mipmaps)) + (nearest ? ", nearest" : ", bilinear") +
                             ", " + std::string(nameOf(kShadingNames, shading)));
                scene.materials[0].baseColorTexture.mipmaps = mipmaps;
                scene.materials[0].baseColorTexture.minifyNearest = nearest;
                RenderSettings settings{96, 64, shading, Specular::Blinn};
                RenderResult result = render(scene, settings);
                Comparison c = compareWithReference(scene, settings, result);
                EXPECT_GT(c.covered, size_t(1500));
                if (mipmaps == MipFilter::Linear && !nearest) {
                    EXPECT_LE(c.maxError, 2e-3) << c.describe();
                } else {
                    // The nearest level, and the nearest texel, jump where float and double
                    // disagree on which side of a boundary a pixel is: 2% of pixels may.
                    EXPECT_LE(c.pixelsOff, c.covered / 50) << c.describe();
                }
                if (shading == Shading::Phong && !nearest) spread[int(mipmaps)] = farRowSpread(result);
            }
    EXPECT_GT(spread[0], 0.0);
    EXPECT_LT(spread[2], spread[0] / 3.0) << "trilinear " << spread[2] << ", level 0 only " << spread[0];
    std::printf("[ moire    ] far rows' mean deviation: level 0 only %.3f, nearest level %.3f, trilinear %.3f\n",
                spread[0], spread[1], spread[2]);
}

// A one-texel checker floor to the horizon, at 1 sample, against its own
// render at 8 x 8 samples (box-filtered in linear light): the trilinear
// default sampler with anisotropic taps (shaders/textures.glsl) must score
// at least 32 dB over the pixels the floor covers in both, in 8-bit sRGB.
// Isotropic trilinear, one tap at the longer side's level (as with
// ILLUM_ANISOTROPIC_TAPS 1), scores under it (30.9 dB, against 33.3): it
// blurs the far rows to grey where the checker's columns still show.
TEST_F(MaterialTest, AnisotropicFilteringMatchesTheSupersampledCheckerPlane) {
    Scene scene = checkerFloor(1, 20.0f, {0.0f, 0.8f, 20.0f}, {0.0f, 0.0f, 8.0f});
    const uint32_t width = 160, height = 120, factor = 8;
    RenderResult plain = render(scene, RenderSettings{width, height, Shading::Phong, Specular::Blinn});
    RenderResult fine = render(scene, RenderSettings{width * factor, height * factor, Shading::Phong, Specular::Blinn});
    double squares = 0.0;
    size_t channels = 0;
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            if (!plain.triangleIds[size_t(y) * width + x]) continue;
            glm::dvec3 sum(0.0);
            bool covered = true;
            for (uint32_t j = 0; j < factor; ++j)
                for (uint32_t i = 0; i < factor; ++i) {
                    size_t at = size_t(y * factor + j) * fine.width + x * factor + i;
                    covered = covered && fine.triangleIds[at];
                    sum += glm::dvec3(fine.rgba[4 * at], fine.rgba[4 * at + 1], fine.rgba[4 * at + 2]);
                }
            if (!covered) continue;
            sum /= double(factor * factor);
            for (int k = 0; k < 3; ++k) {
                double d = double(encodeChannel(plain.rgba[4 * (size_t(y) * width + x) + k], Encoding::Srgb)) -
                           double(encodeChannel(float(sum[k]), Encoding::Srgb));
                squares += d * d;
                ++channels;
            }
        }
    ASSERT_GT(channels, size_t(3 * width * height / 3));
    double psnr = 10.0 * std::log10(255.0 * 255.0 / std::max(squares / double(channels), 1e-12));
    std::printf("[ checker  ] 1 sample against 8 x 8: %.2f dB over %zu pixels\n", psnr, channels / 3);
    EXPECT_GE(psnr, 32.0);
}

Texture texture4x4(uint32_t a, uint32_t b) {
    Texture t{4, 4, {}};
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) t.texels.push_back(((x + y) % 2) ? a : b);
    return t;
}

// A plane with every per-pixel input at once, and an unlit plane beside it.
Scene texturedPlanes() {
    Model model = modelOf(makePlane(4));
    MeshPart& plane = model.parts[0];
    for (size_t i = 0; i < plane.positions.size(); ++i) {
        glm::vec2 uv = plane.texcoords[i];
        plane.texcoords1.push_back(glm::vec2(uv.y * 2.0f, 1.0f - uv.x));
        plane.colours.push_back(glm::vec4(0.5f + 0.5f * uv.x, 1.0f - 0.5f * uv.y, 0.8f, 1.0f));
    }
    plane.tangents = generatedTangents(plane.positions, plane.normals, plane.texcoords1, plane.indices);
    model.parts.push_back(model.parts[0]);  // `plane` is not used past here: the push may move it
    for (glm::vec3& p : model.parts[1].positions) p += glm::vec3(2.2f, 0.0f, 0.0f);
    // RGBA8, R in the low byte.
    model.textures.push_back(texture4x4(0xff2060e0u, 0xffe0c040u));  // base colour
    model.textures.push_back(texture4x4(0xff10ff00u, 0xffe03000u));  // B metallic, G roughness: metal-smooth / dielectric-rough
    model.textures.push_back(Texture{2, 1, {0xff000040u, 0xff0000ffu}});  // occlusion in R
    model.textures.push_back(Texture{2, 1, {0xff0000ffu, 0xff00ff00u}});  // emission
    Material m = metallicRoughness({0.8f, 0.7f, 0.6f}, 0.9f, 0.8f);
    // u, v in [-1, 2]: mirrored across u, clamped along v.
    m.baseColorTexture = {0, 0, glm::mat3x2(glm::vec2(3.0f, 0.0f), glm::vec2(0.0f, 3.0f), glm::vec2(-1.0f)),
                          Wrap::MirroredRepeat, Wrap::ClampToEdge, false};
    m.metallicRoughnessTexture = {1, 0, glm::mat3x2(glm::vec2(0.0f, -1.5f), glm::vec2(1.5f, 0.0f), glm::vec2(0.25f, 0.1f))};
    m.occlusionTexture = {2, 1, glm::mat3x2(1.0f)};
    m.occlusionStrength = 0.7f;
    m.emissionTexture.index = 3;
    m.emissionTexture.magnifyNearest = true;
    m.emission = {0.1f, 0.05f, 0.2f};
    // Normals tilted four ways and one straight: (x, y, z) * 0.5 + 0.5 in RGB.
    model.textures.push_back(Texture{2, 2, {0xffd08080u, 0xffd080c0u, 0xffc04080u, 0xffff8080u}});
    m.normalTexture = {4, 1, glm::mat3x2(1.0f)};
    m.normalScale = 0.8f;
    Material unlit = metallicRoughness({0.3f, 0.6f, 0.9f}, 0.0f, 1.0f);
    unlit.kind = MaterialKind::Unlit;
    unlit.baseColorTexture = {0, 1, glm::mat3x2(1.0f)};
    model.materials = {m, unlit};
    model.parts[0].material = 0;
    model.parts[1].material = 1;
    Scene scene = sceneOf(model);
    scene.camera.eye = {1.1f, 2.5f, 2.5f};
    scene.camera.target = {1.1f, 0.0f, 0.0f};
    scene.ambient = {0.3f, 0.3f, 0.3f};
    scene.lights = {pointLight({0.3f, 1.0f, 0.4f}, {2.0f, 1.8f, 1.5f}, {1.0f, 0.0f, 0.5f}),
                    directionalLight({-0.3f, -1.0f, -0.2f}, {0.4f, 0.4f, 0.5f})};
    return scene;
}

// The textured planes against the reference in every method, both terms,
// four views and both G-buffer layouts: `Sweep::Every` (the full tier)
// renders all 48 combinations; `Sweep::Sample` (the quick tier) each view
// in each method once, 12, the term and the layout taking turns so that
// each method meets every pair of them.
void MaterialTest::perPixelInputsMatchTheReference(Sweep kind) {
    Scene scene = texturedPlanes();
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        int combination = 0;
        for (View view : {View::Shaded, View::Ambient, View::Specular, View::Normals}) {
            for (Specular specular : {Specular::Blinn, Specular::Phong})
                for (GBuffer gbuffer : kGBufferLayouts) {
                    bool sampled = (specular == Specular::Phong) == (combination % 2 == 1) &&
                                   (gbuffer == kGBufferLayouts[1]) == (combination / 2 % 2 == 1);
                    if (kind == Sweep::Sample && !sampled) continue;
                    RenderSettings settings{96, 64, shading, specular, view, Culling::None, gbuffer};
                    SCOPED_TRACE(std::string(nameOf(kShadingNames, shading)) + " " +
                                 std::string(nameOf(kSpecularNames, specular)) + " " +
                                 std::string(nameOf(kViewNames, view)) + " " + gbufferName(gbuffer));
                    RenderResult result = render(scene, settings);
                    Comparison c = compareWithReference(scene, settings, result);
                    EXPECT_GT(c.covered, size_t(1500));
                    EXPECT_LE(c.maxError, 2e-3) << c.describe();
                }
            ++combination;
        }
    }
}

TEST_F(MaterialTest, PerPixelInputsMatchTheReferenceInEveryMethodTermViewAndLayout) {
    perPixelInputsMatchTheReference(Sweep::Every);
}
TEST_F(MaterialTest, PerPixelInputsMatchTheReferenceInEveryMethod) { perPixelInputsMatchTheReference(Sweep::Sample); }

// Each input changes the image, so the comparison above cannot pass with one ignored.
TEST_F(MaterialTest, EveryInputChangesThePicture) {
    Scene scene = texturedPlanes();
    RenderSettings settings{96, 64, Shading::Phong, Specular::Blinn};
    std::vector<float> all = render(scene, settings).rgba;
    auto without = [&](const char* what, auto change) {
        Scene changed = scene;
        change(changed);
        EXPECT_NE(render(changed, settings).rgba, all) << what << " has no effect";
    };
    without("the metallic-roughness texture", [](Scene& s) { s.materials[0].metallicRoughnessTexture.index = -1; });
    without("its transform", [](Scene& s) { s.materials[0].metallicRoughnessTexture.transform = glm::mat3x2(1.0f); });
    without("the occlusion texture", [](Scene& s) { s.materials[0].occlusionTexture.index = -1; });
    without("TEXCOORD_1", [](Scene& s) { s.materials[0].occlusionTexture.texCoord = 0; });
    without("the vertex colours", [](Scene& s) {
        for (Vertex& v : s.vertices) v.colour = glm::vec4(1.0f);
    });
    without("the base colour's wrap modes", [](Scene& s) { s.materials[0].baseColorTexture.wrapU = Wrap::Repeat; });
    without("the clamp", [](Scene& s) { s.materials[0].baseColorTexture.wrapV = Wrap::Repeat; });
    without("the emission's nearest filter", [](Scene& s) { s.materials[0].emissionTexture.magnifyNearest = false; });
    without("the normal map", [](Scene& s) { s.materials[0].normalTexture.index = -1; });
    without("its scale", [](Scene& s) { s.materials[0].normalScale = 1.0f; });
    without("the tangents", [](Scene& s) {
        for (Vertex& v : s.vertices) v.tangent.w = -v.tangent.w;
    });
    without("the unlit base colour", [](Scene& s) { s.materials[1].baseColor = glm::vec3(1.0f); });
}

}  // namespace
}  // namespace illum::test
