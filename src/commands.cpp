#include "commands.h"

#include <cstdio>

#include "errors.h"
#include "renderer.h"
#include "scene_builder.h"
#include "scene_loader.h"
#include "vulkan_context.h"

namespace illum {
namespace {

int failOnValidationMessages(bool validation, uint32_t before) {
    uint32_t messages = validationMessageCount() - before;
    if (validation && messages > 0) {
        std::fprintf(stderr, "illum: the validation layer reported %u message(s)\n", messages);
        return 1;
    }
    return 0;
}

}  // namespace

int runRender(const RenderCommand& command) {
    // Input first: a bad scene fails before any GPU work.
    Scene scene = loadScene(command.scene);
    if (command.proceduralLights) addProceduralLights(scene, *command.proceduralLights, command.seed);

    uint32_t before = validationMessageCount();
    RenderResult result;
    std::string deviceName;
    {
        VulkanContext context({command.validation, command.device});
        deviceName = context.chosenDevice().name;
        Renderer renderer(context, scene);
        result = renderer.render(command.settings);
    }
    if (int status = failOnValidationMessages(command.validation, before)) return status;
    writeImage(command.output, result.width, result.height, result.rgba, command.encoding);
    std::fprintf(stderr,
                 "illum: wrote %s (%ux%u, %s shading, %s specular, %zu triangles, %zu lights) on %s; "
                 "GPU %.2f ms (G-buffer %.2f, light points %.2f, shade %.2f)\n",
                 command.output.c_str(), result.width, result.height, shadingName(command.settings.shading),
                 specularName(command.settings.specular), scene.triangleCount(), scene.lights.size(),
                 deviceName.c_str(), result.times.total, result.times.gbuffer, result.times.lightPoints,
                 result.times.shade);
    return 0;
}

int runDevices(const DevicesCommand& command) {
    uint32_t before = validationMessageCount();
    std::vector<DeviceReport> reports;
    std::string chosen;
    try {
        VulkanContext context({command.validation, ""});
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
    }
    if (int status = failOnValidationMessages(command.validation, before)) return status;
    return chosen.empty() ? 1 : 0;
}

}  // namespace illum
