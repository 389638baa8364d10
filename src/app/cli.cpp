#include "cli.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <limits>

#include "cli_support.h"
#include "errors.h"

namespace illum {
namespace {

// A flag is one call, its help beside its parsing.
using Parse = std::function<void(const std::string& flag, const std::string& value)>;
using ParseList = std::function<void(const std::string& flag, const std::vector<std::string>& items)>;

// --flag VALUE (or --flag=VALUE); given twice, the last one counts.
CLI::Option* value(CLI::App& app, const std::string& flag, const std::string& type, const std::string& help,
                   const Parse& parse) {
    return app
        .add_option_function<std::string>(flag, [flag, parse](const std::string& v) { parse(flag, v); }, wrap(help))
        ->type_name(type)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

// --flag A,B,C: CLI11 splits at the commas.
CLI::Option* list(CLI::App& app, const std::string& flag, const std::string& type, const std::string& help,
                  const ParseList& parse) {
    return app
        .add_option_function<std::vector<std::string>>(
            flag, [flag, parse](const std::vector<std::string>& items) { parse(flag, items); }, wrap(help))
        ->type_name(type)
        ->delimiter(',')
        ->allow_extra_args(false);
}

// A command's own default as its help shows it, so that the two cannot drift.
std::string shownNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof(text), "%g", value);
    return text;
}
std::string shownSize(uint32_t width, uint32_t height) { return std::to_string(width) + "x" + std::to_string(height); }
template <typename T, typename Show>
std::string shownList(const std::vector<T>& items, Show show) {
    std::string list;
    for (const T& item : items) list += (list.empty() ? "" : ",") + std::string(show(item));
    return list;
}

template <typename Enum, size_t N>
std::vector<Enum> parseChoices(const std::string& flag, const std::vector<std::string>& items,
                               const NameTable<Enum, N>& table, const char* what) {
    std::vector<Enum> values;
    for (const std::string& item : items) values.push_back(parseChoice(flag, item, table, what));
    return values;
}

const char* const kSceneHelp =
    "a scene file (.json), a glTF model (.gltf or .glb, with its own camera and lights, or a fitted camera and a "
    "default light), or builtin:NAME: builtin:default, builtin:shapes, builtin:gallery (mirrors and glass, for "
    "whitted), or builtin:city?blocks=N&detail=D (many boxes and spheres, for benchmarks)";

const char* const kGBufferHelp =
    "what the raster pass leaves for shading: visibility, the triangle ids, from which the surface is "
    "recovered; attributes, also the position and normal as the rasteriser interpolated them (Gouraud, where no "
    "material is textured or coloured per vertex: its colour); auto, the faster of the two on lavapipe "
    "(attributes for Phong, Whitted and that Gouraud, visibility otherwise). The same pixels within rounding; "
    "docs/design.md compares their speed";

const char* const kDepthHelp =
    "whitted's bounces: a hit at depth k (the pixel's own is 0) casts its reflected and refracted rays only if "
    "k < D, so 0 is phong with the same shadows";

// SCENE, --seed, --camera, --scene, --shadows, --environment, --background, --background-blur, --rays,
// --device, --validation and --no-pipeline-cache, which every command that renders takes.
template <typename Command>
void addCommon(CLI::App& app, Command& command, const std::string& sceneHelp) {
    app.add_option("SCENE", command.scene, wrap(sceneHelp + " (default " + command.scene + ")"));
    value(app, "--seed", "S", "seed of the procedural lights (default " + std::to_string(command.seed) + ")", [&](const std::string& flag, const std::string& v) {
        command.seed = parseInteger<uint64_t>(flag, v, 0, std::numeric_limits<uint64_t>::max());
    });
    value(app, "--camera", "fit|N|NAME",
          "the view: fit (from the front and 10 degrees above, the scene spanning 90% of the view's width or "
          "height, centred), or a glTF camera the scene places, by "
          "index or name (default: the scene's own camera, else fit)",
          [&](const std::string& flag, const std::string& v) {
              if (v.empty()) throw UsageError(flag + ": needs fit, a camera index or a camera name");
              command.sceneOptions.camera = v;
          });
    value(app, "--scene", "N", "which scene of a glTF file to show (default: the file's 'scene', else 0)",
          [&](const std::string& flag, const std::string& v) {
              command.sceneOptions.scene = parseInteger<uint32_t>(flag, v, 0, std::numeric_limits<uint32_t>::max());
          });
    value(app, "--shadows", choices(kShadowChoiceNames),
          "shadow rays for every light (on), none (off), or the lights the scene file marks \"shadows\": true "
          "(scene, the default; glTF and procedural lights cast none). Any device casts them (--rays)",
          [&](const std::string& flag, const std::string& v) {
              command.sceneOptions.shadows = parseChoice(flag, v, kShadowChoiceNames, "shadow choice");
          });
    value(app, "--environment", "none|room|FILE.hdr",
          "light from the surroundings: room, a studio built in; an equirectangular Radiance .hdr; or none, the "
          "scene's constant ambient. It lights every method (ambient k_a E(N) and a specular term) but casts no "
          "shadows (default: the scene file's \"environment\", else room for a glTF model and none for the rest)",
          [&](const std::string& flag, const std::string& v) {
              if (v.empty()) throw UsageError(flag + ": needs none, room or a .hdr file");
              command.sceneOptions.environment = v;
          });
    value(app, "--background", choices(kBackgroundNames),
          "what shows where no surface is: the environment, or the scene's colour (default: environment where "
          "there is one)",
          [&](const std::string& flag, const std::string& v) {
              command.sceneOptions.background = parseChoice(flag, v, kBackgroundNames, "background");
          });
    value(app, "--background-blur", "B",
          "blur the environment behind the scene, from 0 (sharp, the default) to 1 (its widest lobe), in the "
          "prefiltered ladder's 8 steps",
          [&](const std::string& flag, const std::string& v) {
              double blur = parseNumber(flag, v, "a number");
              if (!(blur >= 0.0 && blur <= 1.0)) throw UsageError(flag + ": " + v + " is not in [0, 1]");
              command.sceneOptions.backgroundBlur = blur;
          });
    value(app, "--rays", choices(kRayPathNames),
          "how shadow rays are cast: query, by the device's ray queries (VK_KHR_ray_query); compute, through the "
          "scene's BVH in a compute shader, on any device; auto, the default, the path 'illum devices' names "
          "for the device: query where it has ray queries, unless compute was measured faster there (as on "
          "lavapipe). The same images but at occluders' edges",
          [&](const std::string& flag, const std::string& v) {
              command.rays = parseChoice(flag, v, kRayPathNames, "ray path");
          });
    value(app, "--device", "NAME|INDEX",
          "the Vulkan device to use (see 'illum devices'; default: a discrete GPU if there is one)",
          [&](const std::string&, const std::string& v) { command.device = v; });
    app.add_flag("--validation", command.validation,
                 wrap("enable the Khronos validation layer; any message it reports makes the command fail"));
    app.add_flag_function(
        "--no-pipeline-cache", [&](std::int64_t) { command.pipelineCache = false; },
        wrap("neither read nor write the pipelines' cache on disk ($XDG_CACHE_HOME/illum, else ~/.cache/illum: "
             "what the driver compiled, one file per device and driver, remade when illum's shaders change)"));
}

// --depth, which every command that renders takes.
void addDepth(CLI::App& app, uint32_t& depth) {
    value(app, "--depth", "D",
          std::string(kDepthHelp) + " (default " + std::to_string(depth) + ", at most " + std::to_string(kMaxDepth) + ")",
          [&](const std::string& flag, const std::string& v) { depth = parseInteger<uint32_t>(flag, v, 0, kMaxDepth); });
}

// The flags `render`, `demo` and `explain` share.
template <typename Command>
void addSceneView(CLI::App& app, Command& command, const std::string& sizeHelp) {
    value(app, "--specular", choices(kSpecularNames),
          "specular term: Blinn N.H or Phong V.R (default " + std::string(specularName(command.settings.specular)) + ")",
          [&](const std::string& flag, const std::string& v) {
              command.settings.specular = parseChoice(flag, v, kSpecularNames, "term");
          });
    value(app, "--size", "WxH", sizeHelp + " (default " + shownSize(command.settings.width, command.settings.height) + ")",
          [&](const std::string& flag, const std::string& v) {
              parseSize(flag, v, command.settings.width, command.settings.height);
          });
    value(app, "--lights", "N", "add N seeded point lights spread over the scene",
          [&](const std::string& flag, const std::string& v) {
              command.proceduralLights = parseInteger<uint32_t>(flag, v, 0, 1u << 24);
          });
    value(app, "--gbuffer", choices(kGBufferNames), std::string(kGBufferHelp) + " (default " +
                                                        gbufferName(command.settings.gbuffer) + ")",
          [&](const std::string& flag, const std::string& v) {
              command.settings.gbuffer = parseChoice(flag, v, kGBufferNames, "layout");
          });
    addDepth(app, command.settings.depth);
    addCommon(app, command, kSceneHelp);
}

// --view, which `render` and `demo` take.
template <typename Command>
void addView(CLI::App& app, Command& command) {
    value(app, "--view", choices(kViewNames),
          "what to show: the model's sum (default), the normal or position (scaled to the scene's bounds) as a "
          "colour, or one term of the sum",
          [&](const std::string& flag, const std::string& v) {
              command.settings.view = parseChoice(flag, v, kViewNames, "view");
          });
}

// --time, which `render` and `explain` take.
template <typename Command>
void addTime(CLI::App& app, Command& command) {
    value(app, "--time", "T",
          "the lights as 'illum demo' animates them, T seconds in (they turn 0.5 rad/s about the scene's centre)",
          [&](const std::string& flag, const std::string& v) { command.time = parseNumber(flag, v, "a number of seconds"); });
}

// --tonemap and --exposure, which `render`, `demo` and `explain` take.
void addTone(CLI::App& app, ToneChoice& tone, const std::string& where) {
    value(app, "--tonemap", choices(kToneMapNames),
          "how the linear sum becomes a displayed value " + where +
              ": clip each channel at 1, or neutral, the Khronos PBR Neutral tone mapper, which keeps colours up to "
              "0.8 and rolls brighter ones off toward white without a hue shift (default: neutral for a glTF "
              "model, clip for the rest)",
          [&](const std::string& flag, const std::string& v) { tone.map = parseChoice(flag, v, kToneMapNames, "tone map"); });
    value(app, "--exposure", "EV",
          "scale the sum by 2^EV before --tonemap " + where + ", -20 to 20 (default 0)",
          [&](const std::string& flag, const std::string& v) {
              double ev = parseNumber(flag, v, "a number of stops");
              if (!(ev >= -20.0 && ev <= 20.0)) throw UsageError(flag + ": " + v + " is not in [-20, 20]");
              tone.exposure = ev;
          });
}

void declareRender(CLI::App& app, RenderCommand& command) {
    app.footer(wrap("Exit status: 0 on success, 2 for a usage error, 1 for anything else. On failure no output file "
                    "is written.", kHelpWidth));
    list(app, "--shading", choices(kShadingNames),
         "shading method: a polygon method (flat, gouraud, phong) or whitted, ray tracing (default " +
             shownList(command.shadings, shadingName) +
             "); a list such as flat,gouraud,phong,whitted renders each method and puts them side by side, left to "
             "right",
         [&](const std::string& flag, const std::vector<std::string>& items) {
             command.shadings = parseChoices(flag, items, kShadingNames, "method");
         });
    addView(app, command);
    addSceneView(app, command, "image size in pixels, of each panel");
    value(app, "-o,--output", "FILE",
          ".png (8-bit, as --tonemap maps it) or .pfm (32-bit float: the linear sum, unclamped, with no "
          "--exposure or --tonemap) (default " + command.output + ")",
          [&](const std::string&, const std::string& v) {
              if (!isSupportedImagePath(v)) throw UsageError("--output: '" + v + "' must end in .png or .pfm");
              command.output = v;
          });
    value(app, "--encoding", choices(kEncodingNames),
          "PNG values: sRGB-encoded (default) or the clamped linear value as is",
          [&](const std::string& flag, const std::string& v) {
              command.encoding = parseChoice(flag, v, kEncodingNames, "encoding");
          });
    addTone(app, command.tone, "in a .png");
    addTime(app, command);
    value(app, "--samples", "N",
          "anti-aliasing: N samples per pixel on a regular sqrt(N) x sqrt(N) grid (the image rendered sqrt(N) "
          "times larger), averaged in linear light; N is 1, 4, 9, 16, 25, 36, 49 or 64 (default " +
              std::to_string(command.samples) + ")",
          [&](const std::string& flag, const std::string& v) {
              uint32_t n = parseInteger<uint32_t>(flag, v, 1, 64);
              uint32_t side = 1;
              while (side * side < n) ++side;
              if (side * side != n) throw UsageError(flag + ": " + v + " is not a square (1, 4, 9, ... 64)");
              command.samples = n;
          });
    app.add_flag("--verbose", command.verbose,
                 wrap("also print, on stderr, where the time went before the first frame (the device, the scene's "
                      "file, its upload, the rays' structure, each pipeline, with the driver's own time) and in "
                      "each frame, and the wall time; the phases add up to it"));
}

void declareDemo(CLI::App& app, DemoCommand& command) {
    app.footer(R"(controls:
  mouse     left drag orbits, right or middle drag pans, the wheel zooms;
            a left click on an object shows its material in the panel;
            Ctrl+click explains the pixel: the model's sum, term by term,
            in the panel, the light that adds most marked in the view
  1 2 3 4   flat, Gouraud, Phong, Whitted B     Blinn-Phong / Phong specular
  + -       double / halve the procedural lights
  space     pause the lights' animation   R     reset the camera
  S         split view: the four methods  V     next debug view
  H         shadows: as the scene says, on, off
  C         tiled light culling on / off (the same pixels; faster with many
            lights that have a range, such as the procedural ones)
  U         show / hide the panel         P, F12  screenshot (illum-DATE-TIME.png)
  Esc       quit

Without a screen (CI), run it under xvfb-run. Exit status as for 'illum render'.)");
    value(app, "--shading", choices(kShadingNames),
          "the starting method (default " + std::string(shadingName(command.settings.shading)) + ")",
          [&](const std::string& flag, const std::string& v) {
              if (v.find(',') != std::string::npos) throw UsageError("--shading: give one method (--split shows all four)");
              command.settings.shading = parseChoice(flag, v, kShadingNames, "method");
          });
    app.add_flag("--split", command.split, "flat, Gouraud, Phong and Whitted side by side");
    addView(app, command);
    addTone(app, command.tone, "on screen");
    addSceneView(app, command, "the window's size in pixels");
    value(app, "--present", choices(kPresentModeNames),
          "presentation (default " + std::string(presentModeName(command.present)) +
              "; falls back to fifo where the mode is not offered; frames shown through X shared memory, see "
              "--shared-memory, are paced by no mode)",
          [&](const std::string& flag, const std::string& v) {
              command.present = parseChoice(flag, v, kPresentModeNames, "mode");
          });
    value(app, "--shared-memory", choices(kSharedMemoryNames),
          "auto: on a CPU device (lavapipe) and an X server without DRI3 (Xvfb, VNC), show frames through X "
          "shared memory, where the swapchain would send each through the X connection (unpaced, as the "
          "swapchain is there); off: always the swapchain (default " +
              std::string(nameOf(kSharedMemoryNames, command.sharedMemory)) + ")",
          [&](const std::string& flag, const std::string& v) {
              command.sharedMemory = parseChoice(flag, v, kSharedMemoryNames, "choice");
          });
    value(app, "--scale", "F",
          "shade each view at F times its size on screen (each side, 0.1 to 1), upscaled when presenting: fewer "
          "pixels for a slow device (default 1)",
          [&](const std::string& flag, const std::string& v) {
              double f = parseNumber(flag, v, "a number");
              if (!(f >= 0.1 && f <= 1.0)) throw UsageError(flag + ": " + v + " is not in [0.1, 1]");
              command.scale = f;
          });
    value(app, "--target-ms", "T",
          "adjust the scale, twice a second, to hold a frame time of T ms (between 0.1 and --scale)",
          [&](const std::string& flag, const std::string& v) { command.targetMs = parsePositive(flag, v); });
    app.add_flag_callback("--no-ui", [&] { command.ui = false; }, "hide the panel (U shows it)");
    app.add_flag("--paused", command.paused, "start with the lights' animation paused");
    value(app, "--frames", "N", "render N frames, then exit", [&](const std::string& flag, const std::string& v) {
        command.frames = parseInteger<uint32_t>(flag, v, 1, 1u << 30);
    });
    value(app, "--screenshot", "FILE.png", "with --frames: save the last frame as shown",
          [&](const std::string& flag, const std::string& v) { command.screenshot = requireSuffix(flag, v, ".png"); });
    app.add_option_function<std::vector<std::string>>(
           "--at",
           [&](const std::vector<std::string>& actions) {
               for (const std::string& a : actions) command.actions.push_back(parseDemoAction(a));
           },
           wrap("scripted input, for tests and recordings; repeatable. ACTION is key:NAME (1 2 3 4 b plus minus space r "
                "p f12 s h v u c escape), resize:WxH, screenshot:FILE.png (that frame waits for any pipeline it needs), "
                "memory:LABEL (prints the resident memory on stdout, once no pipeline is being compiled), or explain:X,Y (a Ctrl+click at that pixel; the explanation also goes to stdout)"))
        ->type_name("FRAME:ACTION")
        ->allow_extra_args(false);
}

void declareExplain(CLI::App& app, ExplainCommand& command) {
    app.footer(wrap("The numbers are the model's, evaluated in double precision on the CPU exactly as the chosen "
                    "method evaluates it on the GPU (the tests hold the two within 1e-3); the GPU's value is read "
                    "back from a render of the same settings. Text lists at most 12 lights per evaluation, the "
                    "largest first; --json lists every one. Exit status: 0 on success, 2 for a usage error (a pixel "
                    "or row outside the image among them), 1 for anything else.",
                    kHelpWidth));
    value(app, "--pixel", "X,Y",
          "explain this pixel: X, Y count from the image's top-left pixel, as in the PNG 'illum render' writes",
          [&](const std::string& flag, const std::string& v) {
              size_t comma = v.find(',');
              if (comma == std::string::npos) throw UsageError(flag + ": '" + v + "' is not X,Y");
              command.pixel = glm::uvec2(parseInteger<uint32_t>(flag, v.substr(0, comma), 0, 65535),
                                         parseInteger<uint32_t>(flag, v.substr(comma + 1), 0, 65535));
          });
    value(app, "--row", "Y", "profile image row Y (0 at the top): each method's intensity along it, as CSV on "
          "stdout, or in --plot and --csv",
          [&](const std::string& flag, const std::string& v) { command.row = parseInteger<uint32_t>(flag, v, 0, 65535); });
    list(app, "--shading", choices(kShadingNames),
         "with --pixel: the method to explain (default " + std::string(shadingName(command.settings.shading)) +
             "); with --row: the methods to profile, comma-separated (default " +
             shownList(command.rowShadings, shadingName) + ")",
         [&](const std::string& flag, const std::vector<std::string>& items) {
             command.rowShadings = parseChoices(flag, items, kShadingNames, "method");
             command.settings.shading = command.rowShadings.front();
             if (command.rowShadings.size() > 1) command.shadingList = true;
         });
    addSceneView(app, command, "the render's size in pixels");
    addTone(app, command.tone, "in its 8-bit value");
    addTime(app, command);
    app.add_flag("--json", command.json, wrap("with --pixel: the same explanation as JSON on stdout"));
    value(app, "--plot", "FILE.svg", "with --row: the profiles as a line chart, triangle edges marked",
          [&](const std::string& flag, const std::string& v) { command.plot = requireSuffix(flag, v, ".svg"); });
    value(app, "--csv", "FILE", "with --row: the profiles as CSV (x, triangle, edge, then R, G, B, luminance per method)",
          [&](const std::string&, const std::string& v) { command.csv = v; });
    value(app, "--channel", choices(kChannelNames),
          "with --plot: what the chart shows (default " + std::string(nameOf(kChannelNames, command.channel)) + ")",
          [&](const std::string& flag, const std::string& v) {
              command.channel = parseChoice(flag, v, kChannelNames, "channel");
          });
}

// The checks across explain's flags, once they are all read.
void checkExplain(const ExplainCommand& c) {
    if (c.pixel.has_value() == c.row.has_value()) throw UsageError("explain: give --pixel X,Y or --row Y (one of them)");
    const uint32_t w = c.settings.width, h = c.settings.height;
    if (c.pixel && (c.pixel->x >= w || c.pixel->y >= h))
        throw UsageError("--pixel: " + std::to_string(c.pixel->x) + "," + std::to_string(c.pixel->y) +
                         " is outside the " + std::to_string(w) + "x" + std::to_string(h) + " image (0.." +
                         std::to_string(w - 1) + ", 0.." + std::to_string(h - 1) + ")");
    if (c.row && *c.row >= h)
        throw UsageError("--row: " + std::to_string(*c.row) + " is outside the " + std::to_string(w) + "x" +
                         std::to_string(h) + " image (rows 0.." + std::to_string(h - 1) + ")");
    if (c.pixel && c.shadingList) throw UsageError("--shading: --pixel explains one method; give one");
    if (c.pixel && (!c.plot.empty() || !c.csv.empty()))
        throw UsageError(std::string(c.plot.empty() ? "--csv" : "--plot") + ": goes with --row, not --pixel");
    if (c.row && c.json) throw UsageError("--json: goes with --pixel; --row gives --csv");
}

void declareBench(CLI::App& app, BenchCommand& command) {
    list(app, "--lights", "N",
         "light counts, comma-separated (default " + shownList(command.lights, [](uint32_t n) { return std::to_string(n); }) + ")",
         [&](const std::string& flag, const std::vector<std::string>& items) {
             command.lights.clear();
             for (const std::string& item : items) command.lights.push_back(parseInteger<uint32_t>(flag, item, 1, 1u << 24));
         });
    list(app, "--shading", choices(kShadingNames),
         "the methods to measure, comma-separated (default " + shownList(command.shadings, shadingName) + ")",
         [&](const std::string& flag, const std::vector<std::string>& items) {
             command.shadings = parseChoices(flag, items, kShadingNames, "method");
         });
    list(app, "--culling", choices(kCullingNames),
         "comma-separated: every light, or only those that can reach: Phong loops over its 16x16 tile's list, flat and Gouraud over "
         "the light-grid cell of each face or vertex (default " + shownList(command.cullings, cullingName) + ")",
         [&](const std::string& flag, const std::vector<std::string>& items) {
             command.cullings = parseChoices(flag, items, kCullingNames, "mode");
         });
    list(app, "--gbuffer", choices(kGBufferNames),
         std::string(kGBufferHelp) + "; comma-separated (default " + shownList(command.gbuffers, gbufferName) + ")",
         [&](const std::string& flag, const std::vector<std::string>& items) {
             command.gbuffers = parseChoices(flag, items, kGBufferNames, "layout");
         });
    value(app, "--size", "WxH", "(default " + shownSize(command.width, command.height) + ")",
          [&](const std::string& flag, const std::string& v) { parseSize(flag, v, command.width, command.height); });
    value(app, "--light-range", "R",
          "every light's range (default: chosen for each count, by measuring, so that the tile lists hold "
          "--lights-per-pixel lights per pixel on average)",
          [&](const std::string& flag, const std::string& v) { command.lightRange = float(parsePositive(flag, v)); });
    value(app, "--lights-per-pixel", "T", "(default " + shownNumber(command.lightsPerPixel) + ")",
          [&](const std::string& flag, const std::string& v) { command.lightsPerPixel = parsePositive(flag, v); });
    value(app, "--frames", "K", "timed frames per combination (default " + std::to_string(command.frames) + ")", [&](const std::string& flag, const std::string& v) {
        command.frames = parseInteger<uint32_t>(flag, v, 1, 100000);
    });
    value(app, "--warmup", "W", "untimed frames first (default " + std::to_string(command.warmup) + ")", [&](const std::string& flag, const std::string& v) {
        command.warmup = parseInteger<uint32_t>(flag, v, 0, 100000);
    });
    value(app, "--csv", "FILE", "one row per combination and pass (gbuffer, cull, shade, total)",
          [&](const std::string&, const std::string& v) { command.csv = v; });
    value(app, "--json", "FILE", "the same rows, the device and the settings",
          [&](const std::string&, const std::string& v) { command.json = v; });
    value(app, "--plot", "FILE.svg",
          "two log-log charts against lights: the total time per frame, and cull + shade in ns per "
          "pixel-light (the plain and tiled loops compared directly)",
          [&](const std::string& flag, const std::string& v) { command.plot = requireSuffix(flag, v, ".svg"); });
    app.add_flag("--quiet", command.quiet,
                 wrap("no progress on stderr (else a progress line where stderr is a terminal, and a line per "
                      "finished combination where it is not)"));
    addDepth(app, command.depth);
    addCommon(app, command, "as for 'illum render'; its own lights are dropped");
}

CLI::App& subcommand(CLI::App& app, const char* name, const char* description) {
    CLI::App* sub = app.add_subcommand(name, description);
    sub->allow_extras();  // refuseLeftover says what is wrong with them
    sub->get_formatter()->column_width(kHelpColumn);
    return *sub;
}

// The whole command line, bound to the five commands.
struct CommandLine {
    CLI::App app{wrap("illum: the classic local illumination models (Phong, Blinn-Phong; flat, Gouraud and Phong "
                      "shading) over many lights, on any Vulkan 1.3 device.",
                      kHelpWidth),
                 "illum"};
    RenderCommand render;
    DemoCommand demo;
    BenchCommand bench;
    ExplainCommand explain;
    DevicesCommand devices;
    bool version = false;
    CLI::App* renderApp;
    CLI::App* demoApp;
    CLI::App* benchApp;
    CLI::App* explainApp;
    CLI::App* devicesApp;

