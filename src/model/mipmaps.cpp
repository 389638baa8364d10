#include "mipmaps.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "colour_encoding.h"

namespace illum {
namespace {

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// Every 8-bit value decoded once, as sRGB and as it is (c / 255, the same
// double as dividing each time): a 2048 x 2048 texture has 16 million
// channels to average.
const std::array<double, 256>& decodedSrgb() {
    static const std::array<double, 256> table = [] {
        std::array<double, 256> t{};
        for (int i = 0; i < 256; ++i) t[size_t(i)] = srgbToLinear(i / 255.0);
        return t;
    }();
    return table;
}

const std::array<double, 256>& decodedLinear() {
    static const std::array<double, 256> table = [] {
        std::array<double, 256> t{};
        for (int i = 0; i < 256; ++i) t[size_t(i)] = i / 255.0;
        return t;
    }();
    return table;
}

// The level below `in` (w x h): max(1, w / 2) x max(1, h / 2) texels into `out`.
void halve(const uint32_t* in, uint32_t w, uint32_t h, bool srgb, uint32_t* out) {
    const std::array<double, 256>& srgbDecoded = decodedSrgb();
    const std::array<double, 256>& linearDecoded = decodedLinear();
    const uint32_t outWidth = std::max(1u, w / 2), outHeight = std::max(1u, h / 2);
    for (uint32_t y = 0; y < outHeight; ++y)
        for (uint32_t x = 0; x < outWidth; ++x) {
            uint32_t xs[2] = {std::min(2 * x, w - 1), std::min(2 * x + 1, w - 1)};
            uint32_t ys[2] = {std::min(2 * y, h - 1), std::min(2 * y + 1, h - 1)};
            double sum[4] = {0, 0, 0, 0};
            for (uint32_t sy : ys)
                for (uint32_t sx : xs) {
                    uint32_t packed = in[size_t(sy) * w + sx];
                    for (int k = 0; k < 4; ++k) {
                        uint32_t c = (packed >> (8 * k)) & 0xff;
                        sum[k] += (srgb && k < 3) ? srgbDecoded[c] : linearDecoded[c];
                    }
                }
            uint32_t packed = 0;
            for (int k = 0; k < 4; ++k)
                packed |= uint32_t(encodeChannel(float(sum[k] / 4.0), srgb && k < 3 ? Encoding::Srgb : Encoding::Linear))
                          << (8 * k);
            out[size_t(y) * outWidth + x] = packed;
        }
}

}  // namespace

std::vector<Texture> mipChain(const Texture& texture, bool srgb) {
    std::vector<Texture> chain = {texture};
    while (chain.back().width > 1 || chain.back().height > 1) {
        const Texture& above = chain.back();
        Texture below{std::max(1u, above.width / 2), std::max(1u, above.height / 2), {}};
        below.texels.resize(size_t(below.width) * below.height);
        halve(above.texels.data(), above.width, above.height, srgb, below.texels.data());
        chain.push_back(std::move(below));
    }
    return chain;
}

void writeMipChain(const Texture& texture, bool srgb, uint32_t* out) {
    std::copy(texture.texels.begin(), texture.texels.end(), out);
    uint32_t width = texture.width, height = texture.height;
    while (width > 1 || height > 1) {
        uint32_t* below = out + size_t(width) * height;
        halve(out, width, height, srgb, below);
        out = below;
        width = std::max(1u, width / 2);
        height = std::max(1u, height / 2);
    }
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
