// Where an environment comes from (--environment, a scene file's
// "environment"): none, the built-in room, or an equirectangular Radiance
// HDR file; and the one that a scene gets when it names none.
#pragma once

#include <memory>
#include <string>

#include "environment.h"

namespace illum {

// The built-in studio (docs/design.md, "Environment light"): a grey room
// with soft-edged panels of light on its ceiling and walls, drawn by
// illum's own code at 256 x 128.
EquirectMap roomMap();

// An equirectangular .hdr (Radiance RGBE) read with stb_image. Throws
// Error "<path>: <problem>" for a file that is missing, empty, not HDR,
// truncated or larger than 16384 x 8192.
EquirectMap readHdrMap(const std::string& path);

// "none" (nullptr), "room" (made once per process, and shared), or a
// .hdr's path, read and prefiltered.
std::shared_ptr<const Environment> loadEnvironment(const std::string& choice);

}  // namespace illum
