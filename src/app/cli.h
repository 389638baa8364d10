// The command line: `illum render`, `illum demo`, `illum bench`, `illum
// explain` and `illum devices`, declared once each with CLI11 (cli.cpp): each flag's parsing,
// its checks and its --help line are one declaration.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "bench.h"
#include "demo_command.h"
#include "explain.h"
#include "image_output.h"
#include "renderer.h"
#include "scene_loader.h"

namespace illum {

struct RenderCommand {
    std::string scene = "builtin:default";
    SceneOptions sceneOptions;  // --camera, --scene
    RenderSettings settings;          // settings.shading is ignored: see shadings
    std::vector<Shading> shadings = {Shading::Phong};  // several: panels side by side
    std::optional<uint32_t> proceduralLights;  // --lights N
    uint64_t seed = 1;
    std::string output = "illum.png";
    Encoding encoding = Encoding::Srgb;
    ToneChoice tone;  // --tonemap, --exposure: the PNG's
    double time = 0.0;  // the lights as the demo's animation has them at this time
    uint32_t samples = 1;  // --samples: a square; the image is rendered sqrt(samples) times larger and box-filtered
    std::string device;
    RayPath rays = RayPath::Auto;  // --rays
    bool validation = false;
};

struct DevicesCommand {
    bool validation = false;
};

// --help (of illum or of a command) was asked for, and this is the text.
struct HelpRequest {
    std::string text;
};

// `illum --version` (version.h).
struct VersionRequest {};

using Command =
    std::variant<HelpRequest, VersionRequest, RenderCommand, DemoCommand, BenchCommand, ExplainCommand, DevicesCommand>;

// The arguments after the program's name. Throws UsageError, one line that
// names the flag, for anything it cannot take.
Command parseCommandLine(const std::vector<std::string>& args);

// What `illum` with no arguments prints (to stderr, exit status 2).
std::string mainHelp();

}  // namespace illum
