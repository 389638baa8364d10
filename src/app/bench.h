// `illum bench`: how shading cost grows with the number of lights, per
// method, culling mode and G-buffer layout, from GPU timestamps (warm-up, then the median of
// several frames). docs/benchmarks.md has results.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "renderer.h"
#include "scene_loader.h"
#include "startup_phases.h"

namespace illum {

struct BenchCommand {
    std::string scene = "builtin:city";
    SceneOptions sceneOptions;  // --camera, --scene
    std::vector<uint32_t> lights = {1, 16, 256, 1024, 4096, 16384, 65536};
    std::vector<Shading> shadings = {Shading::Phong};
    std::vector<Culling> cullings = {Culling::None, Culling::Tiled};
    std::vector<GBuffer> gbuffers = {RenderSettings{}.gbuffer};
    uint32_t width = 1280, height = 720;
    std::optional<float> lightRange;  // else chosen per count so that a pixel sees lightsPerPixel
    double lightsPerPixel = 30.0;
    uint32_t frames = 5, warmup = 2;
    uint32_t depth = kDefaultDepth;  // --depth: whitted's
    uint64_t seed = 1;
    std::string csv, json, plot;
    std::string device;
    RayPath rays = RayPath::Auto;  // --rays
    bool validation = false;
    bool pipelineCache = true;  // --no-pipeline-cache: false
    bool quiet = false;  // --quiet: no progress on stderr
};

// One benchmark row: a combination and one pass.
struct BenchRow {
    Shading shading;
    Culling culling;
    GBuffer gbuffer;  // the layout rasterised (auto resolved)
    uint32_t lights;
    std::string pass;  // gbuffer, cull, shade (light points included), total
    uint32_t frames;
    double medianMs, minMs, maxMs;
    double meanLightsPerPixel;  // lights in the tile lists, per covered pixel
    uint32_t maxLightsPerPixel;  // the longest tile list
    double cpuMedianMs;          // wall time per frame on the CPU (submit to fence), the combination's
    // Whitted only (else 0): the reflected, refracted and shadow rays a frame
    // traced, per pixel of the image, and per second of the shade pass's median.
    double raysPerPixel = 0.0;
    double raysPerSecond = 0.0;
};

struct BenchReport {
    std::string device, driver, scene;
    uint32_t width = 0, height = 0;
    size_t triangles = 0;
    bool shadows = false;  // --shadows on: every light casts shadows (a column of every row)
    size_t gbuffers = 1;   // how many layouts were measured (the plot names them only if several)
    std::vector<BenchRow> rows;
    std::vector<float> ranges;  // the lights' range, per light count
    std::vector<std::string> notes;
    // What the run did besides its timed frames, each phase once (startup_phases.h):
    // the device, the scene, the upload, the rays' structure, each pipeline.
    std::vector<StartupPhase> startup;
};

int runBench(const BenchCommand& command);

// The report's files (tested on their own).
std::string benchCsv(const BenchReport& report);
std::string benchJson(const BenchReport& report, const BenchCommand& command);
std::string benchSvg(const BenchReport& report);
// How wide benchSvg takes a character of its subtitle to be, in pixels: at
// 12 px, sans-serif's widest run of mixed text (DejaVu Sans: about 7.5).
inline constexpr double kSubtitleCharacterWidth = 7.5;

}  // namespace illum
