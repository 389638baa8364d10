// Places models into a scene: object transforms, material overrides,
// computed normals, and the defaults a scene needs when it names none
// (a camera fitted to the bounds, a light, seeded procedural lights).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "model.h"
#include "scene.h"

namespace illum {

class SceneBuilder {
public:
    // Appends the model's triangles in world space. `override` replaces every
    // material of the model (its textures stay with it only without override).
    // `doubleSided`, when given, sets Material::doubleSided on every material
    // the model's triangles use here.
    void addModel(const Model& model, const glm::mat4& transform, const std::optional<Material>& override,
                  std::optional<bool> doubleSided = std::nullopt);

    // Lights and cameras that the added models carried (glTF), in world space.
    const std::vector<Light>& modelLights() const { return modelLights_; }
    const std::vector<ModelCamera>& modelCameras() const { return modelCameras_; }

    // Moves the geometry into `scene` and computes its bounds.
    void finish(Scene& scene);

private:
    Scene geometry_;
    std::vector<Light> modelLights_;
    std::vector<ModelCamera> modelCameras_;
};

// --camera: "" the scene's own camera (a model's first, or fitted), "fit"
// (framing the bounds, with near and far from them), or one of the models'
// cameras by glTF index or name. Returns the camera it chooses, or nullopt
// for "" (the caller's default); throws Error "--camera X: why" for one that
// is not there.
std::optional<Camera> chosenCamera(const std::string& choice, const std::vector<ModelCamera>& cameras,
                                   const Scene& scene);

// A scene of one model as it is: its own camera (or the one `cameraChoice`
// names, as chosenCamera) and lights, or fitted ones.
Scene sceneFromModel(const Model& model, const std::string& cameraChoice = "");
Scene sceneFromModel(Model&& model, const std::string& cameraChoice = "");  // its textures moved, not copied

// A perspective camera that frames the scene's vertices, from the front and
// a little above, in a view `aspect` (width / height) wide: the model spans
// 90% of the view's width or height, whichever it fills first, centred.
// Near and far come from the vertices' depths. Camera::fitted.
Camera fitCamera(const Scene& scene, float aspect = 1.0f);

// A fitted camera fitted again for a width x height view; any other camera as it is.
Camera fittedToView(const Camera& camera, const Scene& scene, uint32_t width, uint32_t height);

// A scene's own camera for one of `panels` views side by side, each 1/panels
// of the width the camera would otherwise fill: it sees as wide as it does
// there (and so more above and below), so that each panel shows the whole
// picture smaller rather than its middle strip. A fitted camera, or one
// panel, as it is (a fitted camera is fitted to each panel instead).
Camera widenedForPanels(const Camera& camera, uint32_t panels);

// The light a scene gets when neither it nor its models give one: white,
// directional, from above the camera's left shoulder.
Light defaultLight(const Camera& camera);

// Appends `count` point lights, seeded and deterministic (same count and seed,
// same lights, on every machine), spread over the scene's bounds and a little
// above them, with a finite range.
void addProceduralLights(Scene& scene, uint32_t count, uint64_t seed);

}  // namespace illum
