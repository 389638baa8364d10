#include "cli.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

#include "errors.h"

namespace illum {

const char* const kMainHelp = R"(illum: the classic local illumination models (Phong, Blinn-Phong; flat, Gouraud
and Phong shading) over many lights, on any Vulkan 1.3 device.

usage: illum <command> [options]

commands:
  render    render a scene to an image file (headless)
  demo      show a scene in a window and change it live
  bench     measure shading cost against the number of lights
  devices   list the Vulkan devices and whether illum can use each

'illum <command> --help' describes each command.
)";

const char* const kRenderHelp = R"(usage: illum render [SCENE] [options]

Renders SCENE to an image file without a window.

SCENE is a scene file (.json), a glTF model (.gltf or .glb, rendered with its
own camera and lights, or a fitted camera and a default light), or
builtin:NAME: builtin:default (the default), builtin:shapes, or
builtin:city?blocks=N&detail=D (many boxes and spheres, for benchmarks).

options:
  --shading flat|gouraud|phong  polygon shading method (default phong); a list
                                such as flat,gouraud,phong renders each method
                                and puts them side by side, left to right
  --specular blinn|phong        specular term: Blinn N.H or Phong V.R (default blinn)
  --view shaded|normals|positions|ambient|diffuse|specular
                                what to show: the model's sum (default), the
                                normal or position (scaled to the scene's bounds)
                                as a colour, or one term of the sum
  --size WxH                    image size in pixels, of each panel (default 1280x720)
  --lights N                    add N seeded point lights spread over the scene
  --seed S                      seed for --lights (default 1)
  --output FILE                 .png (8-bit) or .pfm (32-bit float, linear,
                                unclamped) (default illum.png)
  --encoding srgb|linear        PNG values: sRGB-encoded (default) or the clamped
                                linear value as is
  --time T                      the lights as 'illum demo' animates them, T seconds
                                in (they turn 0.5 rad/s about the scene's centre)
  --device NAME|INDEX           the Vulkan device to use (see 'illum devices';
                                default: a discrete GPU if there is one)
  --validation                  enable the Khronos validation layer; any message
                                it reports makes the command fail
  --help                        show this help

Exit status: 0 on success, 2 for a usage error, 1 for anything else. On failure
no output file is written.
)";

const char* const kDemoHelp = R"(usage: illum demo [SCENE] [options]

Shows SCENE (as for 'illum render') in a window, with a panel to change the
shading method, the specular term, the materials and the lights live.

options:
  --shading flat|gouraud|phong  the starting method (default phong)
  --specular blinn|phong        the starting specular term (default blinn)
  --view VIEW                   shaded, normals, positions, ambient, diffuse, specular
  --split                       flat, Gouraud and Phong side by side
  --lights N, --seed S          N seeded point lights, as for 'illum render'
  --size WxH                    the window's size in pixels (default 1280x720)
  --present fifo|mailbox|immediate
                                presentation (default fifo; falls back to fifo
                                where the mode is not offered)
  --no-ui                       hide the panel (U shows it)
  --paused                      start with the lights' animation paused
  --frames N                    render N frames, then exit
  --screenshot FILE.png         with --frames: save the last frame as shown
  --at FRAME:ACTION             scripted input, for tests and recordings; repeatable.
                                ACTION is key:NAME (1 2 3 b plus minus space r p f12
                                s v u escape), resize:WxH, screenshot:FILE.png, or
                                memory:LABEL (prints the resident memory on stdout)
  --device NAME|INDEX, --validation   as for 'illum render'

controls:
  mouse     left drag orbits, right or middle drag pans, the wheel zooms;
            a left click on an object shows its material in the panel
  1 2 3     flat, Gouraud, Phong          B     Blinn-Phong / Phong specular
  + -       double / halve the procedural lights
  space     pause the lights' animation   R     reset the camera
  S         split view                    V     next debug view
  U         show / hide the panel         P, F12  screenshot (illum-DATE-TIME.png)
  Esc       quit

Without a screen (CI), run it under xvfb-run. Exit status as for 'illum render'.
)";

const char* const kBenchHelp = R"(usage: illum bench [SCENE] [options]

Measures the GPU time of each pass against the number of lights, for each
shading method and culling mode: W warm-up frames, then K timed frames,
reported as median, min and max (timestamp queries), and CPU wall time per
frame. The lights are seeded point lights spread over the scene, each with a
range (beyond it a light contributes exactly nothing, so culling changes no
pixel). A progress line goes to stderr and a table to stdout.

SCENE is as for 'illum render' (default builtin:city; its own lights are
dropped).

