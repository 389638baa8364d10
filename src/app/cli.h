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
    bool pipelineCache = true;  // --no-pipeline-cache: false
    bool verbose = false;  // --verbose: the startup phases and the wall time (startup_phases.h)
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

// The command line as --help declares it, for what is generated from the
// same declarations (src/tools/: the man page, bash's completion), so that
// none of them can drift from --help.
struct FlagDescription {
    std::vector<std::string> names;  // "-h", "--help"; a positional: its name ("SCENE")
    std::string value;               // the value's type name ("flat|gouraud|phong|whitted ...", "WxH"); "" for a switch
    std::string help;                // as --help prints it, wrapped
};
struct CommandDescription {
    std::string name;         // "illum" itself first, then "render", "demo", ...
    std::string description;  // its one line in illum's --help
    std::string footer;       // what its --help adds at the end
    std::vector<FlagDescription> positionals, flags;
};
std::vector<CommandDescription> describeCommandLine();

// The words a value's type name offers as the choices, where it names some:
// "flat|gouraud|phong|whitted ..." gives flat, gouraud, phong and whitted.
// Placeholders (words with capitals: FILE.hdr, N, WxH) are no choices.
std::vector<std::string> valueChoices(const std::string& typeName);

}  // namespace illum
