#include "environment_buffers.h"

#include "render_pipelines.h"

namespace illum {

EnvironmentBuffers::EnvironmentBuffers(const VulkanContext& context, std::shared_ptr<const Environment> environment)
    : environment_(std::move(environment)) {
    std::vector<glm::vec4> texels;
    if (environment_) {
        // Each level but the last in a slot of ILLUM_ENVIRONMENT_SLOT texels,
        // and the last after them, as environment.glsl's levelPlace finds them.
        for (size_t k = 0; k < environment_->levels.size(); ++k) {
            const std::vector<glm::vec4>& level = environment_->levels[k].texels;
            texels.insert(texels.end(), level.begin(), level.end());
            if (k + 1 < environment_->levels.size()) texels.resize((k + 1) * ILLUM_ENVIRONMENT_SLOT, glm::vec4(0.0f));
        }
    } else {
        texels.push_back(glm::vec4(0.0f));
    }
    checkTexelCount(context, texels.size(), "the environment's prefiltered levels");
    texels_ = uploadBuffer(context, texels, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
    view_ = texelView(context, texels_, VK_FORMAT_R32G32B32A32_SFLOAT);
}

void EnvironmentBuffers::describe(DescriptorContents& contents) const {
    contents.texels(ILLUM_BINDING_ENVIRONMENT, view_);
}

void EnvironmentBuffers::describe(gpu::Frame& frame, bool background, float blur) const {
    if (!environment_) return;
    // Each coefficient times its harmonic's constant, which environment.glsl leaves out.
    for (size_t i = 0; i < 9; ++i)
        frame.irradiance[i] =
            glm::vec4(glm::vec3(glm::dvec3(environment_->irradiance[i]) * kHarmonicScales[i]), 0.0f);
    frame.environment = glm::vec4(background ? 1.0f : 0.0f, float(backgroundLevel(blur)),
                                  float(environment_->levels.back().width), 0.0f);
}

}  // namespace illum
