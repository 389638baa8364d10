// Scenes that need no file, named builtin:NAME.
//   default  what the three shading methods do differently: a coarse and a
//            fine sphere, and a two-triangle floor under a spot light whose
//            highlight falls between the floor's vertices (polished: k_r 0.3)
//   shapes   a cube, a torus and a sphere on a subdivided floor, three light types
//   gallery  for Whitted: a mirror wall, a glass and a gold sphere and a few
//            shapes on a polished floor, three shadowing point lights
//   city     for benchmarks: a floor and a grid of boxes with spheres on them,
//            ?blocks=N (12; N^2 blocks) &detail=D (16; sphere segments), about
//            N^2 (12 + D^2) triangles (blocks=64 gives about a million); one
//            directional light
#pragma once

#include <string>

#include "scene.h"

namespace illum {

Scene builtinScene(const std::string& name);  // "builtin:default", ...

}  // namespace illum