options:
  --lights N,N,...            light counts (default 1,16,256,1024,4096,16384,65536)
  --shading M,M,...           flat, gouraud, phong (default phong)
  --culling none,tiled        every light, or only those that can reach: Phong
                              loops over its 16x16 tile's list, flat and Gouraud
                              over the light-grid cell of each face or vertex
                              (default none,tiled)
  --size WxH                  (default 1280x720)
  --light-range R             every light's range (default: chosen for each
                              count, by measuring, so that the tile lists hold
                              --lights-per-pixel lights per pixel on average)
  --lights-per-pixel T        (default 30)
  --frames K, --warmup W      (default 5 and 2)
  --seed S                    seed of the lights (default 1)
  --csv FILE                  one row per combination and pass (gbuffer, cull,
                              shade, total)
  --json FILE                 the same rows, the device and the settings
  --plot FILE.svg             total time against lights, log-log
  --device NAME|INDEX, --validation   as for 'illum render'
)";

const char* const kDevicesHelp = R"(usage: illum devices [--validation]

Lists every Vulkan device with its type, driver and Vulkan version, and says
whether illum can use it and why, and which one 'illum render' would choose.
)";

namespace {

// Walks the arguments; --flag value and --flag=value are both accepted.
class Arguments {
public:
    explicit Arguments(const std::vector<std::string>& args) : args_(args) {}
    bool done() const { return i_ >= args_.size(); }
    std::string next() {
        std::string a = args_[i_++];
        if (a.rfind("--", 0) == 0) {
            if (size_t eq = a.find('='); eq != std::string::npos) {
                inlineValue_ = a.substr(eq + 1);
                return a.substr(0, eq);
            }
        }
        inlineValue_.reset();
        return a;
    }
    std::string value(const std::string& flag) {
        if (inlineValue_) return *std::exchange(inlineValue_, std::nullopt);
        if (done()) throw UsageError(flag + ": missing value");
        return args_[i_++];
    }
    void noValue(const std::string& flag) const {
        if (inlineValue_) throw UsageError(flag + ": takes no value");
    }

private:
    const std::vector<std::string>& args_;
    size_t i_ = 0;
    std::optional<std::string> inlineValue_;
};

template <typename T>
T parseInteger(const std::string& flag, const std::string& text, T minimum, T maximum) {
    T value{};
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    bool negative = !text.empty() && text[0] == '-';
    if (ec == std::errc::result_out_of_range || (negative && ec != std::errc() && std::is_unsigned_v<T>))
        throw UsageError(flag + ": " + text + " is out of range [" + std::to_string(minimum) + ", " +
                         std::to_string(maximum) + "]");
    if (ec != std::errc() || ptr != text.data() + text.size())
        throw UsageError(flag + ": '" + text + "' is not a whole number");
    if (value < minimum || value > maximum)
        throw UsageError(flag + ": " + text + " is out of range [" + std::to_string(minimum) + ", " +
                         std::to_string(maximum) + "]");
    return value;
}

double parseNumber(const std::string& flag, const std::string& text, const char* what) {
    char* end = nullptr;
    double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end || !std::isfinite(value) || std::abs(value) > 1e9)
        throw UsageError(flag + ": '" + text + "' is not " + what);
    return value;
}

void parseSize(const std::string& flag, const std::string& v, uint32_t& width, uint32_t& height) {
    size_t x = v.find('x');
    if (x == std::string::npos) throw UsageError(flag + ": '" + v + "' is not WxH (e.g. 1280x720)");
    width = parseInteger<uint32_t>(flag, v.substr(0, x), 1, 65536);
    height = parseInteger<uint32_t>(flag, v.substr(x + 1), 1, 65536);
}

