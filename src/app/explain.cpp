// `illum explain`: renders the scene once (with the triangle ids), then asks
// the reference for the pixel or the row.
#include "explain.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "errors.h"
#include "gpu_types.h"
#include "image_output.h"
#include "renderer.h"
#include "vulkan_context.h"

namespace illum {

int runExplain(const ExplainCommand& command) {
    Scene scene = sceneForView(command.scene, command.sceneOptions, command.settings.width, command.settings.height,
                               command.proceduralLights, command.seed, command.time);
    RenderSettings settings = command.settings;
    settings.view = View::Shaded;
    settings.culling = Culling::None;
    uint32_t before = validationMessageCount();
    RenderResult result;
    {
        VulkanContext context({command.validation, command.device, command.rays, {}, {}, command.pipelineCache});
        Renderer::checkImageSize(context, settings.width, settings.height);
        Renderer renderer(context, scene);
        result = renderer.render(settings, Renderer::Readback::ColourAndTriangleIds);
    }
    if (int status = failOnValidationMessages(command.validation, before)) return status;

    if (command.pixel) {
        ExplainedPixel pixel;
        pixel.x = command.pixel->x;
        pixel.y = command.pixel->y;
        pixel.settings = settings;
        pixel.tone = command.tone.resolved(scene.source == SceneSource::Model);
        size_t i = size_t(pixel.y) * settings.width + pixel.x;
        pixel.model = reference::explainPixel(scene, reference::mipChains(scene), settings, needsMaterialInputs(scene),
                                              pixel.x, pixel.y, result.triangleIds[i], true);
        pixel.gpu = glm::dvec3(result.rgba[4 * i], result.rgba[4 * i + 1], result.rgba[4 * i + 2]);
        std::string text = command.json ? explanationJson(scene, pixel).dump(2) + "\n" : explanationText(scene, pixel);
        std::fputs(text.c_str(), stdout);
        return 0;
    }

    uint32_t y = *command.row;
    std::vector<uint32_t> ids(result.triangleIds.begin() + ptrdiff_t(size_t(y) * settings.width),
                              result.triangleIds.begin() + ptrdiff_t(size_t(y + 1) * settings.width));
    RowProfile profile = rowProfile(scene, settings, command.rowShadings, y, ids);
    std::string csv = rowProfileCsv(profile);
    if (!command.plot.empty()) {
        std::string title = command.scene + ", row " + std::to_string(y) + " of " + std::to_string(settings.width) +
                            "x" + std::to_string(settings.height) + ", " + specularName(settings.specular) +
                            " specular, " + std::to_string(scene.lights.size()) + " lights";
        writeTextFile(command.plot, rowProfileSvg(profile, command.channel, title));
    }
    if (!command.csv.empty()) writeTextFile(command.csv, csv);
    if (command.plot.empty() && command.csv.empty()) std::fputs(csv.c_str(), stdout);
    for (const std::string* written : {&command.plot, &command.csv})
        if (!written->empty()) std::fprintf(stderr, "illum: wrote %s\n", written->c_str());
    return 0;
}

}  // namespace illum
