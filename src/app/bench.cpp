#include "bench.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <unistd.h>

#include "errors.h"
#include "image_output.h"
#include "scene_builder.h"
#include "scene_loader.h"
#include "vulkan_context.h"

namespace illum {
namespace {

struct Summary {
    double median = 0.0, min = 0.0, max = 0.0;
};

Summary summarise(std::vector<double> values) {
    Summary s;
    if (values.empty()) return s;
    std::sort(values.begin(), values.end());
    size_t n = values.size();
    s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    s.min = values.front();
    s.max = values.back();
    return s;
}

std::string format(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.4f", value);
    return buffer;
}

// What bench says on stderr as it goes: on a terminal, one line rewritten
// in place (combinations done of all, what runs, the time so far and an
// estimate of what is left); piped or redirected, a line per finished
// combination and per light range chosen, and no carriage returns; with
// --quiet, nothing.
class Progress {
public:
    Progress(size_t total, bool quiet)
        : total_(total), quiet_(quiet), terminal_(!quiet && isatty(fileno(stderr))),
          start_(std::chrono::steady_clock::now()) {}
    ~Progress() {
        if (terminal_ && shown_) std::fputc('\n', stderr);
    }
    // Under way: the terminal's line only.
    void working(const std::string& what) {
        if (!terminal_) return;
        std::fprintf(stderr, "\r\033[K%s", line(what).c_str());  // ESC [ K: the rest of the old line cleared
        shown_ = true;
    }
    // A step's result: in the terminal's line, or a line of its own.
    void finished(const std::string& what, bool combination) {
        done_ += combination ? 1 : 0;
        if (terminal_) working(what);
        else if (!quiet_) std::fprintf(stderr, "%s\n", line(what).c_str());
    }

private:
    std::string line(const std::string& what) const {
        double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        char text[160];
        if (done_ > 0 && done_ < total_)
            std::snprintf(text, sizeof(text), "bench %zu/%zu, %.0f s, about %.0f s left: ", done_, total_, elapsed,
                          elapsed / double(done_) * double(total_ - done_));
        else
            std::snprintf(text, sizeof(text), "bench %zu/%zu, %.0f s: ", done_, total_, elapsed);
        return text + what;
    }

