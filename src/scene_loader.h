// Turns the SCENE argument of `illum render` into a Scene:
//   builtin:NAME         a built-in scene (builtin_scenes.h)
//   FILE.gltf, FILE.glb  a glTF model, with its lights and camera or fitted ones
//   FILE.json (or any other name)  a scene file (docs/scene-format.md)
// Every failure is an illum::Error whose message names the file and the problem.
#pragma once

#include <string>

#include "scene.h"

namespace illum {

Scene loadScene(const std::string& argument);

// loadScene for a command: also writes each of the scene's notes (what it
// has that illum ignores) to stderr, one line each.
Scene loadSceneForCommand(const std::string& argument);

// Parses scene-file text; `path` names it in errors and anchors relative mesh paths.
Scene parseSceneJson(const std::string& text, const std::string& path);

}  // namespace illum
