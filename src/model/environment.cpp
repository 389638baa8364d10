#include "environment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "shared_types.h"

namespace illum {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Each prefiltered level's width (its height is half): about 1.3 texels
// or more across its lobe's standard deviation, 1 / sqrt(e) radians. The
// last level is the map's own, up to kSharpestWidth.
constexpr std::array<uint32_t, kEnvironmentLevels - 1> kLevelWidths = {
    ILLUM_ENVIRONMENT_WIDTH_0, ILLUM_ENVIRONMENT_WIDTH_1, ILLUM_ENVIRONMENT_WIDTH_2, ILLUM_ENVIRONMENT_WIDTH_3,
    ILLUM_ENVIRONMENT_WIDTH_4, ILLUM_ENVIRONMENT_WIDTH_5, ILLUM_ENVIRONMENT_WIDTH_6};
static_assert(kEnvironmentLevels == ILLUM_ENVIRONMENT_LEVELS, "the shaders' ladder is the model's");
// environment.glsl's levelPlace: each width a power of 2 whose level fits its slot.
static_assert(std::all_of(kLevelWidths.begin(), kLevelWidths.end(),
                          [](uint32_t w) {
                              return w > 0 && (w & (w - 1)) == 0 && w * (w / 2) <= ILLUM_ENVIRONMENT_SLOT;
                          }),
              "the shaders place the levels by their widths' log2, each in its slot");

// A level's texel at (x, y): x wraps around, y clamps at the poles.
glm::dvec3 texelAt(const EnvironmentLevel& level, int x, int y) {
    const int w = int(level.width), h = int(level.height);
    x = ((x % w) + w) % w;
    y = std::clamp(y, 0, h - 1);
    return glm::dvec3(level.texels[size_t(y) * level.width + size_t(x)]);
}

glm::dvec3 bilinear(const EnvironmentLevel& level, const glm::dvec2& uv) {
    const double x = uv.x * level.width - 0.5, y = uv.y * level.height - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double fx = x - x0, fy = y - y0;
    const int ix = int(x0), iy = int(y0);
    glm::dvec3 top = glm::mix(texelAt(level, ix, iy), texelAt(level, ix + 1, iy), fx);
    glm::dvec3 bottom = glm::mix(texelAt(level, ix, iy + 1), texelAt(level, ix + 1, iy + 1), fx);
    return glm::mix(top, bottom, fy);
}

// `map` resampled to width x height: each texel the mean of a grid of
// bilinear samples, fine enough to cover every source texel it spans.
EnvironmentLevel resampled(const EquirectMap& map, uint32_t width, uint32_t height) {
    EnvironmentLevel source{map.width, map.height, {}};
    source.texels.reserve(map.texels.size());
    for (const glm::vec3& t : map.texels) source.texels.emplace_back(t, 0.0f);
    EnvironmentLevel out{width, height, std::vector<glm::vec4>(size_t(width) * height)};
    const uint32_t sx = std::max(1u, (map.width + width - 1) / width), sy = std::max(1u, (map.height + height - 1) / height);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            glm::dvec3 sum(0.0);
            for (uint32_t j = 0; j < sy; ++j)
                for (uint32_t i = 0; i < sx; ++i)
                    sum += bilinear(source, {(x + (i + 0.5) / sx) / width, (y + (j + 0.5) / sy) / height});
            out.texels[size_t(y) * width + x] = glm::vec4(glm::vec3(sum / double(sx * sy)), 0.0f);
        }
    return out;
}

// Half the size, each texel the solid-angle-weighted mean of the four below it.
EnvironmentLevel halved(const EnvironmentLevel& level) {
    EnvironmentLevel out{level.width / 2, level.height / 2, {}};
    out.texels.resize(size_t(out.width) * out.height);
    for (uint32_t y = 0; y < out.height; ++y) {
        const double upper = std::sin(kPi * (2 * y + 0.5) / level.height);
        const double lower = std::sin(kPi * (2 * y + 1.5) / level.height);
        for (uint32_t x = 0; x < out.width; ++x) {
            glm::dvec3 sum = upper * (texelAt(level, 2 * x, 2 * y) + texelAt(level, 2 * x + 1, 2 * y)) +
                             lower * (texelAt(level, 2 * x, 2 * y + 1) + texelAt(level, 2 * x + 1, 2 * y + 1));
            out.texels[size_t(y) * out.width + x] = glm::vec4(glm::vec3(sum / (2.0 * (upper + lower))), 0.0f);
        }
    }
    return out;
}

