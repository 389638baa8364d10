#include "light_animation.h"

#include <glm/gtc/matrix_transform.hpp>

namespace illum {

std::vector<Light> animateLights(const std::vector<Light>& lights, const Scene& scene, double angle) {
    if (angle == 0.0) return lights;
    glm::vec3 axis = glm::normalize(scene.camera.up);
    glm::vec3 centre = scene.bounds.centre();
    glm::mat4 turn = glm::translate(glm::mat4(1.0f), centre) * glm::rotate(glm::mat4(1.0f), float(angle), axis) *
                     glm::translate(glm::mat4(1.0f), -centre);
    std::vector<Light> out = lights;
    for (Light& light : out) {
        light.position = glm::vec3(turn * glm::vec4(light.position, 1.0f));
        light.direction = glm::normalize(glm::mat3(turn) * light.direction);
    }
    return out;
}

}  // namespace illum
