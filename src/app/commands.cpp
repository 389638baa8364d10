#include "commands.h"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "errors.h"
#include "light_animation.h"
#include "renderer.h"
#include "scene_builder.h"
#include "scene_loader.h"
#include "startup_phases.h"
#include "vulkan_context.h"

namespace illum {

int failOnValidationMessages(bool validation, uint32_t before) {
    uint32_t messages = validationMessageCount() - before;
    if (validation && messages > 0) {
        std::fprintf(stderr, "illum: the validation layer reported %u message(s)\n", messages);
        return 1;
    }
    return 0;
}

Scene sceneForView(const std::string& argument, const SceneOptions& options, uint32_t width, uint32_t height,
                   std::optional<uint32_t> proceduralLights, uint64_t seed, double time) {
    Scene scene = loadSceneForCommand(argument, options);
    scene.camera = fittedToView(scene.camera, scene, width, height);
    if (proceduralLights) addProceduralLights(scene, *proceduralLights, seed);
    scene.lights = withShadows(animateLights(scene.lights, scene, kDefaultAnimationSpeed * time), options.shadows);
    return scene;
}

namespace {

// render --verbose's report: each phase, in the order they ended, then
// their sum and the wall time since main() began. The phases on worker
// threads are indented, above the one that waited for them.
void printPhases(double wall) {
    std::vector<StartupPhase> phases = startupPhases().phases();
    double sum = 0;
    for (const StartupPhase& phase : phases) sum += phase.concurrent ? 0.0 : phase.seconds;
    std::fprintf(stderr, "illum: time by phase (s):\n");
    for (const StartupPhase& phase : phases)
        std::fprintf(stderr, "  %8.3f  %s%s%s%s\n", phase.seconds, phase.concurrent ? "  " : "", phase.name.c_str(),
                     phase.detail.empty() ? "" : ": ", phase.detail.c_str());
    std::fprintf(stderr, "  %8.3f  the phases' sum (those on worker threads overlap and are left out)\n", sum);
    std::fprintf(stderr, "  %8.3f  wall time since illum started\n", wall);
}

}  // namespace

int runRender(const RenderCommand& command) {
    // Input first: a bad scene fails before any GPU work.
    Scene scene = [&] {
        PhaseTimer phase("scene " + command.scene);
        return sceneForView(command.scene, command.sceneOptions, command.settings.width, command.settings.height,
                            command.proceduralLights, command.seed, command.time);
    }();

    const uint32_t panels = uint32_t(command.shadings.size());
    if (uint64_t(command.settings.width) * panels > 65536)
        throw UsageError("--size: " + std::to_string(panels) + " panels of width " +
                         std::to_string(command.settings.width) + " are wider than 65536 pixels");
    // --samples: each pixel is a grid of factor x factor pixels of a larger render.
    uint32_t factor = 1;
    while (factor * factor < command.samples) ++factor;
    const uint32_t width = command.settings.width, height = command.settings.height;
    uint32_t before = validationMessageCount();
    std::vector<RenderResult> results;
    std::string deviceName;
    {
        std::optional<PhaseTimer> phase(std::in_place, "device");
        VulkanContext context({command.validation, command.device, command.rays, {}, {}, command.pipelineCache});
        deviceName = context.chosenDevice().name;
        try {
            Renderer::checkImageSize(context, width * factor, height * factor);
        } catch (const Error& e) {
            throw Error(factor > 1 ? "--samples " + std::to_string(command.samples) + ": " + e.what() : e.what());
        }
        phase.emplace("upload");
        Renderer renderer(context, scene);
        std::vector<RenderSettings> panels;
        for (Shading shading : command.shadings) {
            RenderSettings settings = command.settings;
            settings.shading = shading;
            settings.width = width * factor;
            settings.height = height * factor;
            panels.push_back(settings);
        }
        // Every panel's targets and buffers, then their pipelines at once, on
        // worker threads: a failure to allocate comes before the compile.
        phase.emplace("targets");
        for (const RenderSettings& settings : panels) renderer.prepareFrame(settings);
        phase.reset();
        renderer.preparePipelines(panels);
        for (const RenderSettings& settings : panels) {
            PhaseTimer frame(std::string("frame ") + shadingName(settings.shading));
            results.push_back(renderer.render(settings));
        }
        phase.emplace("device teardown");
    }
    if (int status = failOnValidationMessages(command.validation, before)) return status;

    // Panels side by side, left to right, in the order given, each resolved in linear light.
    std::vector<float> image(size_t(width) * panels * height * 4);
    for (uint32_t p = 0; p < panels; ++p) {
        std::vector<float> panel = factor > 1 ? boxDownsample(results[p].rgba, width * factor, height * factor, factor)
                                              : std::move(results[p].rgba);
        for (uint32_t y = 0; y < height; ++y)
            std::copy_n(&panel[size_t(y) * width * 4], size_t(width) * 4,
                        &image[(size_t(y) * width * panels + size_t(p) * width) * 4]);
    }
    {
        PhaseTimer phase("image " + command.output);
        writeImage(command.output, width * panels, height, image, command.encoding,
                   command.tone.resolved(scene.source == SceneSource::Model));
    }

    std::string methods;
    for (Shading shading : command.shadings) methods += std::string(methods.empty() ? "" : ",") + shadingName(shading);
    std::string samples = command.samples > 1 ? ", " + std::to_string(command.samples) + " samples per pixel" : "";
    std::fprintf(stderr, "illum: wrote %s (%ux%u%s, %s shading, %s specular, %zu triangles, %zu lights) on %s; GPU ms",
                 command.output.c_str(), width * panels, height, samples.c_str(), methods.c_str(),
                 specularName(command.settings.specular), scene.triangleCount(), scene.lights.size(),
                 deviceName.c_str());
    for (size_t p = 0; p < results.size(); ++p) {
        const PassTimes& t = results[p].times;
        std::fprintf(stderr, "%s %s %.2f (G-buffer %.2f, light points %.2f, shade %.2f)", p ? ";" : "",
                     shadingName(command.shadings[p]), t.total, t.gbuffer, t.lightPoints, t.shade);
    }
    std::fprintf(stderr, "\n");
    if (command.verbose) printPhases(startupPhases().secondsSinceStart());
    return 0;
}

int runDevices(const DevicesCommand& command) {
    uint32_t before = validationMessageCount();
    std::vector<DeviceReport> reports;
    std::string chosen;
    try {
        VulkanContext context({command.validation, "", RayPath::Auto, {}, {}, false});  // it makes no pipeline
        reports = context.deviceReports();
        chosen = context.chosenDevice().name;
    } catch (const Error& e) {
        // No usable device: still list what is there, and why each is refused.
        reports = listDevices();
        if (reports.empty()) throw;
        std::fprintf(stderr, "illum: %s\n", e.what());
    }
    for (const DeviceReport& r : reports) {
        std::printf("[%u] %s (%s, Vulkan %s, driver %s): %s, %s%s\n", r.index, r.name.c_str(), r.type.c_str(),
                    r.apiVersion.c_str(), r.driver.c_str(), r.usable ? "usable" : "refused", r.reason.c_str(),
                    r.name == chosen ? " (chosen)" : "");
        // The path --rays auto takes, and the other where the device has both.
        if (r.usable)
            std::printf("    shadow rays: %s (%s)%s\n",
                        r.autoRays == RayPath::Query ? "query, by the device's ray queries"
                                                     : "compute, through the scene's BVH in a compute shader",
                        r.autoRaysReason.c_str(),
                        !r.rayQueriesLack.empty() ? ""
                        : r.autoRays == RayPath::Query ? "; --rays compute also works"
                                                       : "; --rays query also works");
        for (const std::string& quirk : r.quirks) std::printf("    quirk: %s\n", quirk.c_str());
    }
    if (int status = failOnValidationMessages(command.validation, before)) return status;
    return chosen.empty() ? 1 : 0;
}

}  // namespace illum
