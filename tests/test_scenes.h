// Small scenes built in code for the tests, so that each test says exactly
// what it renders.
#pragma once

#include <glm/gtc/matrix_transform.hpp>

#include <optional>
#include <vector>

#include "builtin_meshes.h"
#include "scene.h"
#include "scene_builder.h"

namespace illum::test {

inline Model modelOf(MeshPart part) {
    Model model;
    model.parts.push_back(std::move(part));
    return model;
}

// A scene of one model, placed by `transform`, with its own materials or `material`.
inline Scene sceneOf(const Model& model, const glm::mat4& transform = glm::mat4(1.0f),
                     const std::optional<Material>& material = std::nullopt) {
    SceneBuilder builder;
    builder.addModel(model, transform, material);
    Scene scene;
    builder.finish(scene);
    return scene;
}

inline Material testMaterial(glm::vec3 kd, glm::vec3 ks, float ns, glm::vec3 ka = glm::vec3(0.2f),
                             glm::vec3 emission = glm::vec3(0.0f)) {
    Material m;
    m.ka = ka;
    m.kd = kd;
    m.ks = ks;
    m.ns = ns;
    m.emission = emission;
    return m;
}

// A sphere (its far side turned from the lights: N.L <= 0 there) over a
// subdivided floor, seen from the front and above.
inline Scene sphereOnFloor(std::vector<Light> lights, bool orthographic = false) {
    SceneBuilder builder;
    builder.addModel(modelOf(makeSphere(16, 10)),
                     glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
                     testMaterial({0.7f, 0.3f, 0.2f}, {0.8f, 0.8f, 0.8f}, 24.0f, {0.3f, 0.2f, 0.1f},
                                  {0.02f, 0.0f, 0.05f}));
    builder.addModel(modelOf(makePlane(3)), glm::scale(glm::mat4(1.0f), glm::vec3(3.0f)),
                     testMaterial({0.5f, 0.6f, 0.7f}, {0.5f, 0.5f, 0.5f}, 8.0f));
    Scene scene;
    builder.finish(scene);
    scene.camera.eye = {0.5f, 2.5f, 5.0f};
    scene.camera.target = {0.0f, 0.6f, 0.0f};
    scene.camera.fovYDeg = 45.0f;
    if (orthographic) scene.camera.orthoHeight = 4.5f;
    scene.ambient = {0.1f, 0.12f, 0.15f};
    scene.background = {0.05f, 0.0f, 0.1f};
    scene.lights = std::move(lights);
    return scene;
}

inline Light pointLight(glm::vec3 position, glm::vec3 intensity, glm::vec3 attenuation = {1, 0, 0},
                        float range = 0.0f) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.intensity = intensity;
    l.attenuation = attenuation;
    l.range = range;
    return l;
}

inline Light spotLight(glm::vec3 position, glm::vec3 direction, float cutoffDeg, float exponent,
                       glm::vec3 intensity, glm::vec3 attenuation = {1, 0, 0}, float range = 0.0f) {
    Light l = pointLight(position, intensity, attenuation, range);
    l.type = LightType::Spot;
    l.direction = glm::normalize(direction);
    l.cutoffDeg = cutoffDeg;
    l.exponent = exponent;
    return l;
}

inline Light directionalLight(glm::vec3 direction, glm::vec3 intensity) {
    Light l;
    l.type = LightType::Directional;
    l.direction = glm::normalize(direction);
    l.intensity = intensity;
    return l;
}

}  // namespace illum::test
