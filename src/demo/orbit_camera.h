// The demo's camera control: orbit about a target, pan, zoom, reset, starting
// from the scene's camera (which it reproduces exactly until moved).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

#include "scene.h"

namespace illum {

class OrbitCamera {
public:
    explicit OrbitCamera(const Camera& start);

    void orbit(double dxPixels, double dyPixels);                       // 0.01 rad a pixel
    void pan(double dxPixels, double dyPixels, uint32_t viewportHeight);  // the target follows the cursor
    void zoom(double steps);                                            // 10% closer a step
    void reset();
    // A new start (a fitted camera refitted to a resized or split view): the
    // camera takes it now if the user has not moved it, else at the next reset.
    void restart(const Camera& start);
    Camera camera() const;

private:
    Camera start_;
    glm::dvec3 target_{0.0}, up_{0.0, 1.0, 0.0}, ex_{1.0, 0.0, 0.0}, ez_{0.0, 0.0, 1.0};
    double distance_ = 1.0, yaw_ = 0.0, pitch_ = 0.0, orthoHeight_ = 0.0;
    bool moved_ = false;
};

}  // namespace illum
