#include "environment_sources.h"

#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "errors.h"
#include "input_file.h"

namespace illum {
namespace {

constexpr uint32_t kMaxHdrWidth = 16384, kMaxHdrHeight = 8192;
constexpr uint64_t kMaxHdrBytes = uint64_t(1) << 30;
// The largest radiance a texel may hold: the sums of prefiltering and of
// the shading pass stay finite in float (up to 3.4e38) for any map of the
// largest size.
constexpr float kMaxHdrRadiance = 1e30f;

// The room's inside: a box around the viewer at the origin (y up), and
// its panels of light, each a rectangle on one face, in that face's two
// other coordinates.
constexpr glm::dvec3 kRoomHalfSize(1.2, 0.8, 1.2);
struct Panel {
    int axis;      // 0 x, 1 y, 2 z: the face the panel is on
    double side;   // -1 or +1: which of the axis' two faces
    glm::dvec2 low, high;  // in the face's other coordinates, in order (y, z), (x, z) or (x, y)
    double radiance;
};
constexpr Panel kPanels[] = {
    {1, +1.0, {-0.7, -0.8}, {-0.35, 0.8}, 8.0},  // two strips on the ceiling, along z
    {1, +1.0, {0.35, -0.8}, {0.7, 0.8}, 8.0},
    {0, -1.0, {-0.2, -0.7}, {0.5, 0.2}, 6.0},   // the left wall's
    {0, +1.0, {-0.1, -0.2}, {0.4, 0.6}, 4.0},   // the right wall's, dimmer
    {2, +1.0, {-0.9, -0.3}, {0.9, 0.6}, 7.0},   // behind the default view (+z): what a surface facing it reflects
};

double smoothstep(double edge0, double edge1, double x) {
    double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// The radiance seen from the room's centre along unit direction d.
glm::dvec3 roomRadiance(const glm::dvec3& d) {
    int axis = 0;
    double nearest = INFINITY;
    for (int a = 0; a < 3; ++a)
        if (std::abs(d[a]) > 1e-12) {
            double t = kRoomHalfSize[a] / std::abs(d[a]);
            if (t < nearest) nearest = t, axis = a;
        }
    const glm::dvec3 p = nearest * d;
    const double side = d[axis] > 0.0 ? 1.0 : -1.0;
    // The floor darker, the ceiling lighter than the walls; a faint warmth to the floor.
    glm::dvec3 radiance = axis == 1 ? (side > 0 ? glm::dvec3(1.0) : glm::dvec3(0.45, 0.41, 0.37)) : glm::dvec3(0.8);
    const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
    for (const Panel& panel : kPanels) {
        if (panel.axis != axis || panel.side != side) continue;
        constexpr double edge = 0.03;  // soft edges, so that no level aliases
        double inside = smoothstep(panel.low.x - edge, panel.low.x + edge, p[u]) *
                        smoothstep(-panel.high.x - edge, -panel.high.x + edge, -p[u]) *
                        smoothstep(panel.low.y - edge, panel.low.y + edge, p[v]) *
                        smoothstep(-panel.high.y - edge, -panel.high.y + edge, -p[v]);
        radiance = glm::mix(radiance, glm::dvec3(panel.radiance), inside);
    }
    return radiance;
}

// What is wrong with the pixel data after the header, or "" where it holds
// every scanline as stb_image decodes them: flat RGBE (width below 8 or
// over 32767, or from a scanline that does not start 2, 2, as on), or each
// channel run-length encoded apart. stb_image reads past the end of a
// truncated file as zeros without a word, and Debian 12's loops for ever
// on a count of 0, so both are refused here, as is a count that overruns
// its scanline.
std::string hdrDataProblem(const std::vector<unsigned char>& bytes, uint32_t width, uint32_t height) {
    const std::string truncated = "truncated: its " + std::to_string(width) + " x " + std::to_string(height) +
                                  " pixels end before the last scanline";
    const std::string text(bytes.begin(), bytes.end());
    size_t at = text.find("\n\n");
    if (at == std::string::npos) return truncated;
    at = text.find('\n', at + 2);  // the end of the resolution line
    if (at == std::string::npos) return truncated;
    ++at;
    const uint64_t pixels = uint64_t(width) * height;
    auto flatFrom = [&](uint64_t pixel) { return bytes.size() - at >= (pixels - pixel) * 4 ? "" : truncated; };
    if (width < 8 || width > 0x7fff) return flatFrom(0);
    for (uint32_t row = 0; row < height; ++row) {
        if (bytes.size() - at < 4) return truncated;
        if (bytes[at] != 2 || bytes[at + 1] != 2 || (bytes[at + 2] & 0x80)) return flatFrom(uint64_t(row) * width);
        at += 4;
        for (int channel = 0; channel < 4; ++channel)
            for (uint32_t filled = 0; filled < width;) {
                if (at >= bytes.size()) return truncated;
                uint32_t count = bytes[at++];
                const bool run = count > 128;
                if (run) count -= 128;
                if (count == 0 || count > width - filled)
                    return "bad run-length data in scanline " + std::to_string(row + 1) + ": a count of " +
                           std::to_string(count) + " where " + std::to_string(width - filled) + " pixels are left";
                const uint64_t need = run ? 1 : count;
                if (bytes.size() - at < need) return truncated;
                at += size_t(need);
                filled += count;
            }
    }
    return "";
}

}  // namespace

EquirectMap roomMap() {
    EquirectMap map{256, 128, {}};
    map.texels.resize(size_t(map.width) * map.height);
    constexpr int kSub = 4;  // samples per texel and axis
    for (uint32_t y = 0; y < map.height; ++y)
        for (uint32_t x = 0; x < map.width; ++x) {
            glm::dvec3 sum(0.0);
            for (int j = 0; j < kSub; ++j)
                for (int i = 0; i < kSub; ++i) {
                    const double azimuth = 2.0 * M_PI * ((x + (i + 0.5) / kSub) / map.width - 0.5);
                    const double polar = M_PI * (y + (j + 0.5) / kSub) / map.height;
                    sum += roomRadiance({std::sin(polar) * std::sin(azimuth), std::cos(polar),
                                         -std::sin(polar) * std::cos(azimuth)});
                }
            map.texels[size_t(y) * map.width + x] = glm::vec3(sum / double(kSub * kSub));
        }
    return map;
}

EquirectMap readHdrMap(const std::string& path) {
    return decodeHdrMap(readInputFile(path, kMaxHdrBytes, "larger than 1 GiB"), path);
}

EquirectMap decodeHdrMap(const std::vector<unsigned char>& bytes, const std::string& path) {
    if (bytes.size() > kMaxHdrBytes) throw Error(path + ": larger than 1 GiB");
    if (bytes.empty()) throw Error(path + ": empty file, not a Radiance HDR image");
    const int size = int(bytes.size());
    if (!stbi_is_hdr_from_memory(bytes.data(), size))
        throw Error(path + ": not a Radiance HDR (.hdr) image");
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), size, &w, &h, &channels) || w <= 0 || h <= 0)
        throw Error(path + ": a Radiance HDR header illum cannot read");
    if (uint32_t(w) > kMaxHdrWidth || uint32_t(h) > kMaxHdrHeight)
        throw Error(path + ": " + std::to_string(w) + " x " + std::to_string(h) + " is larger than illum takes (" +
                    std::to_string(kMaxHdrWidth) + " x " + std::to_string(kMaxHdrHeight) + ")");
    if (std::string problem = hdrDataProblem(bytes, uint32_t(w), uint32_t(h)); !problem.empty())
        throw Error(path + ": " + problem);
    float* pixels = stbi_loadf_from_memory(bytes.data(), size, &w, &h, &channels, 3);
    if (!pixels) throw Error(path + ": could not be decoded: " + stbi_failure_reason());
    EquirectMap map{uint32_t(w), uint32_t(h), {}};
    map.texels.resize(size_t(w) * size_t(h));
    bool bounded = true;  // each channel: NaN fails the comparison too
    for (size_t i = 0; i < map.texels.size(); ++i) {
        map.texels[i] = glm::vec3(pixels[3 * i], pixels[3 * i + 1], pixels[3 * i + 2]);
        for (int k = 0; k < 3; ++k) bounded &= map.texels[i][k] <= kMaxHdrRadiance;
        map.texels[i] = glm::max(map.texels[i], glm::vec3(0.0f));
    }
    stbi_image_free(pixels);
    if (!bounded) throw Error(path + ": holds radiance that is not finite or over 1e30, which illum refuses");
    return map;
}

std::shared_ptr<const Environment> loadEnvironment(const std::string& choice) {
    if (choice == "none") return nullptr;
    if (choice == "room") {
        static const std::shared_ptr<const Environment> room = prefilterEnvironment("room", roomMap());
        return room;
    }
    return prefilterEnvironment(choice, readHdrMap(choice));
}

}  // namespace illum
