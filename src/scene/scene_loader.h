// Turns the SCENE argument of `illum render` into a Scene:
//   builtin:NAME         a built-in scene (builtin_scenes.h)
//   FILE.gltf, FILE.glb  a glTF model, with its lights and camera or fitted ones
//   FILE.json (or any other name)  a scene file (docs/scene-format.md)
// Every failure is an illum::Error whose message names the file and the problem.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "scene.h"

namespace illum {

// What a command asks of the scene it loads.
// --background: the environment behind the scene, or the scene's colour.
enum class BackgroundChoice { Environment, Colour };
inline constexpr NameTable<BackgroundChoice, 2> kBackgroundNames{
    {{BackgroundChoice::Environment, "environment"}, {BackgroundChoice::Colour, "colour"}}};

struct SceneOptions {
    std::string camera;             // --camera: "", "fit", or a glTF camera's index or name (chosenCamera)
    std::optional<uint32_t> scene;  // --scene: which scene of a glTF file
    ShadowChoice shadows = ShadowChoice::Scene;  // --shadows (withShadows)
    std::optional<std::string> environment;      // --environment: none, room or a .hdr's path
    std::optional<BackgroundChoice> background;  // --background (default: the environment, where there is one)
    double backgroundBlur = 0.0;                 // --background-blur, 0 to 1
};

// A scene file, a glTF file or a built-in scene (SCENE of every command).
// Throws Error "<argument>: <problem>".
Scene loadScene(const std::string& argument, const SceneOptions& options = {});

// loadScene for a command: also applies --shadows to the scene's lights, and
// writes each of the scene's notes (what it has that illum ignores) to
// stderr, one line each.
Scene loadSceneForCommand(const std::string& argument, const SceneOptions& options);

// Parses scene-file text; `path` names it in errors and anchors relative
// mesh paths. `cameraChoice` as SceneOptions::camera; a chosen camera
// replaces the file's own.
Scene parseSceneJson(const std::string& text, const std::string& path, const std::string& cameraChoice = "");

}  // namespace illum
