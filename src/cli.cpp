#include "cli.h"

#include <charconv>
#include <limits>
#include <utility>

#include "errors.h"

namespace illum {

const char* const kMainHelp = R"(illum: the classic local illumination models (Phong, Blinn-Phong; flat, Gouraud
and Phong shading) over many lights, on any Vulkan 1.3 device.

usage: illum <command> [options]

commands:
  render    render a scene to an image file (headless)
  devices   list the Vulkan devices and whether illum can use each

'illum <command> --help' describes each command.
)";

const char* const kRenderHelp = R"(usage: illum render [SCENE] [options]

Renders SCENE to an image file without a window.

SCENE is a scene file (.json), a glTF model (.gltf or .glb, rendered with its
own camera and lights, or a fitted camera and a default light), or
builtin:NAME: builtin:default (the default) or builtin:shapes.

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
  --device NAME|INDEX           the Vulkan device to use (see 'illum devices';
                                default: a discrete GPU if there is one)
  --validation                  enable the Khronos validation layer; any message
                                it reports makes the command fail
  --help                        show this help

Exit status: 0 on success, 2 for a usage error, 1 for anything else. On failure
no output file is written.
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

}  // namespace

std::optional<View> parseView(const std::string& name) {
    for (View v : {View::Shaded, View::Normals, View::Positions, View::Ambient, View::Diffuse, View::Specular})
        if (name == viewName(v)) return v;
    return std::nullopt;
}

RenderCommand parseRender(const std::vector<std::string>& args, bool& help) {
    RenderCommand command;
    bool sceneGiven = false;
    Arguments in(args);
    help = false;
    while (!in.done()) {
        std::string flag = in.next();
        if (flag == "--help" || flag == "-h") {
            help = true;
            return command;
        } else if (flag == "--shading") {
            std::string list = in.value(flag);
            command.shadings.clear();
            size_t start = 0;
            while (true) {
                size_t comma = list.find(',', start);
                std::string v = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
                if (v == "flat") command.shadings.push_back(Shading::Flat);
                else if (v == "gouraud") command.shadings.push_back(Shading::Gouraud);
                else if (v == "phong") command.shadings.push_back(Shading::Phong);
                else throw UsageError("--shading: unknown method '" + v + "' (flat, gouraud, phong)");
                if (comma == std::string::npos) break;
                start = comma + 1;
            }
        } else if (flag == "--specular") {
            std::string v = in.value(flag);
            if (v == "blinn") command.settings.specular = Specular::Blinn;
            else if (v == "phong") command.settings.specular = Specular::Phong;
            else throw UsageError("--specular: unknown term '" + v + "' (blinn, phong)");
        } else if (flag == "--view") {
            std::string v = in.value(flag);
            std::optional<View> view = parseView(v);
            if (!view) throw UsageError("--view: unknown view '" + v + "' (shaded, normals, positions, ambient, diffuse, specular)");
            command.settings.view = *view;
        } else if (flag == "--size") {
            std::string v = in.value(flag);
            size_t x = v.find('x');
            if (x == std::string::npos) throw UsageError("--size: '" + v + "' is not WxH (e.g. 1280x720)");
            command.settings.width = parseInteger<uint32_t>("--size", v.substr(0, x), 1, 65536);
            command.settings.height = parseInteger<uint32_t>("--size", v.substr(x + 1), 1, 65536);
        } else if (flag == "--lights") {
            command.proceduralLights = parseInteger<uint32_t>(flag, in.value(flag), 0, 1u << 24);
        } else if (flag == "--seed") {
            command.seed = parseInteger<uint64_t>(flag, in.value(flag), 0, std::numeric_limits<uint64_t>::max());
        } else if (flag == "--output" || flag == "-o") {
            command.output = in.value(flag);
            if (!isSupportedImagePath(command.output))
                throw UsageError("--output: '" + command.output + "' must end in .png or .pfm");
        } else if (flag == "--encoding") {
            std::string v = in.value(flag);
            if (v == "srgb") command.encoding = Encoding::Srgb;
            else if (v == "linear") command.encoding = Encoding::Linear;
            else throw UsageError("--encoding: unknown encoding '" + v + "' (srgb, linear)");
        } else if (flag == "--device") {
            command.device = in.value(flag);
        } else if (flag == "--validation") {
            in.noValue(flag);
            command.validation = true;
        } else if (flag.rfind("-", 0) == 0 && flag.size() > 1) {
            throw UsageError("unknown option '" + flag + "' (see 'illum render --help')");
        } else if (!sceneGiven) {
            command.scene = flag;
            sceneGiven = true;
        } else {
            throw UsageError("unexpected argument '" + flag + "' (one SCENE only)");
        }
    }
    return command;
}

DevicesCommand parseDevices(const std::vector<std::string>& args, bool& help) {
    DevicesCommand command;
    Arguments in(args);
    help = false;
    while (!in.done()) {
        std::string flag = in.next();
        if (flag == "--help" || flag == "-h") {
            help = true;
            return command;
        } else if (flag == "--validation") {
            in.noValue(flag);
            command.validation = true;
        } else {
            throw UsageError("unknown argument '" + flag + "' (see 'illum devices --help')");
        }
    }
    return command;
}

}  // namespace illum