    size_t total_, done_ = 0;
    bool quiet_, terminal_, shown_ = false;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace

int runBench(const BenchCommand& command) {
    Scene base = [&] {
        PhaseTimer phase("scene " + command.scene);
        return loadSceneForCommand(command.scene, command.sceneOptions);
    }();
    base.camera = fittedToView(base.camera, base, command.width, command.height);
    base.lights.clear();  // the benchmark's own lights only
    uint32_t before = validationMessageCount();
    BenchReport report;
    report.scene = command.scene;
    report.width = command.width;
    report.height = command.height;
    report.triangles = base.triangleCount();
    report.gbuffers = command.gbuffers.size();
    // The benchmark's lights are procedural: --shadows scene gives them none.
    report.shadows = command.sceneOptions.shadows == ShadowChoice::On;
    if (command.warmup == 0)
        report.notes.push_back("--warmup 0: each combination's first timed frame includes the costs of a first use "
                               "(on lavapipe, compiling its pipelines' shaders for the CPU), which the median hides "
                               "only where more than half of the --frames are timed after it");
    for (Shading s : command.shadings)
        if (!perPixel(s) && std::count(command.cullings.begin(), command.cullings.end(), Culling::Tiled))
            report.notes.push_back(std::string(shadingName(s)) + ": tiled culling takes each " +
                                   (s == Shading::Flat ? "face" : "vertex") +
                                   "'s lights from its cell of the world-space light grid in the light pass "
                                   "(no cull pass; lights/px is Phong's, per pixel)");
    {
        std::optional<PhaseTimer> phase(std::in_place, "device");
        VulkanContext context({command.validation, command.device, command.rays, {}, {}, command.pipelineCache});
        report.device = context.chosenDevice().name;
        report.driver = context.chosenDevice().driver;
        Renderer::checkImageSize(context, command.width, command.height);
        phase.emplace("upload");
        Renderer renderer(context, base);
        phase.reset();
        size_t combinations =
            command.shadings.size() * command.cullings.size() * command.gbuffers.size() * command.lights.size();
        Progress progress(combinations, command.quiet);
        std::vector<float> ranges;

        for (uint32_t count : command.lights) {
            Scene scene = base;
            addProceduralLights(scene, count, command.seed);
            // What reaches a pixel does not depend on the method: a culled frame tells.
            RenderSettings probe{command.width, command.height, Shading::Phong, Specular::Blinn, View::Shaded,
                                 Culling::Tiled};
            auto measure = [&](float range) {
                for (Light& l : scene.lights) l.range = range;
                renderer.setLights(withShadows(scene.lights, report.shadows ? ShadowChoice::On : ShadowChoice::Off));
                renderer.prepareFrame(probe);
                context.submitAndWait([&](VkCommandBuffer cmd) { renderer.recordFrame(cmd, probe, 0); });
                return renderer.tileStats();
            };
            float range = command.lightRange.value_or(0.0f);
            if (!command.lightRange) {
                // The range at which the tile lists hold lightsPerPixel lights per pixel on
                // average: bisection on log(range) (the count only grows with the range).
                double lo = std::log(base.bounds.radius() * 1e-4), hi = std::log(base.bounds.radius() * 4.0);
                for (int step = 0; step < 14; ++step) {
                    double mid = 0.5 * (lo + hi);
                    double mean = measure(float(std::exp(mid))).meanLightsPerPixel;
                    char text[96];
                    std::snprintf(text, sizeof(text), "choosing the range for %u lights (%.1f per pixel at %.4g)", count,
                                  mean, std::exp(mid));
                    progress.working(text);
                    if (std::abs(mean - command.lightsPerPixel) < 0.05 * command.lightsPerPixel) {
                        lo = hi = mid;
                        break;
                    }
                    (mean < command.lightsPerPixel ? lo : hi) = mid;
                }
                range = float(std::exp(0.5 * (lo + hi)));
            }
            Renderer::TileStats stats = measure(range);
            ranges.push_back(range);
            // No compile inside a timed frame: this count's pipelines, and only
            // those, at once (their light loops depend on the count).
            std::vector<RenderSettings> frames;
            for (Shading shading : command.shadings)
                for (Culling culling : command.cullings)
                    for (GBuffer gbuffer : command.gbuffers) {
                        RenderSettings settings{command.width, command.height, shading, Specular::Blinn, View::Shaded,
                                                culling, gbuffer};
                        settings.depth = command.depth;
                        frames.push_back(settings);
                    }
            // On a terminal, a line once compiling has taken half a second
            // (its seconds count in the wall time bench reports).
            const auto compileStart = std::chrono::steady_clock::now();
            renderer.preparePipelines(renderer.pipelinesFor(frames), nullptr, [&](size_t done, size_t total) {
                if (std::chrono::steady_clock::now() - compileStart < std::chrono::milliseconds(500)) return;
                progress.working("compiling " + std::to_string(done) + "/" + std::to_string(total) + " pipelines for " +
                                 std::to_string(count) + " lights");
            });
            char chosen[96];
            std::snprintf(chosen, sizeof(chosen), "%u lights: range %.4g (%.1f per pixel)", count, range,
                          stats.meanLightsPerPixel);
            progress.finished(chosen, false);

            for (const RenderSettings& settings : frames) {
                    const Shading shading = settings.shading;
                    const Culling culling = settings.culling;
                    const GBuffer gbuffer = settings.gbuffer;
                    std::map<std::string, std::vector<double>> times;
                    std::vector<double> cpu;
                    for (uint32_t f = 0; f < command.warmup + command.frames; ++f) {
                        char text[128];
                        std::snprintf(text, sizeof(text), "%s, %s culling, %s, %u lights, frame %u/%u",
                                      shadingName(shading), cullingName(culling), gbufferName(gbuffer), count, f + 1,
                                      command.warmup + command.frames);
                        progress.working(text);
                        auto start = std::chrono::steady_clock::now();
                        renderer.prepareFrame(settings);
                        context.submitAndWait([&](VkCommandBuffer cmd) { renderer.recordFrame(cmd, settings, 0); });
                        double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
                        if (f < command.warmup) continue;
                        PassTimes t = renderer.passTimes(0);
                        times["gbuffer"].push_back(t.gbuffer);
                        times["cull"].push_back(t.cull);
                        times["shade"].push_back(t.lightPoints + t.shade);
                        times["total"].push_back(t.total);
                        cpu.push_back(wall);
                    }
                    double cpuMedian = summarise(cpu).median;
                    char text[128];
                    std::snprintf(text, sizeof(text), "%s, %s culling, %s, %u lights: %.3f ms a frame (median)",
                                  shadingName(shading), cullingName(culling), gbufferName(gbuffer), count,
                                  summarise(times["total"]).median);
                    progress.finished(text, true);
                    // Every frame traces the same rays: the last one's count.
                    const Renderer::RayCounts rays = renderer.rayCounts();
                    const double traced = double(rays.secondary + rays.shadow);
                    const double shadeMs = summarise(times["shade"]).median;
                    for (const char* pass : {"gbuffer", "cull", "shade", "total"}) {
                        Summary sm = summarise(times[pass]);
                        report.rows.push_back({shading, culling, renderer.gbufferLayout(settings), count, pass, command.frames, sm.median, sm.min, sm.max,
                                               stats.meanLightsPerPixel, stats.maxLightsPerTile, cpuMedian,
                                               traced / (double(command.width) * command.height),
                                               shadeMs > 0.0 ? traced / (shadeMs * 1e-3) : 0.0});
                    }
                }
        }
        report.ranges = ranges;
    }
    report.startup = startupPhases().phases();
    uint32_t messages = validationMessageCount() - before;
    if (command.validation && messages > 0) {
        std::fprintf(stderr, "illum: the validation layer reported %u message(s)\n", messages);
        return 1;
    }

    // The table: one line per combination.
    std::printf("%s, %s, %ux%u, %zu triangles\n", report.device.c_str(), report.scene.c_str(), report.width,
                report.height, report.triangles);
    // "raster" is the G-buffer pass's time; "gbuffer" the layout it wrote.
    const bool whitted = std::count(command.shadings.begin(), command.shadings.end(), Shading::Whitted) > 0;
    std::printf("%-8s %-6s %-10s %8s %7s %10s %10s %10s %10s %10s %9s %8s%s\n", "shading", "cull", "gbuffer", "lights",
                "shadows", "raster", "cull", "shade", "total", "cpu", "lights/px", "max",
                whitted ? "  rays/px  Mrays/s" : "");
    for (size_t i = 0; i + 3 < report.rows.size(); i += 4) {
        const BenchRow& r = report.rows[i];
        std::printf("%-8s %-6s %-10s %8u %7s %10.3f %10.3f %10.3f %10.3f %10.3f %9.1f %8u", shadingName(r.shading),
                    cullingName(r.culling), gbufferName(r.gbuffer), r.lights, report.shadows ? "on" : "off",
                    report.rows[i].medianMs, report.rows[i + 1].medianMs,
                    report.rows[i + 2].medianMs, report.rows[i + 3].medianMs, r.cpuMedianMs, r.meanLightsPerPixel,
                    r.maxLightsPerPixel);
        if (whitted && r.shading == Shading::Whitted) std::printf(" %8.2f %8.2f", r.raysPerPixel, r.raysPerSecond * 1e-6);
        else if (whitted) std::printf(" %8s %8s", "-", "-");
        std::printf("\n");
    }
    std::printf("(median ms of %u frames after %u warm-up; 'shade' includes the per-face or per-vertex light pass)\n",
                command.frames, command.warmup);
    if (whitted)
        std::printf("(whitted, depth %u: rays/px counts the reflected, refracted and shadow rays a frame traced per "
                    "pixel; Mrays/s, per second of the shade pass)\n",
                    command.depth);
    for (size_t i = 0; i < report.ranges.size(); ++i)
        std::printf("%s%u lights: range %.4g", i ? ", " : "light ranges: ", command.lights[i], report.ranges[i]);
    std::printf("\n");
    for (const std::string& note : report.notes) std::printf("note: %s\n", note.c_str());

    if (!command.csv.empty()) writeTextFile(command.csv, benchCsv(report));
    if (!command.json.empty()) writeTextFile(command.json, benchJson(report, command));
    if (!command.plot.empty()) writeTextFile(command.plot, benchSvg(report));
    return 0;
}

std::string benchCsv(const BenchReport& report) {
    auto quoted = [](const std::string& s) {
        std::string q = "\"";
        for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
        return q + "\"";
    };
    std::ostringstream out;
    out << "device,scene,width,height,triangles,shading,culling,lights,pass,frames,median_ms,min_ms,max_ms,"
           "mean_lights_per_pixel,max_lights_per_pixel,cpu_ms,shadows,gbuffer,rays_per_pixel,rays_per_second\n";
    for (const BenchRow& r : report.rows)
        out << quoted(report.device) << ',' << quoted(report.scene) << ',' << report.width << ',' << report.height << ','
            << report.triangles << ',' << shadingName(r.shading) << ',' << cullingName(r.culling) << ',' << r.lights
            << ',' << r.pass << ',' << r.frames << ',' << format(r.medianMs) << ',' << format(r.minMs) << ','
            << format(r.maxMs) << ',' << format(r.meanLightsPerPixel) << ',' << r.maxLightsPerPixel << ','
            << format(r.cpuMedianMs) << ',' << (report.shadows ? "on" : "off") << ',' << gbufferName(r.gbuffer) << ','
            << format(r.raysPerPixel) << ',' << format(r.raysPerSecond) << '\n';
    return out.str();
}

std::string benchJson(const BenchReport& report, const BenchCommand& command) {
    nlohmann::json settings = {{"scene", command.scene},   {"width", command.width},   {"height", command.height},
                               {"frames", command.frames}, {"warmup", command.warmup}, {"seed", command.seed},
                               {"lights", command.lights}, {"depth", command.depth}};
    settings["light_range"] = command.lightRange ? nlohmann::json(*command.lightRange) : nlohmann::json("chosen per count");
    settings["lights_per_pixel_target"] = command.lightsPerPixel;
    settings["ranges"] = report.ranges;
    nlohmann::json rows = nlohmann::json::array();
    for (const BenchRow& r : report.rows)
        rows.push_back({{"shading", shadingName(r.shading)}, {"culling", cullingName(r.culling)},
                        {"gbuffer", gbufferName(r.gbuffer)}, {"lights", r.lights},
                        {"shadows", report.shadows}, {"pass", r.pass}, {"frames", r.frames}, {"median_ms", r.medianMs}, {"min_ms", r.minMs},
                        {"max_ms", r.maxMs}, {"mean_lights_per_pixel", r.meanLightsPerPixel},
                        {"max_lights_per_pixel", r.maxLightsPerPixel}, {"cpu_ms", r.cpuMedianMs},
                        {"rays_per_pixel", r.raysPerPixel}, {"rays_per_second", r.raysPerSecond}});
    nlohmann::json phases = nlohmann::json::array();
    for (const StartupPhase& phase : report.startup)
        phases.push_back({{"name", phase.name}, {"seconds", phase.seconds}, {"detail", phase.detail},
                          {"on_worker_thread", phase.concurrent}});
    nlohmann::json doc = {{"device", report.device}, {"driver", report.driver},   {"scene", report.scene},
                          {"width", report.width},   {"height", report.height}, {"triangles", report.triangles},
                          {"settings", settings},    {"rows", rows},            {"notes", report.notes},
                          {"startup", phases}};
    return doc.dump(2) + "\n";
}

namespace {

// What a chart's title names: a file by its name, not its path; a built-in as it is.
std::string sceneName(const std::string& scene) {
    if (scene.rfind("builtin:", 0) == 0) return scene;
    return std::filesystem::path(scene).filename().string();
}

// `text` cut to `characters`, an ellipsis marking the cut.
std::string fitted(const std::string& text, size_t characters) {
    return text.size() <= characters ? text : text.substr(0, characters > 3 ? characters - 3 : 0) + "...";
}

std::string escapedXml(const std::string& text) {
    std::string out;
    for (char c : text) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
    return out;
}

// A chart's lines: per name, (lights, value) in the order measured.
using ChartSeries = std::map<std::string, std::vector<std::pair<double, double>>>;

// A line's name: the method and the culling, and the layout if several were measured.
std::string seriesName(const BenchReport& report, const BenchRow& r) {
    return std::string(shadingName(r.shading)) + ", " + (r.culling == Culling::Tiled ? "tiled culling" : "no culling") +
           (report.gbuffers > 1 ? std::string(", ") + gbufferName(r.gbuffer) : "");
}

// The chart area's size in the SVG, and the margins of each panel within it.
constexpr double kChartWidth = 820, kPanelHeight = 430, kHeadingHeight = 40;
constexpr double kLeft = 100, kRight = 250, kPanelTop = 14, kPanelBottom = 56;

// One log-log panel below `top`: its heading, `series` against the light
// counts (a gridline and tick at each), whole decades up the y axis, a
// legend, and on each point a tooltip of its value in `unit`.
void drawLogLogPanel(std::ostringstream& svg, double top, const std::string& heading, const std::string& yTitle,
                     const std::string& unit, const ChartSeries& series, const std::vector<double>& counts) {
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (const auto& [_, points] : series)
        for (auto [x, y] : points) {
            x0 = std::min(x0, std::log10(x)), x1 = std::max(x1, std::log10(x));
            y0 = std::min(y0, std::log10(y)), y1 = std::max(y1, std::log10(y));
        }
    if (series.empty()) x0 = y0 = 0.0, x1 = y1 = 1.0;
    // x: the data's own range (half a decade each way for a single count);
    // y: whole decades around it, each a gridline.
    if (!(x1 > x0)) x0 -= 0.5, x1 += 0.5;
    y0 = std::floor(y0), y1 = std::max(std::ceil(y1), y0 + 1);
    const double W = kChartWidth, frameTop = top + kHeadingHeight + kPanelTop, frameBottom = top + kPanelHeight - kPanelBottom;
    const double plotLeft = kLeft + 12, plotRight = W - kRight - 12;  // the end points off the frame
    auto px = [&](double x) { return plotLeft + (std::log10(x) - x0) / (x1 - x0) * (plotRight - plotLeft); };
    auto py = [&](double y) { return frameBottom - (std::log10(y) - y0) / (y1 - y0) * (frameBottom - frameTop); };
    svg << "<text class=\"heading\" x=\"10\" y=\"" << top + 26 << "\" font-size=\"14\">" << escapedXml(heading)
        << "</text>\n";
    for (double count : counts)
        svg << "<line x1=\"" << px(count) << "\" y1=\"" << frameTop << "\" x2=\"" << px(count) << "\" y2=\"" << frameBottom
            << "\" stroke=\"#ddd\"/><text x=\"" << px(count) << "\" y=\"" << frameBottom + 16
            << "\" text-anchor=\"middle\">" << count << "</text>\n";
    for (double e = y0; e <= y1; ++e)
        svg << "<line x1=\"" << kLeft << "\" y1=\"" << py(std::pow(10, e)) << "\" x2=\"" << W - kRight << "\" y2=\""
            << py(std::pow(10, e)) << "\" stroke=\"#ddd\"/><text x=\"" << kLeft - 6 << "\" y=\"" << py(std::pow(10, e)) + 4
            << "\" text-anchor=\"end\">" << std::pow(10, e) << "</text>\n";
    svg << "<text x=\"" << (kLeft + W - kRight) / 2 << "\" y=\"" << frameBottom + 42
        << "\" text-anchor=\"middle\">lights (log scale; a tick at each count measured)</text>\n";
    svg << "<text transform=\"translate(24," << (frameTop + frameBottom) / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
        << escapedXml(yTitle) << "</text>\n";
    const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};
    int i = 0;
    for (const auto& [name, points] : series) {
        const char* colour = colours[i % 6];
        svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
        for (auto [x, y] : points) svg << px(x) << ',' << py(y) << ' ';
        svg << "\"/>\n";
        for (auto [x, y] : points)
            svg << "<circle cx=\"" << px(x) << "\" cy=\"" << py(y) << "\" r=\"3\" fill=\"" << colour << "\"><title>"
                << escapedXml(name) << ", " << x << " lights: " << y << " " << unit << "</title></circle>\n";
        svg << "<text x=\"" << W - kRight + 10 << "\" y=\"" << frameTop + 18 * i + 10 << "\" fill=\"" << colour << "\">"
            << escapedXml(name) << "</text>\n";
        ++i;
    }
}

}  // namespace

std::string benchSvg(const BenchReport& report) {
    // Two log-log panels against the light count, a line per method and
    // culling: the total GPU time per frame; and the shading passes' time
    // (cull and shade) per pixel of the image and light, where the plain
    // loop's line stays level and the tiled one's falls as its share of
    // lights that reach a pixel does.
    ChartSeries totals, perLight;
    std::map<std::pair<std::string, uint32_t>, double> shadingMs;  // cull + shade, per line and count
    std::vector<double> counts;  // every light count measured: the x axis' ticks
    for (const BenchRow& r : report.rows) {
        if (r.medianMs <= 0.0) continue;
        std::string name = seriesName(report, r);
        if (r.pass == "total") {
            totals[name].push_back({r.lights, r.medianMs});
            if (std::find(counts.begin(), counts.end(), double(r.lights)) == counts.end()) counts.push_back(r.lights);
        }
        if (r.pass == "shade" || r.pass == "cull") shadingMs[{name, r.lights}] += r.medianMs;
    }
    std::sort(counts.begin(), counts.end());
    const double pixels = double(report.width) * report.height;
    for (const auto& [key, ms] : shadingMs)
        if (pixels > 0.0 && key.second > 0) perLight[key.first].push_back({key.second, ms * 1e6 / (pixels * key.second)});
    for (auto& [_, points] : perLight) std::sort(points.begin(), points.end());

    const double W = kChartWidth, H = 2 * kPanelHeight + kHeadingHeight;
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
        << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    // The title on two lines: what is measured, then on what (the device, the
    // scene by its file's name, the size), cut to fit the width at the widest
    // a character of the subtitle's size may be.
    const std::string subtitle = report.device + ", " + sceneName(report.scene) + ", " + std::to_string(report.width) +
                                 "x" + std::to_string(report.height);
    svg << "<text class=\"title\" x=\"10\" y=\"20\" font-size=\"16\">Shading cost against lights</text>\n";
    svg << "<text class=\"subtitle\" x=\"10\" y=\"36\">"
        << escapedXml(fitted(subtitle, size_t((W - 20) / kSubtitleCharacterWidth))) << "</text>\n";
    drawLogLogPanel(svg, kHeadingHeight, "GPU time per frame against lights", "GPU time per frame, ms (log scale)", "ms",
                    totals, counts);
    drawLogLogPanel(svg, kHeadingHeight + kPanelHeight, "Shading time per pixel and light: the plain loop against the tiled one",
                    "cull + shade, ns per pixel-light (log scale)", "ns per pixel-light", perLight, counts);
    svg << "</svg>\n";
    return svg.str();
}

}  // namespace illum
