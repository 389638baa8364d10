#include "mipmaps.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "colour_encoding.h"

namespace illum {
namespace {

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// Every 8-bit value decoded once: a 2048 x 2048 texture has 16 million channels to average.
const std::array<double, 256>& decodedSrgb() {
    static const std::array<double, 256> table = [] {
        std::array<double, 256> t{};
        for (int i = 0; i < 256; ++i) t[size_t(i)] = srgbToLinear(i / 255.0);
        return t;
    }();
    return table;
}

Texture halfSize(const Texture& t, bool srgb) {
    const std::array<double, 256>& decoded = decodedSrgb();
    Texture out{std::max(1u, t.width / 2), std::max(1u, t.height / 2), {}};
    out.texels.resize(size_t(out.width) * out.height);
    for (uint32_t y = 0; y < out.height; ++y)
        for (uint32_t x = 0; x < out.width; ++x) {
            uint32_t xs[2] = {std::min(2 * x, t.width - 1), std::min(2 * x + 1, t.width - 1)};
            uint32_t ys[2] = {std::min(2 * y, t.height - 1), std::min(2 * y + 1, t.height - 1)};
            double sum[4] = {0, 0, 0, 0};
            for (uint32_t sy : ys)
                for (uint32_t sx : xs) {
                    uint32_t packed = t.texels[size_t(sy) * t.width + sx];
                    for (int k = 0; k < 4; ++k) {
                        uint32_t c = (packed >> (8 * k)) & 0xff;
                        sum[k] += (srgb && k < 3) ? decoded[c] : c / 255.0;
                    }
                }
            uint32_t packed = 0;
            for (int k = 0; k < 4; ++k)
                packed |= uint32_t(encodeChannel(float(sum[k] / 4.0), srgb && k < 3 ? Encoding::Srgb : Encoding::Linear))
                          << (8 * k);
            out.texels[size_t(y) * out.width + x] = packed;
        }
    return out;
}

}  // namespace

std::vector<Texture> mipChain(const Texture& texture, bool srgb) {
    std::vector<Texture> chain = {texture};
    while (chain.back().width > 1 || chain.back().height > 1) chain.push_back(halfSize(chain.back(), srgb));
    return chain;
}

std::vector<bool> texturesReadAsColour(const std::vector<Material>& materials, size_t textureCount) {
    std::vector<bool> colour(textureCount, false);
    for (const Material& m : materials)
        for (const TextureSlot* slot : {&m.baseColorTexture, &m.emissionTexture})
            if (slot->index >= 0 && size_t(slot->index) < textureCount) colour[size_t(slot->index)] = true;
    return colour;
}

double texcoordTriangleArea(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    const glm::dvec2 e1 = b - a, e2 = c - a;
    return 0.5 * std::abs(e1.x * e2.y - e1.y * e2.x);
}

double pointFootprintWidth(double area) { return std::sqrt(2.0 * area); }

}  // namespace illum
