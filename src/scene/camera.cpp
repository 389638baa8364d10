#include "camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace illum {

CameraRays cameraRays(const Camera& camera, uint32_t width, uint32_t height) {
    CameraRays rays;
    double aspect = double(width) / double(height);
    glm::dvec3 eye(camera.eye), target(camera.target), up(camera.up);
    rays.eye = eye;
    rays.forward = glm::normalize(target - eye);
    glm::dvec3 right = glm::normalize(glm::cross(rays.forward, up));
    glm::dvec3 trueUp = glm::cross(right, rays.forward);
    glm::dmat4 view = glm::lookAt(eye, target, up);
    // Reversed depth: near maps to 1 and far to 0 (the planes passed swapped).
    // A float depth buffer then has its finest steps far away, where 1 / z
    // has its smallest ones, so a near plane of 0.05 with a far one of 1e6
    // does not z-fight (docs/design.md).
    glm::dmat4 projection;
    if (camera.orthoHeight > 0.0f) {
        double halfHeight = camera.orthoHeight * 0.5, halfWidth = halfHeight * aspect;
        rays.orthographic = true;
        rays.right = right * halfWidth;
        rays.up = trueUp * halfHeight;
        projection = glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight,
                                double(camera.farPlane), double(camera.nearPlane));
    } else {
        double tanHalf = std::tan(glm::radians(double(camera.fovYDeg)) * 0.5);
        rays.right = right * (tanHalf * aspect);
        rays.up = trueUp * tanHalf;
        projection = glm::perspective(glm::radians(double(camera.fovYDeg)), aspect,
                                      double(camera.farPlane), double(camera.nearPlane));
    }
    projection[1][1] *= -1.0;  // Vulkan's y points down
    rays.viewProjection = projection * view;
    return rays;
}

void pixelRay(const CameraRays& camera, uint32_t width, uint32_t height, uint32_t x, uint32_t y,
              glm::dvec3& origin, glm::dvec3& direction) {
    double ndcX = (x + 0.5) / width * 2.0 - 1.0;
    double ndcY = (y + 0.5) / height * 2.0 - 1.0;
    glm::dvec3 offset = ndcX * camera.right - ndcY * camera.up;
    if (camera.orthographic) {
        origin = camera.eye + offset;
        direction = camera.forward;
    } else {
        origin = camera.eye;
        direction = glm::normalize(camera.forward + offset);
    }
}

}  // namespace illum