// The level of width `width` prefiltered from `source` with Phong's
// normalised lobe max(0, R.w)^e around each texel's direction R: the
// weights are the lobe times each source texel's solid angle, divided by
// their sum, so that a constant map stays exactly constant.
EnvironmentLevel prefiltered(const EnvironmentLevel& source, uint32_t width, double exponent) {
    EnvironmentLevel out{width, width / 2, std::vector<glm::vec4>(size_t(width) * (width / 2))};
    const uint32_t W = source.width, H = source.height;
    // Past this angle the lobe is below 1e-4 of its peak and is left out.
    const double cosCutoff = exponent >= 1.0 ? std::exp(std::log(1e-4) / exponent) : 0.0;
    const double reach = std::acos(cosCutoff);
    // The ladder's exponents are 0 and powers of 4: squarings, not pow().
    int squarings = 0;
    while (squarings < 64 && std::exp2(squarings) < exponent) ++squarings;
    const bool byPow = exponent != 0.0 && std::exp2(squarings) != exponent;
    auto lobe = [&](double c) {
        if (exponent == 0.0) return 1.0;
        if (byPow) return std::pow(c, exponent);
        for (int i = 0; i < squarings; ++i) c *= c;
        return c;
    };
    std::vector<glm::dvec3> directions(size_t(W) * H);
    std::vector<double> solidAngles(H);
    for (uint32_t y = 0; y < H; ++y) {
        solidAngles[y] = (2.0 * kPi / W) * (kPi / H) * std::sin(kPi * (y + 0.5) / H);
        for (uint32_t x = 0; x < W; ++x) directions[size_t(y) * W + x] = equirectDirection(x, y, W, H);
    }
    for (uint32_t oy = 0; oy < out.height; ++oy) {
        const double polar = kPi * (oy + 0.5) / out.height;
        const int firstRow = std::max(0, int(std::floor((polar - reach) / kPi * H - 1)));
        const int lastRow = std::min(int(H) - 1, int(std::ceil((polar + reach) / kPi * H + 1)));
        for (uint32_t ox = 0; ox < out.width; ++ox) {
            const glm::dvec3 R = equirectDirection(ox, oy, out.width, out.height);
            const double azimuth = 2.0 * kPi * ((ox + 0.5) / out.width - 0.5);
            glm::dvec3 sum(0.0);
            double weights = 0.0;
            for (int y = firstRow; y <= lastRow; ++y) {
                // The columns within `reach` of R on this row (all of them near a pole).
                const double rowPolar = kPi * (y + 0.5) / H;
                const double across = std::sin(polar) * std::sin(rowPolar);
                const double cosSpan = across > 1e-9 ? (cosCutoff - std::cos(polar) * std::cos(rowPolar)) / across : -2.0;
                if (cosSpan > 1.0) continue;
                int first = 0, last = int(W) - 1;
                if (cosSpan > -1.0) {
                    const double span = std::acos(cosSpan) / (2.0 * kPi) * W + 1.0;
                    const double centre = (azimuth / (2.0 * kPi) + 0.5) * W - 0.5;
                    if (2.0 * span < W) first = int(std::floor(centre - span)), last = int(std::ceil(centre + span));
                }
                for (int x = first; x <= last; ++x) {
                    const size_t at = size_t(y) * W + size_t(((x % int(W)) + int(W)) % int(W));
                    const double c = glm::dot(R, directions[at]);
                    if (c <= 0.0) continue;
                    const double w = lobe(c) * solidAngles[y];
                    sum += w * glm::dvec3(source.texels[at]);
                    weights += w;
                }
            }
            out.texels[size_t(oy) * out.width + ox] = glm::vec4(glm::vec3(weights > 0.0 ? sum / weights : sum), 0.0f);
        }
    }
    return out;
}

}  // namespace

glm::dvec2 equirectCoordinates(const glm::dvec3& d) {
    return {0.5 + std::atan2(d.x, -d.z) / (2.0 * kPi), std::atan2(std::hypot(d.x, d.z), d.y) / kPi};
}

glm::dvec3 equirectDirection(uint32_t x, uint32_t y, uint32_t width, uint32_t height) {
    const double azimuth = 2.0 * kPi * ((x + 0.5) / width - 0.5), polar = kPi * (y + 0.5) / height;
    return {std::sin(polar) * std::sin(azimuth), std::cos(polar), -std::sin(polar) * std::cos(azimuth)};
}

uint32_t levelWidth(int level) { return kLevelWidths[size_t(std::clamp(level, 0, kEnvironmentLevels - 2))]; }

double levelExponent(int level) {
    if (level >= kEnvironmentLevels - 1) return std::numeric_limits<double>::infinity();
    return level == 0 ? 0.0 : std::pow(4.0, level - 1);
}

std::array<double, 9> sphericalHarmonics(const glm::dvec3& d) {
    const std::array<double, 9> terms = {1.0,       d.y,       d.z, d.x, d.x * d.y, d.y * d.z, 3.0 * d.z * d.z - 1.0,
                                         d.x * d.z, d.x * d.x - d.y * d.y};
    std::array<double, 9> Y;
    for (size_t i = 0; i < 9; ++i) Y[i] = kHarmonicScales[i] * terms[i];
    return Y;
}

