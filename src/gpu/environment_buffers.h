// The scene's environment on the device (shaders/environment.glsl): every
// level of its prefiltered ladder in one uniform texel buffer, and what the
// frame uniform says of it.
#pragma once

#include "environment.h"
#include "gpu_resources.h"
#include "shared_types.h"
#include "vk_handle.h"

namespace illum {

class VulkanContext;
struct DescriptorContents;
struct Scene;

class EnvironmentBuffers {
public:
    // `environment` may be null: one texel then, never read, since every
    // binding needs a buffer.
    EnvironmentBuffers(const VulkanContext& context, std::shared_ptr<const Environment> environment);
    EnvironmentBuffers(EnvironmentBuffers&&) = delete;

    bool present() const { return environment_ != nullptr; }
    void describe(DescriptorContents& contents) const;
    // The frame's irradiance coefficients and levels, and whether (and how
    // blurred) the background shows the environment.
    void describe(gpu::Frame& frame, bool background, float blur) const;

private:
    std::shared_ptr<const Environment> environment_;
    Buffer texels_;
    OwnedBufferView view_;  // destroyed before the buffer
};

}  // namespace illum