    CommandLine() {
        app.footer("'illum <command> --help' describes each command.");
        app.require_subcommand(0, 1);
        app.allow_extras();
        app.add_flag("--version", version,
                     wrap("print illum's version and commit, the Vulkan loader's version, and the device and driver "
                          "that 'illum render' would use"));
        renderApp = &subcommand(app, "render", "render a scene to an image file (headless)");
        declareRender(*renderApp, render);
        demoApp = &subcommand(app, "demo", "show a scene in a window and change it live");
        declareDemo(*demoApp, demo);
        benchApp = &subcommand(app, "bench", "measure shading cost against the number of lights");
        benchApp->footer(wrap("Measures the GPU time of each pass against the number of lights, for each shading "
                              "method and culling mode: W warm-up frames, then K timed frames, reported as median, "
                              "min and max (timestamp queries), and CPU wall time per frame. The lights are seeded "
                              "point lights spread over the scene, each with a range (beyond it a light contributes "
                              "exactly nothing, so culling changes no pixel). Progress goes to stderr (on a terminal "
                              "one line kept up to date; else a line per finished combination; none with --quiet), "
                              "the table to stdout.",
                              kHelpWidth));
        declareBench(*benchApp, bench);
        explainApp = &subcommand(app, "explain", "the model's sum at one pixel, term by term; intensity along a row");
        declareExplain(*explainApp, explain);
        devicesApp = &subcommand(app, "devices", "list the Vulkan devices and whether illum can use each");
        devicesApp->footer(
            wrap("Says whether illum can use each device and why, and which one 'illum render' would choose.", kHelpWidth));
        devicesApp->add_flag("--validation", devices.validation, "enable the Khronos validation layer");
    }
};

}  // namespace

