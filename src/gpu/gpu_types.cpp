#include "gpu_types.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "errors.h"
#include "material_mapping.h"
#include "mipmaps.h"
#include "parallel_for.h"
#include "startup_phases.h"

namespace illum {

std::vector<gpu::Vertex> gpuVertices(const Scene& scene) {
    std::vector<gpu::Vertex> out;
    out.reserve(scene.vertices.size());
    for (const Vertex& v : scene.vertices)
        out.push_back({glm::vec4(v.position, v.texcoordFootprint), glm::vec4(v.normal, float(v.material)),
                       glm::vec4(v.texcoord, v.texcoord1), v.colour, v.tangent});
    return out;
}

std::vector<gpu::Light> gpuLights(const std::vector<Light>& lights) {
    std::vector<gpu::Light> out;
    out.reserve(lights.size());
    for (const Light& l : lights) {
        int type = l.type == LightType::Point  ? ILLUM_LIGHT_POINT
                   : l.type == LightType::Spot ? ILLUM_LIGHT_SPOT
                                               : ILLUM_LIGHT_DIRECTIONAL;
        if (l.shadows) type |= ILLUM_LIGHT_CASTS_SHADOWS;
        float cosCutoff = float(std::cos(double(l.cutoffDeg) * M_PI / 180.0));
        out.push_back({glm::vec4(l.position, float(type)), glm::vec4(l.direction, cosCutoff),
                       glm::vec4(l.intensity, l.exponent), glm::vec4(l.attenuation, l.range)});
    }
    return out;
}

namespace {

uint32_t wrapBits(Wrap w) {
    return w == Wrap::Repeat ? ILLUM_WRAP_REPEAT : w == Wrap::ClampToEdge ? ILLUM_WRAP_CLAMP_TO_EDGE : ILLUM_WRAP_MIRRORED_REPEAT;
}

uint32_t mipBits(MipFilter f) {
    return f == MipFilter::None ? ILLUM_MIP_NONE : f == MipFilter::Nearest ? ILLUM_MIP_NEAREST : ILLUM_MIP_LINEAR;
}

}  // namespace

std::vector<gpu::Material> gpuMaterials(const std::vector<Material>& materials,
                                        const std::vector<uint32_t>& textureFirstLevels) {
    std::vector<gpu::Material> out;
    out.reserve(materials.size());
    for (const Material& m : materials) {
        gpu::Material g{};
        glm::vec3 ka = m.ka, kd = m.kd, ks = m.ks, emission = m.emission;
        float ns = m.ns, kind = ILLUM_MATERIAL_COEFFICIENTS;
        if (m.kind == MaterialKind::MetallicRoughness) {
            PhongCoefficients c = metallicRoughnessCoefficients(m.baseColor, m.metallic, m.roughness, 1.0);
            ka = c.ka, kd = c.kd, ks = c.ks, ns = float(c.ns), kind = ILLUM_MATERIAL_METALLIC_ROUGHNESS;
        } else if (m.kind == MaterialKind::Unlit) {
            ka = kd = ks = glm::vec3(0.0f), emission = m.baseColor, kind = ILLUM_MATERIAL_UNLIT;
        }
        g.ka = glm::vec4(ka, m.occlusionStrength);
        g.kd = glm::vec4(kd, kind);
        g.ksShininess = glm::vec4(ks, ns);
        g.emission = glm::vec4(emission, m.roughness);
        g.baseColor = glm::vec4(m.baseColor, m.metallic);
        uint32_t flags = (m.alphaMode == AlphaMode::Mask    ? ILLUM_ALPHA_MASK
                          : m.alphaMode == AlphaMode::Blend ? ILLUM_ALPHA_BLEND
                                                            : 0u) |
                         (m.doubleSided ? ILLUM_DOUBLE_SIDED : 0u);
        g.normalScale = glm::vec4(m.normalScale, m.alpha, m.alphaCutoff, float(flags));
        g.reflectIor = glm::vec4(m.reflect, m.ior);
        g.transmit = glm::vec4(m.transmit, m.transmission);
        auto slots = textureSlots(m);
        static_assert(std::tuple_size_v<decltype(slots)> == ILLUM_SLOTS);
        for (int k = 0; k < int(slots.size()); ++k) {
            const TextureSlot& slot = *slots[size_t(k)];
            g.textures[k / 4][k % 4] = slot.index < 0 ? ILLUM_NO_TEXTURE : textureFirstLevels.at(size_t(slot.index));
            g.texCoords[k / 4][k % 4] = uint32_t(slot.texCoord);
            g.samplers[k / 4][k % 4] = wrapBits(slot.wrapU) | (wrapBits(slot.wrapV) << 2) |
                                       (slot.magnifyNearest ? ILLUM_SAMPLER_MAGNIFY_NEAREST : 0u) |
                                       (slot.minifyNearest ? ILLUM_SAMPLER_MINIFY_NEAREST : 0u) |
                                       (mipBits(slot.mipmaps) << ILLUM_MIP_SHIFT);
            g.transforms[2 * k] = glm::vec4(slot.transform[0].x, slot.transform[1].x, slot.transform[2].x, 0.0f);
            g.transforms[2 * k + 1] = glm::vec4(slot.transform[0].y, slot.transform[1].y, slot.transform[2].y, 0.0f);
        }
        out.push_back(g);
    }
    return out;
}

bool needsMaterialInputs(const Scene& scene) {
    if (!scene.textures.empty()) return true;
    // The triangles' vertices: a point's or a line's colour is its own (Scene::points).
    return std::any_of(scene.indices.begin(), scene.indices.end(),
                       [&](uint32_t i) { return glm::vec3(scene.vertices[i].colour) != glm::vec3(1.0f); });
}

namespace {

// The materials some triangle uses (each model brings a default material
// that its parts may not need).
std::vector<bool> usedMaterials(const Scene& scene) {
    std::vector<bool> used(scene.materials.size(), false);
    for (const Vertex& v : scene.vertices)
        if (v.material < used.size()) used[v.material] = true;
    return used;
}

}  // namespace

FaceRules faceRules(const Scene& scene) {
    std::vector<bool> used = usedMaterials(scene);
    bool single = false, both = false, alpha = false;
    for (size_t i = 0; i < scene.materials.size(); ++i) {
        if (!used[i]) continue;
        const Material& m = scene.materials[i];
        alpha |= m.alphaMode != AlphaMode::Opaque;
        (m.doubleSided ? both : single) = true;
    }
    return {single && !both, alpha || (single && both)};
}

bool anyDoubleSided(const Scene& scene) {
    std::vector<bool> used = usedMaterials(scene);
    for (size_t i = 0; i < scene.materials.size(); ++i)
        if (used[i] && scene.materials[i].doubleSided) return true;
    return false;
}

TextureLayout textureLayout(const std::vector<Texture>& textures) {
    TextureLayout layout;
    for (const Texture& texture : textures) {
        // writeMipChain writes width x height texels into its level 0, no more.
        if (texture.width == 0 || texture.height == 0 || texture.texels.size() != size_t(texture.width) * texture.height)
            throw Error("texture " + std::to_string(layout.firstLevels.size()) + " is " + std::to_string(texture.width) +
                        " x " + std::to_string(texture.height) + " but holds " + std::to_string(texture.texels.size()) +
                        " texels");
        layout.firstLevels.push_back(uint32_t(layout.infos.size()));
        const size_t levels = std::bit_width(std::max(texture.width, texture.height));
        uint32_t width = texture.width, height = texture.height;
        for (size_t level = 0; level < levels; ++level) {
            layout.infos.push_back({glm::uvec4(uint32_t(layout.texels), width, height, uint32_t(levels))});
            layout.texels += size_t(width) * height;
            width = std::max(1u, width / 2);
            height = std::max(1u, height / 2);
        }
    }
    return layout;
}

void writeTextureTexels(const std::vector<Texture>& textures, const std::vector<Material>& materials,
                        const TextureLayout& layout, uint32_t* out) {
    if (textures.empty()) return;
    std::vector<bool> colour = texturesReadAsColour(materials, textures.size());
    PhaseTimer phase("textures' mip chains: " + std::to_string(textures.size()) + ", on worker threads");
    parallelFor(textures.size(), [&](size_t i) {
        writeMipChain(textures[i], colour[i], out + layout.infos[layout.firstLevels[i]].offsetSize.x);
    });
}

}  // namespace illum
