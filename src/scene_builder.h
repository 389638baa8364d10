// Places models into a scene: object transforms, material overrides,
// computed normals, and the defaults a scene needs when it names none
// (a camera fitted to the bounds, a light, seeded procedural lights).
#pragma once

#include <cstdint>
#include <optional>

#include "model.h"
#include "scene.h"

namespace illum {

class SceneBuilder {
public:
    // Appends the model's triangles in world space. `override` replaces every
    // material of the model (its textures stay with it only without override).
    void addModel(const Model& model, const glm::mat4& transform,
                  const std::optional<Material>& override);

    // Lights and the first camera that the added models carried (glTF).
    const std::vector<Light>& modelLights() const { return modelLights_; }
    const std::optional<Camera>& modelCamera() const { return modelCamera_; }

    // Moves the geometry into `scene` and computes its bounds.
    void finish(Scene& scene);

private:
    Scene geometry_;
    std::vector<Light> modelLights_;
    std::optional<Camera> modelCamera_;
};

// A scene of one model as it is: its own camera and lights, or fitted ones.
Scene sceneFromModel(const Model& model);

// A perspective camera that sees the whole of `bounds`, from the front and a little above.
Camera fitCamera(const Bounds& bounds);

// The light a scene gets when neither it nor its models give one: white,
// directional, from above the camera's left shoulder.
Light defaultLight(const Camera& camera);

// Appends `count` point lights, seeded and deterministic (same count and seed,
// same lights, on every machine), spread over the scene's bounds and a little
// above them, with a finite range.
void addProceduralLights(Scene& scene, uint32_t count, uint64_t seed);

}  // namespace illum
