#include "reference_textures.h"

#include <algorithm>
#include <cmath>

#include "mipmaps.h"
#include "shared_types.h"

namespace illum::reference {
namespace {

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

int wrapTexel(int i, int n, Wrap mode) {
    if (mode == Wrap::ClampToEdge) return std::clamp(i, 0, n - 1);
    if (mode == Wrap::MirroredRepeat) {
        int period = ((i % (2 * n)) + 2 * n) % (2 * n);
        return period < n ? period : 2 * n - 1 - period;
    }
    return ((i % n) + n) % n;
}

glm::dvec4 texel(const Texture& t, int x, int y, const TextureSlot& slot, bool srgb) {
    x = wrapTexel(x, int(t.width), slot.wrapU);
    y = wrapTexel(y, int(t.height), slot.wrapV);
    uint32_t packed = t.texels[size_t(y) * t.width + size_t(x)];
    glm::dvec4 c((packed & 0xff) / 255.0, ((packed >> 8) & 0xff) / 255.0, ((packed >> 16) & 0xff) / 255.0,
                 (packed >> 24) / 255.0);
    return srgb ? glm::dvec4(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), c.a) : c;
}

// One level, nearest or bilinear, sRGB decoded to linear before filtering.
glm::dvec4 sampleLevel(const Texture& t, glm::dvec2 uv, bool nearest, const TextureSlot& slot, bool srgb) {
    glm::dvec2 size(t.width, t.height);
    if (nearest) {
        glm::dvec2 at = glm::floor(uv * size);
        return texel(t, int(at.x), int(at.y), slot, srgb);
    }
    glm::dvec2 coord = uv * size - 0.5;
    glm::dvec2 base = glm::floor(coord), f = coord - base;
    int x = int(base.x), y = int(base.y);
    glm::dvec4 top = glm::mix(texel(t, x, y, slot, srgb), texel(t, x + 1, y, slot, srgb), f.x);
    glm::dvec4 bottom = glm::mix(texel(t, x, y + 1, slot, srgb), texel(t, x + 1, y + 1, slot, srgb), f.x);
    return glm::mix(top, bottom, f.y);
}

// As shaders/textures.glsl: magnified, level 0 with the magnification
// filter; minified without mipmaps, level 0; minified with mipmaps, N taps
// along the footprint's longer side, each the nearest level or a blend of
// the two nearest at the level of detail log2(max(shorter, longer / N)).
glm::dvec4 sampleTexture(const MipChains& chains, const TextureSlot& slot, glm::dvec2 uv, glm::dvec2 dx, glm::dvec2 dy,
                         bool srgb) {
    if (slot.index < 0) return glm::dvec4(1.0);
    const std::vector<Texture>& chain = chains[size_t(slot.index)];
    glm::dvec2 size(chain[0].width, chain[0].height);
    glm::dvec2 a = dx * size, b = dy * size;
    double longer = std::max(glm::dot(a, a), glm::dot(b, b)), shorter = std::min(glm::dot(a, a), glm::dot(b, b));
    double lod = 0.5 * std::log2(std::max(longer, 1e-30));
    if (!(lod > 0.0)) return sampleLevel(chain[0], uv, slot.magnifyNearest, slot, srgb);
    if (slot.mipmaps == MipFilter::None) return sampleLevel(chain[0], uv, slot.minifyNearest, slot, srgb);
    double ratio = std::sqrt(longer / std::max(shorter, 1e-30));
    int taps = int(std::min(std::floor(ratio + 0.5), double(ILLUM_ANISOTROPIC_TAPS)));
    lod = std::max(0.5 * std::log2(std::max(shorter, 1e-30)), lod - std::log2(double(taps)));
    glm::dvec2 axis = glm::dot(a, a) >= glm::dot(b, b) ? dx : dy;
    double top = double(chain.size() - 1);
    double level = std::clamp(slot.mipmaps == MipFilter::Nearest ? std::floor(lod + 0.5) : lod, 0.0, top);
    size_t lower = size_t(std::floor(level)), upper = std::min(lower + 1, chain.size() - 1);
    glm::dvec4 sum(0.0);
    for (int i = 0; i < taps; ++i) {
        glm::dvec2 at = uv + axis * ((i + 0.5) / taps - 0.5);
        sum += glm::mix(sampleLevel(chain[lower], at, slot.minifyNearest, slot, srgb),
                        sampleLevel(chain[upper], at, slot.minifyNearest, slot, srgb), level - double(lower));
    }
    return sum / double(taps);
}

}  // namespace

MipChains mipChains(const Scene& scene) {
    MipChains chains;
    std::vector<bool> colour = texturesReadAsColour(scene.materials, scene.textures.size());
    for (size_t i = 0; i < scene.textures.size(); ++i) chains.push_back(mipChain(scene.textures[i], colour[i]));
    return chains;
}

glm::dvec4 sampleSlot(const MipChains& chains, const TextureSlot& slot, const Texcoords& uv, bool srgb) {
    int set = slot.texCoord == 1 ? 1 : 0;
    glm::dmat3x2 transform(slot.transform);
    glm::dmat2 linear(transform[0], transform[1]);
    return sampleTexture(chains, slot, transform * glm::dvec3(uv.at[set], 1.0), linear * uv.dx[set], linear * uv.dy[set],
                         srgb);
}

