// The command line: `illum render`, `illum demo`, `illum bench`, `illum
// devices`, and their --help.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bench.h"
#include "demo.h"
#include "image_output.h"
#include "renderer.h"

namespace illum {

struct RenderCommand {
    std::string scene = "builtin:default";
    RenderSettings settings;          // settings.shading is ignored: see shadings
    std::vector<Shading> shadings = {Shading::Phong};  // several: panels side by side
    std::optional<uint32_t> proceduralLights;  // --lights N
    uint64_t seed = 1;
    std::string output = "illum.png";
    Encoding encoding = Encoding::Srgb;
    double time = 0.0;  // the lights as the demo's animation has them at this time
    std::string device;
    bool validation = false;
};

struct DevicesCommand {
    bool validation = false;
};

// Each parse function throws UsageError naming the flag; `help` is set when
// --help was asked for (nothing else is then read).
RenderCommand parseRender(const std::vector<std::string>& args, bool& help);
BenchCommand parseBench(const std::vector<std::string>& args, bool& help);
DemoCommand parseDemo(const std::vector<std::string>& args, bool& help);
DevicesCommand parseDevices(const std::vector<std::string>& args, bool& help);

// "shaded", "normals", ... as viewName() spells them; nullopt for anything else.
std::optional<View> parseView(const std::string& name);

extern const char* const kMainHelp;
extern const char* const kRenderHelp;
extern const char* const kDemoHelp;
extern const char* const kBenchHelp;
extern const char* const kDevicesHelp;

}  // namespace illum