std::shared_ptr<const Environment> prefilterEnvironment(std::string name, const EquirectMap& map) {
    auto environment = std::make_shared<Environment>();
    environment->name = std::move(name);
    // The sharpest level: the map at a power-of-two width (at most
    // kSharpestWidth, at least the widest prefiltered level), 2:1.
    uint32_t width = kLevelWidths.back();
    while (width * 2 <= std::min(map.width, kSharpestWidth)) width *= 2;
    std::vector<EnvironmentLevel> chain{resampled(map, width, width / 2)};
    while (chain.back().width > kLevelWidths.front()) chain.push_back(halved(chain.back()));
    auto chainLevel = [&](uint32_t w) -> const EnvironmentLevel& {
        for (const EnvironmentLevel& l : chain)
            if (l.width <= w) return l;
        return chain.back();
    };
    environment->levels.back() = chain.front();
    // Each lobe from the chain's level of its own width: finer sources cost
    // four times as much for a blur of a fraction of the lobe's.
    for (int k = 0; k < kEnvironmentLevels - 1; ++k)
        environment->levels[size_t(k)] =
            prefiltered(chainLevel(levelWidth(k)), levelWidth(k), levelExponent(k));

    // E's coefficients: the projection, weighted by solid angle (scaled so
    // that the weights sum to 4 pi exactly), then the clamped cosine's
    // convolution per band, A_l / pi = 1, 2/3, 1/4.
    const EnvironmentLevel& source = chain.front();
    std::array<glm::dvec3, 9> projection{};
    double total = 0.0;
    for (uint32_t y = 0; y < source.height; ++y) {
        const double solidAngle = std::sin(kPi * (y + 0.5) / source.height);
        for (uint32_t x = 0; x < source.width; ++x) {
            const std::array<double, 9> Y = sphericalHarmonics(equirectDirection(x, y, source.width, source.height));
            const glm::dvec3 L(source.texels[size_t(y) * source.width + x]);
            for (int i = 0; i < 9; ++i) projection[size_t(i)] += solidAngle * Y[size_t(i)] * L;
            total += solidAngle;
        }
    }
    const double band[9] = {1.0, 2.0 / 3, 2.0 / 3, 2.0 / 3, 0.25, 0.25, 0.25, 0.25, 0.25};
    for (int i = 0; i < 9; ++i)
        environment->irradiance[size_t(i)] = glm::vec3(projection[size_t(i)] * (4.0 * kPi / total) * band[i]);
    return environment;
}

glm::dvec3 environmentIrradiance(const Environment& environment, const glm::dvec3& N) {
    const std::array<double, 9> Y = sphericalHarmonics(N);
    glm::dvec3 E(0.0);
    for (int i = 0; i < 9; ++i) E += Y[size_t(i)] * glm::dvec3(environment.irradiance[size_t(i)]);
    return glm::max(E, glm::dvec3(0.0));
}

glm::dvec3 sampleEnvironment(const Environment& environment, const glm::dvec3& direction, double level) {
    level = std::clamp(level, 0.0, double(kEnvironmentLevels - 1));
    const int lower = std::min(int(std::floor(level)), kEnvironmentLevels - 2);
    const glm::dvec2 uv = equirectCoordinates(direction);
    return glm::mix(bilinear(environment.levels[size_t(lower)], uv), bilinear(environment.levels[size_t(lower + 1)], uv),
                    level - lower);
}

int backgroundLevel(double blur) {
    return int(std::lround((kEnvironmentLevels - 1) * (1.0 - std::clamp(blur, 0.0, 1.0))));
}

double lobeLevel(double exponent) {
    if (exponent < 1.0) return std::max(exponent, 0.0);
    if (exponent <= 1024.0) return 1.0 + std::log2(exponent) / 2.0;
    return 7.0 - 1024.0 / exponent;
}

double specularEnergy(double ns, bool phongTerm) {
    // Phong: (1 / pi) integral over R's hemisphere of (R.w)^ns = 2 / (ns + 1).
    // Blinn, where V = N: (1 / pi) 4 integral (N.H)^(ns+1) over H within 45
    // degrees of N = 8 (1 - 2^(-(ns + 2) / 2)) / (ns + 2).
    if (phongTerm) return 2.0 / (ns + 1.0);
    return 8.0 * (1.0 - std::exp2(-(ns + 2.0) / 2.0)) / (ns + 2.0);
}

double specularLobeExponent(double ns, bool phongTerm) { return phongTerm ? ns : ns / 4.0; }

glm::dvec3 environmentSpecular(const Environment& environment, const glm::dvec3& R, double ns, bool phongTerm) {
    return specularEnergy(ns, phongTerm) *
           sampleEnvironment(environment, R, lobeLevel(specularLobeExponent(ns, phongTerm)));
}

}  // namespace illum