std::string mainHelp() { return CommandLine().app.help(); }

namespace {

CommandDescription describe(const CLI::App& app, const std::string& name) {
    CommandDescription d{name, app.get_description(), app.get_footer(), {}, {}};
    for (const CLI::Option* option : app.get_options()) {
        FlagDescription flag{{}, option->get_type_size() == 0 ? "" : option->get_type_name(), option->get_description()};
        for (const std::string& s : option->get_snames()) flag.names.push_back("-" + s);
        for (const std::string& l : option->get_lnames()) flag.names.push_back("--" + l);
        if (flag.names.empty()) {
            flag.names.push_back(option->get_name());
            d.positionals.push_back(std::move(flag));
        } else {
            d.flags.push_back(std::move(flag));
        }
    }
    return d;
}

}  // namespace

std::vector<CommandDescription> describeCommandLine() {
    CommandLine line;
    std::vector<CommandDescription> commands = {describe(line.app, "illum")};
    for (CLI::App* sub : {line.renderApp, line.demoApp, line.benchApp, line.explainApp, line.devicesApp})
        commands.push_back(describe(*sub, sub->get_name()));
    return commands;
}

std::vector<std::string> valueChoices(const std::string& typeName) {
    std::string words = typeName.substr(0, typeName.find(' '));  // "a|b|c ...": a list of them
    std::vector<std::string> choices;
    if (words.find('|') == std::string::npos) return choices;
    size_t start = 0;
    while (start <= words.size()) {
        size_t end = words.find('|', start);
        std::string word = words.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (!word.empty() && std::none_of(word.begin(), word.end(), [](char c) { return c >= 'A' && c <= 'Z'; }))
            choices.push_back(word);
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return choices;
}

Command parseCommandLine(const std::vector<std::string>& args) {
    CommandLine line;
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    try {
        line.app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        for (CLI::App* sub : {line.renderApp, line.demoApp, line.benchApp, line.explainApp, line.devicesApp})
            if (sub->parsed()) return HelpRequest{commandHelp(*sub)};
        return HelpRequest{line.app.help()};
    } catch (const CLI::ParseError& e) {
        throw translate(e);
    }
    for (CLI::App* sub : {line.renderApp, line.demoApp, line.benchApp, line.explainApp, line.devicesApp}) {
        if (sub->parsed() && line.version) throw UsageError("--version: takes no command (got '" + sub->get_name() + "')");
        if (sub->parsed()) refuseLeftover(*sub, sub->remaining());
    }
    if (line.renderApp->parsed()) return line.render;
    if (line.demoApp->parsed()) {
        if (!line.demo.screenshot.empty() && line.demo.frames == 0)
            throw UsageError("--screenshot: needs --frames N (the screenshot is of the last frame)");
        return line.demo;
    }
    if (line.benchApp->parsed()) return line.bench;
    if (line.explainApp->parsed()) {
        checkExplain(line.explain);
        return line.explain;
    }
    if (line.devicesApp->parsed()) return line.devices;
    std::vector<std::string> leftover = line.app.remaining();
    if (line.version) {
        if (!leftover.empty()) throw UsageError("--version: takes nothing after it (got '" + leftover.front() + "')");
        return VersionRequest{};
    }
    std::string command = leftover.empty() ? "" : leftover.front();
    std::string suggestion;
    for (const char* known : {"render", "demo", "bench", "explain", "devices"})
        if (editDistance(command, known) <= 2) suggestion = std::string("; did you mean ") + known + "?";
    throw UsageError("unknown command '" + command + "'" + suggestion + " (see 'illum --help')");
}

}  // namespace illum