namespace {

// sampleSlot, noting the value in `read` where the slot has a texture.
glm::dvec4 readSlot(const MipChains& chains, const TextureSlot& slot, const Texcoords& uv, bool srgb, const char* name,
                    std::vector<TextureValue>* read) {
    glm::dvec4 value = sampleSlot(chains, slot, uv, srgb);
    if (read && slot.index >= 0) read->push_back({name, slot.index, value});
    return value;
}

}  // namespace

glm::dvec3 mappedNormal(const MipChains& chains, const Material& m, const Texcoords& texcoords, glm::dvec3 N,
                        glm::dvec4 tangent) {
    if (m.normalTexture.index < 0) return N;
    glm::dvec3 t = glm::dvec3(sampleSlot(chains, m.normalTexture, texcoords, false)) * 2.0 - 1.0;
    t.x *= m.normalScale;
    t.y *= m.normalScale;
    glm::dvec3 T = glm::dvec3(tangent) - N * glm::dot(N, glm::dvec3(tangent));
    if (glm::dot(T, T) < 1e-12) return N;
    T = glm::normalize(T);
    glm::dvec3 B = glm::cross(N, T) * (tangent.w < 0.0 ? -1.0 : 1.0);
    glm::dvec3 n = T * t.x + B * t.y + N * t.z;
    return glm::dot(n, n) > 0.0 ? glm::normalize(n) : N;
}

PixelMaterial pixelMaterial(const MipChains& chains, const Material& m, const Texcoords& texcoords,
                            const glm::dvec3& vertexColour, bool phongShading, bool environment,
                            std::vector<TextureValue>* read) {
    PixelMaterial p;
    glm::dvec3 surface =
        glm::dvec3(readSlot(chains, m.baseColorTexture, texcoords, true, "base colour", read)) * vertexColour;
    glm::dvec3 glow(readSlot(chains, m.emissionTexture, texcoords, true, "emission", read));
    switch (m.kind) {
        case MaterialKind::Coefficients:
            p.c = {glm::dvec3(m.ka) * surface, glm::dvec3(m.kd) * surface, glm::dvec3(m.ks), double(m.ns),
                   glm::dvec3(m.reflect), glm::dvec3(m.transmit), double(m.ior)};
            p.emission = glm::dvec3(m.emission) * glow;
            break;
        case MaterialKind::MetallicRoughness: {
            glm::dvec3 metallicRoughness(
                readSlot(chains, m.metallicRoughnessTexture, texcoords, false, "metallic-roughness", read));
            double occlusion =
                1.0 + m.occlusionStrength *
                          (readSlot(chains, m.occlusionTexture, texcoords, false, "occlusion", read).r - 1.0);
            double roughness = m.roughness * (phongShading ? metallicRoughness.g : 1.0);
            glm::dvec3 base = glm::dvec3(m.baseColor) * surface;
            double metallic = m.metallic * metallicRoughness.b;
            p.c = metallicRoughnessCoefficients(base, metallic, roughness, occlusion, m.transmission, m.ior, environment);
            // Flat's and Gouraud's points took n_s from the roughness texture
            // and scaled their specular sums by (n_s + 2) / 8 (pointMaterial).
            if (!phongShading && m.metallicRoughnessTexture.index >= 0)
                p.c.ks = glm::mix(glm::dvec3(kDielectricF0), base, metallic);
            p.emission = glm::dvec3(m.emission) * glow;
            break;
        }
        case MaterialKind::Unlit: p.emission = glm::dvec3(m.baseColor) * surface; break;
    }
    if (read && m.normalTexture.index >= 0 && phongShading)
        read->push_back({"normal", m.normalTexture.index, sampleSlot(chains, m.normalTexture, texcoords, false)});
    return p;
}

PointMaterial pointMaterial(const MipChains& chains, const Material& m, const PixelMaterial& pixel, const Texcoords& at) {
    PointMaterial point{pixel};
    if (m.kind != MaterialKind::MetallicRoughness || m.metallicRoughnessTexture.index < 0) return point;
    glm::dvec4 texel = sampleSlot(chains, m.metallicRoughnessTexture, at, false);
    point.texel = TextureValue{"metallic-roughness", m.metallicRoughnessTexture.index, texel};
    point.material.c.ns = shininessForRoughness(m.roughness * texel.g);
    point.specularScale = (point.material.c.ns + 2.0) / 8.0;
    point.material.c.ks = pixel.c.ks * point.specularScale;
    return point;
}

Texcoords centroidTexcoords(const Scene& scene, const uint32_t* corners) {
    Texcoords t{};
    for (int set = 0; set < 2; ++set) {
        glm::dvec2 uv[3];
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = scene.vertices[corners[k]];
            uv[k] = glm::dvec2(set == 1 ? v.texcoord1 : v.texcoord);
        }
        const double width = pointFootprintWidth(texcoordTriangleArea(uv[0], uv[1], uv[2]));
        t.at[set] = (uv[0] + uv[1] + uv[2]) / 3.0;
        t.dx[set] = {width, 0.0};
        t.dy[set] = {0.0, width};
    }
    return t;
}

Texcoords vertexTexcoords(const Scene& scene, uint32_t v) {
    const Vertex& vertex = scene.vertices[v];
    const double width = vertex.texcoordFootprint;
    Texcoords t{};
    t.at[0] = glm::dvec2(vertex.texcoord);
    t.at[1] = glm::dvec2(vertex.texcoord1);
    for (int set = 0; set < 2; ++set) t.dx[set] = {width, 0.0}, t.dy[set] = {0.0, width};
    return t;
}

}  // namespace illum::reference
