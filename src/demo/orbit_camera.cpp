#include "orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace illum {

OrbitCamera::OrbitCamera(const Camera& start) : start_(start) { reset(); }

void OrbitCamera::reset() {
    target_ = glm::dvec3(start_.target);
    up_ = glm::normalize(glm::dvec3(start_.up));
    glm::dvec3 offset = glm::dvec3(start_.eye) - target_;
    distance_ = std::max(glm::length(offset), 1e-6);
    glm::dvec3 direction = offset / distance_;
    pitch_ = std::asin(std::clamp(glm::dot(direction, up_), -1.0, 1.0));
    glm::dvec3 horizontal = direction - glm::dot(direction, up_) * up_;
    if (glm::length(horizontal) < 1e-9) {  // looking straight along up: any horizontal axis
        horizontal = std::abs(up_.x) < 0.9 ? glm::cross(up_, glm::dvec3(1, 0, 0)) : glm::cross(up_, glm::dvec3(0, 0, 1));
    }
    ex_ = glm::normalize(horizontal);
    ez_ = glm::cross(ex_, up_);
    yaw_ = 0.0;
    orthoHeight_ = start_.orthoHeight;
    moved_ = false;
}

void OrbitCamera::restart(const Camera& start) {
    start_ = start;
    if (!moved_) reset();
}

void OrbitCamera::orbit(double dx, double dy) {
    constexpr double kLimit = 1.55;  // just short of straight up or down
    yaw_ -= dx * 0.01;
    pitch_ = std::clamp(pitch_ + dy * 0.01, -kLimit, kLimit);
    moved_ = true;
}

void OrbitCamera::pan(double dx, double dy, uint32_t viewportHeight) {
    Camera c = camera();
    glm::dvec3 forward = glm::normalize(glm::dvec3(c.target - c.eye));
    glm::dvec3 right = glm::normalize(glm::cross(forward, up_));
    glm::dvec3 up = glm::cross(right, forward);
    double viewHeight = orthoHeight_ > 0.0 ? orthoHeight_
                                           : 2.0 * distance_ * std::tan(glm::radians(double(c.fovYDeg)) * 0.5);
    double scale = viewHeight / std::max(viewportHeight, 1u);
    target_ += (-dx * right + dy * up) * scale;
    moved_ = true;
}

void OrbitCamera::zoom(double steps) {
    double factor = std::pow(0.9, steps);
    distance_ = std::max(distance_ * factor, 1e-4);
    orthoHeight_ *= factor;
    moved_ = true;
}

Camera OrbitCamera::camera() const {
    if (!moved_) return start_;  // bit for bit the scene's camera
    Camera c = start_;
    glm::dvec3 direction = std::cos(pitch_) * (std::cos(yaw_) * ex_ + std::sin(yaw_) * ez_) + std::sin(pitch_) * up_;
    c.target = glm::vec3(target_);
    c.eye = glm::vec3(target_ + distance_ * direction);
    c.up = glm::vec3(up_);
    c.orthoHeight = float(orthoHeight_);
    return c;
}

}  // namespace illum
