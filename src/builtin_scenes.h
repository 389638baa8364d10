// Scenes that need no file, named builtin:NAME.
//   default  what the three shading methods do differently: a coarse and a
//            fine sphere, and a two-triangle floor under a spot light whose
//            highlight falls between the floor's vertices
//   shapes   a cube, a torus and a sphere on a subdivided floor, three light types
#pragma once

#include <string>

#include "scene.h"

namespace illum {

Scene builtinScene(const std::string& name);  // "builtin:default", ...

}  // namespace illum
