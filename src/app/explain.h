// `illum explain`: the model's sum at one pixel, term by term, from the CPU
// reference (reference_pixel.h) beside the GPU's value for that pixel; and
// intensity profiles along an image row for each shading method, as an SVG
// chart and CSV (docs/explain.md shows both).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "reference_pixel.h"
#include "render_settings.h"
#include "scene.h"
#include "scene_loader.h"

namespace illum {

// What a row profile plots.
enum class Channel { Luminance, Red, Green, Blue };
inline constexpr NameTable<Channel, 4> kChannelNames{
    {{Channel::Luminance, "luminance"}, {Channel::Red, "red"}, {Channel::Green, "green"}, {Channel::Blue, "blue"}}};

struct ExplainCommand {
    std::string scene = "builtin:default";
    SceneOptions sceneOptions;  // --camera, --scene, --shadows
    RenderSettings settings;    // --pixel explains settings.shading
    ToneChoice tone;            // --tonemap, --exposure: the 8-bit value shown
    std::vector<Shading> rowShadings = {Shading::Flat, Shading::Gouraud, Shading::Phong};  // --row's methods
    bool shadingList = false;  // --shading gave several (only --row takes them)
    std::optional<uint32_t> proceduralLights;
    uint64_t seed = 1;
    double time = 0.0;
    std::string device;
    RayPath rays = RayPath::Auto;  // --rays
    bool validation = false;
    bool pipelineCache = true;  // --no-pipeline-cache: false
    std::optional<glm::uvec2> pixel;  // --pixel X,Y
    std::optional<uint32_t> row;      // --row Y
    bool json = false;                // --pixel: JSON on stdout
    std::string plot, csv;            // --row: the chart and the numbers
    Channel channel = Channel::Luminance;
};

int runExplain(const ExplainCommand& command);

// One explained pixel: the reference's account and the GPU's value there.
struct ExplainedPixel {
    uint32_t x = 0, y = 0;
    RenderSettings settings;
    Tone tone;  // how the 8-bit value shown is mapped (--tonemap, --exposure)
    reference::PixelExplanation model;
    std::optional<glm::dvec3> gpu;  // linear, read back from a render; the demo reads none
};

// The text `illum explain --pixel` prints, and its --json form (the same content).
std::string explanationText(const Scene& scene, const ExplainedPixel& pixel);
nlohmann::json explanationJson(const Scene& scene, const ExplainedPixel& pixel);

// The light whose term adds most (by luminance) to the pixel, or -1
// (Gouraud: the vertices' terms weighted as they are interpolated).
int strongestLight(const Scene& scene, const reference::PixelExplanation& pixel);

// Linear Rec. 709 luminance, 0.2126 R + 0.7152 G + 0.0722 B.
double luminance(const glm::dvec3& rgb);

// The reference's values along one image row, for each method.
struct RowProfile {
    uint32_t row = 0;
    RenderSettings settings;           // width, height, specular
    std::vector<Shading> shadings;
    std::vector<uint32_t> triangleIds;  // per pixel of the row: 0 background, else triangle + 1
    std::vector<std::vector<glm::dvec3>> values;  // [method][x], linear
};

RowProfile rowProfile(const Scene& scene, const RenderSettings& settings, const std::vector<Shading>& shadings,
                      uint32_t row, const std::vector<uint32_t>& triangleIds);
std::string rowProfileCsv(const RowProfile& profile);
// `title`: the chart's heading (the scene and the settings).
std::string rowProfileSvg(const RowProfile& profile, Channel channel, const std::string& title);

}  // namespace illum
