#include "model.h"

#include <cmath>
#include <utility>

namespace illum {

void transformPart(MeshPart& part, const glm::mat4& transform) {
    glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(transform)));
    for (glm::vec3& p : part.positions) p = glm::vec3(transform * glm::vec4(p, 1.0f));
    for (glm::vec3& n : part.normals) n = glm::normalize(normalMatrix * n);
    if (glm::determinant(glm::mat3(transform)) < 0.0f)
        for (size_t i = 0; i + 2 < part.indices.size(); i += 3)
            std::swap(part.indices[i + 1], part.indices[i + 2]);
}

std::vector<glm::vec3> averagedFaceNormals(const std::vector<glm::vec3>& positions,
                                           const std::vector<uint32_t>& indices) {
    std::vector<glm::vec3> sums(positions.size(), glm::vec3(0.0f));
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        const glm::vec3& a = positions[indices[i]];
        glm::vec3 n = glm::cross(positions[indices[i + 1]] - a, positions[indices[i + 2]] - a);
        float length = glm::length(n);
        if (!(length > 0.0f)) continue;  // a degenerate face has no normal to give
        for (int k = 0; k < 3; ++k) sums[indices[i + k]] += n / length;
    }
    for (glm::vec3& n : sums) {
        float length = glm::length(n);
        n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return sums;
}

Light transformLight(Light light, const glm::mat4& transform) {
    light.position = glm::vec3(transform * glm::vec4(light.position, 1.0f));
    glm::vec3 direction = glm::mat3(transform) * light.direction;
    if (glm::length(direction) > 0.0f) light.direction = glm::normalize(direction);
    return light;
}

Camera transformCamera(Camera camera, const glm::mat4& transform) {
    glm::vec3 forward = glm::mat3(transform) * (camera.target - camera.eye);
    glm::vec3 up = glm::mat3(transform) * camera.up;
    camera.eye = glm::vec3(transform * glm::vec4(camera.eye, 1.0f));
    camera.target = camera.eye + forward;
    camera.up = glm::normalize(up);
    return camera;
}

}  // namespace illum
