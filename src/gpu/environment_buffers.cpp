#include "environment_buffers.h"

#include "render_pipelines.h"

namespace illum {

static_assert(ILLUM_ENVIRONMENT_LEVELS == kEnvironmentLevels, "the shaders' ladder is the model's");

EnvironmentBuffers::EnvironmentBuffers(const VulkanContext& context, std::shared_ptr<const Environment> environment)
    : environment_(std::move(environment)) {
    std::vector<glm::vec4> texels;
    if (environment_) {
        for (size_t k = 0; k < environment_->levels.size(); ++k) {
            const EnvironmentLevel& level = environment_->levels[k];
            levels_[k] = glm::uvec4(uint32_t(texels.size()), level.width, level.height, 0);
            texels.insert(texels.end(), level.texels.begin(), level.texels.end());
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
    for (size_t i = 0; i < 9; ++i) frame.irradiance[i] = glm::vec4(environment_->irradiance[i], 0.0f);
    for (size_t k = 0; k < levels_.size(); ++k) frame.environmentLevels[k] = levels_[k];
    frame.environment = glm::vec4(background ? 1.0f : 0.0f, float(kEnvironmentLevels - 1) * (1.0f - blur), 0.0f, 0.0f);
}

}  // namespace illum
