// The lights' animation in the demo (and `illum render --time`): every
// light turns about the vertical axis through the scene's centre, by
// `speed * t` radians at time t. Deterministic: the demo steps t by 1/60 s
// a frame, whatever the wall clock says.
#pragma once

#include <vector>

#include "scene.h"

namespace illum {

constexpr double kDefaultAnimationSpeed = 0.5;  // radians a second
constexpr double kAnimationStep = 1.0 / 60.0;   // seconds a demo frame

std::vector<Light> animateLights(const std::vector<Light>& lights, const Scene& scene, double angle);

}  // namespace illum