std::string lowerSuffix(const std::string& path) {
    size_t dot = path.rfind('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace

std::optional<View> parseView(const std::string& name) {
    for (View v : {View::Shaded, View::Normals, View::Positions, View::Ambient, View::Diffuse, View::Specular})
        if (name == viewName(v)) return v;
    return std::nullopt;
}

namespace {

std::vector<Shading> parseShadings(const std::string& list) {
    std::vector<Shading> shadings;
    size_t start = 0;
    while (true) {
        size_t comma = list.find(',', start);
        std::string v = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (v == "flat") shadings.push_back(Shading::Flat);
        else if (v == "gouraud") shadings.push_back(Shading::Gouraud);
        else if (v == "phong") shadings.push_back(Shading::Phong);
        else throw UsageError("--shading: unknown method '" + v + "' (flat, gouraud, phong)");
        if (comma == std::string::npos) return shadings;
        start = comma + 1;
    }
}

// Calls handle(flag, in) for each argument in turn, until --help (or -h),
// which stops it: returns whether help was asked for.
template <typename Handle>
bool forEachFlag(const std::vector<std::string>& args, Handle&& handle) {
    Arguments in(args);
    while (!in.done()) {
        std::string flag = in.next();
        if (flag == "--help" || flag == "-h") return true;
        handle(flag, in);
    }
    return false;
}

// The flags every command that renders takes (--seed, --device,
// --validation) and the SCENE argument; anything else is an error.
template <typename Command>
void parseCommonFlag(const std::string& flag, Arguments& in, Command& command, bool& sceneGiven,
                     const char* commandName) {
    if (flag == "--seed") {
        command.seed = parseInteger<uint64_t>(flag, in.value(flag), 0, std::numeric_limits<uint64_t>::max());
    } else if (flag == "--device") {
        command.device = in.value(flag);
    } else if (flag == "--validation") {
        in.noValue(flag);
        command.validation = true;
    } else if (flag.rfind("-", 0) == 0 && flag.size() > 1) {
        throw UsageError("unknown option '" + flag + "' (see 'illum " + commandName + " --help')");
    } else if (!sceneGiven) {
        command.scene = flag;
        sceneGiven = true;
    } else {
        throw UsageError("unexpected argument '" + flag + "' (one SCENE only)");
    }
}

// The flags `render` and `demo` share, then the common ones.
template <typename Command>
void parseSceneFlag(const std::string& flag, Arguments& in, Command& command, bool& sceneGiven,
                    const char* commandName) {
    if (flag == "--shading") {
        std::vector<Shading> shadings = parseShadings(in.value(flag));
        if constexpr (requires { command.shadings; }) {
            command.shadings = shadings;
        } else {
            if (shadings.size() != 1) throw UsageError("--shading: give one method (--split shows all three)");
            command.settings.shading = shadings.front();
        }
    } else if (flag == "--specular") {
        std::string v = in.value(flag);
        if (v == "blinn") command.settings.specular = Specular::Blinn;
        else if (v == "phong") command.settings.specular = Specular::Phong;
        else throw UsageError("--specular: unknown term '" + v + "' (blinn, phong)");
    } else if (flag == "--view") {
        std::string v = in.value(flag);
        std::optional<View> view = parseView(v);
        if (!view)
            throw UsageError("--view: unknown view '" + v + "' (shaded, normals, positions, ambient, diffuse, specular)");
        command.settings.view = *view;
    } else if (flag == "--size") {
        parseSize(flag, in.value(flag), command.settings.width, command.settings.height);
    } else if (flag == "--lights") {
        command.proceduralLights = parseInteger<uint32_t>(flag, in.value(flag), 0, 1u << 24);
    } else {
        parseCommonFlag(flag, in, command, sceneGiven, commandName);
    }
}

// FRAME:key:NAME, FRAME:resize:WxH, FRAME:screenshot:FILE or FRAME:memory:LABEL
DemoAction parseAction(const std::string& text) {
    size_t first = text.find(':'), second = first == std::string::npos ? first : text.find(':', first + 1);
    if (second == std::string::npos) throw UsageError("--at: '" + text + "' is not FRAME:ACTION:VALUE");
    DemoAction action;
    action.frame = parseInteger<uint32_t>("--at", text.substr(0, first), 0, 1u << 30);
    std::string kind = text.substr(first + 1, second - first - 1), value = text.substr(second + 1);
    if (kind == "key") {
        action.kind = DemoAction::Kind::Key;
        bool known = false;
        for (const char* const* k = kDemoKeys; *k; ++k) known |= value == *k;
        if (!known) throw UsageError("--at: unknown key '" + value + "'");
        action.key = value;
    } else if (kind == "resize") {
        action.kind = DemoAction::Kind::Resize;
        parseSize("--at", value, action.width, action.height);
    } else if (kind == "screenshot") {
        action.kind = DemoAction::Kind::Screenshot;
        if (lowerSuffix(value) != ".png") throw UsageError("--at: screenshot '" + value + "' must end in .png");
        action.file = value;
    } else if (kind == "memory") {
        action.kind = DemoAction::Kind::Memory;
        action.label = value;
    } else {
        throw UsageError("--at: unknown action '" + kind + "' (key, resize, screenshot, memory)");
    }
    return action;
}

}  // namespace

BenchCommand parseBench(const std::vector<std::string>& args, bool& help) {
    BenchCommand command;
    bool sceneGiven = false;
    auto list = [](const std::string& flag, Arguments& in) {
        std::vector<std::string> items;
        std::string text = in.value(flag);
        size_t start = 0;
        while (true) {
            size_t comma = text.find(',', start);
            items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
            if (comma == std::string::npos) return items;
            start = comma + 1;
        }
    };
    help = forEachFlag(args, [&](const std::string& flag, Arguments& in) {
        if (flag == "--lights") {
            command.lights.clear();
            for (const std::string& item : list(flag, in)) command.lights.push_back(parseInteger<uint32_t>(flag, item, 1, 1u << 24));
        } else if (flag == "--shading") {
            command.shadings = parseShadings(in.value(flag));
        } else if (flag == "--culling") {
            command.cullings.clear();
            for (const std::string& item : list(flag, in)) {
                if (item == "none") command.cullings.push_back(Culling::None);
                else if (item == "tiled") command.cullings.push_back(Culling::Tiled);
                else throw UsageError("--culling: unknown mode '" + item + "' (none, tiled)");
            }
        } else if (flag == "--size") {
            parseSize(flag, in.value(flag), command.width, command.height);
        } else if (flag == "--light-range" || flag == "--lights-per-pixel") {
            std::string v = in.value(flag);
            double value = parseNumber(flag, v, "a positive number");
            if (!(value > 0.0)) throw UsageError(flag + ": '" + v + "' is not a positive number");
            if (flag == "--light-range") command.lightRange = float(value);
            else command.lightsPerPixel = value;
        } else if (flag == "--frames") {
            command.frames = parseInteger<uint32_t>(flag, in.value(flag), 1, 100000);
        } else if (flag == "--warmup") {
            command.warmup = parseInteger<uint32_t>(flag, in.value(flag), 0, 100000);
        } else if (flag == "--csv") {
            command.csv = in.value(flag);
        } else if (flag == "--json") {
            command.json = in.value(flag);
        } else if (flag == "--plot") {
            command.plot = in.value(flag);
            if (lowerSuffix(command.plot) != ".svg") throw UsageError("--plot: '" + command.plot + "' must end in .svg");
        } else {
            parseCommonFlag(flag, in, command, sceneGiven, "bench");
        }
    });
    return command;
}

RenderCommand parseRender(const std::vector<std::string>& args, bool& help) {
    RenderCommand command;
    bool sceneGiven = false;
    help = forEachFlag(args, [&](const std::string& flag, Arguments& in) {
        if (flag == "--output" || flag == "-o") {
            command.output = in.value(flag);
            if (!isSupportedImagePath(command.output))
                throw UsageError("--output: '" + command.output + "' must end in .png or .pfm");
        } else if (flag == "--encoding") {
            std::string v = in.value(flag);
            if (v == "srgb") command.encoding = Encoding::Srgb;
            else if (v == "linear") command.encoding = Encoding::Linear;
            else throw UsageError("--encoding: unknown encoding '" + v + "' (srgb, linear)");
        } else if (flag == "--time") {
            command.time = parseNumber(flag, in.value(flag), "a number of seconds");
        } else {
            parseSceneFlag(flag, in, command, sceneGiven, "render");
        }
    });
    return command;
}

DemoCommand parseDemo(const std::vector<std::string>& args, bool& help) {
    DemoCommand command;
    bool sceneGiven = false;
    help = forEachFlag(args, [&](const std::string& flag, Arguments& in) {
        if (flag == "--present") {
            std::string v = in.value(flag);
            if (v == "fifo") command.present = VK_PRESENT_MODE_FIFO_KHR;
            else if (v == "mailbox") command.present = VK_PRESENT_MODE_MAILBOX_KHR;
            else if (v == "immediate") command.present = VK_PRESENT_MODE_IMMEDIATE_KHR;
            else throw UsageError("--present: unknown mode '" + v + "' (fifo, mailbox, immediate)");
        } else if (flag == "--frames") {
            command.frames = parseInteger<uint32_t>(flag, in.value(flag), 1, 1u << 30);
        } else if (flag == "--screenshot") {
            command.screenshot = in.value(flag);
            if (lowerSuffix(command.screenshot) != ".png")
                throw UsageError("--screenshot: '" + command.screenshot + "' must end in .png");
        } else if (flag == "--no-ui") {
            in.noValue(flag);
            command.ui = false;
        } else if (flag == "--paused") {
            in.noValue(flag);
            command.paused = true;
        } else if (flag == "--split") {
            in.noValue(flag);
            command.split = true;
        } else if (flag == "--at") {
            command.actions.push_back(parseAction(in.value(flag)));
        } else {
            parseSceneFlag(flag, in, command, sceneGiven, "demo");
        }
    });
    if (!help && !command.screenshot.empty() && command.frames == 0)
        throw UsageError("--screenshot: needs --frames N (the screenshot is of the last frame)");
    return command;
}

DevicesCommand parseDevices(const std::vector<std::string>& args, bool& help) {
    DevicesCommand command;
    help = forEachFlag(args, [&](const std::string& flag, Arguments& in) {
        if (flag == "--validation") {
            in.noValue(flag);
            command.validation = true;
        } else {
            throw UsageError("unknown argument '" + flag + "' (see 'illum devices --help')");
        }
    });
    return command;
}

}  // namespace illum
