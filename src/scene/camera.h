// The camera as the GPU passes and the CPU reference both use it: the
// view-projection for the rasteriser, and the ray through each pixel centre.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

#include "scene.h"

namespace illum {

struct CameraRays {
    glm::dmat4 viewProjection;  // Vulkan clip space: y down, depth 1 at the near plane and 0 at the far one
    glm::dvec3 eye;
    glm::dvec3 forward;  // unit
    glm::dvec3 right;    // half the view's width at distance 1 (orthographic: in world units)
    glm::dvec3 up;       // likewise for the height
    bool orthographic = false;
};

CameraRays cameraRays(const Camera& camera, uint32_t width, uint32_t height);

// The ray through the centre of pixel (x, y); row 0 is the top of the image.
void pixelRay(const CameraRays& camera, uint32_t width, uint32_t height, uint32_t x, uint32_t y,
              glm::dvec3& origin, glm::dvec3& direction);

}  // namespace illum
