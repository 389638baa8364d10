// What each command does once its arguments are parsed. Each returns the
// process exit status; errors are thrown (main.cpp reports them).
#pragma once

#include "cli.h"

namespace illum {

int runRender(const RenderCommand& command);
int runDevices(const DevicesCommand& command);

// The scene as `render` and `explain` show it: loaded, a fitted camera
// refitted to the view's shape, the procedural lights added, the lights
// animated to `time` and their shadows chosen.
Scene sceneForView(const std::string& argument, const SceneOptions& options, uint32_t width, uint32_t height,
                   std::optional<uint32_t> proceduralLights, uint64_t seed, double time);

// 1, with a line on stderr, when `validation` is on and the layer reported
// messages since `before` (validationMessageCount()); else 0.
int failOnValidationMessages(bool validation, uint32_t before);

}  // namespace illum
