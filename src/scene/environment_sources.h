// Where an environment comes from (--environment, a scene file's
// "environment"): none, the built-in room, or an equirectangular Radiance
// HDR file; and the one that a scene gets when it names none.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "environment.h"

namespace illum {

// The built-in studio (docs/design.md, "Environment light"): a grey room
// with soft-edged panels of light on its ceiling and walls, drawn by
// illum's own code at 256 x 128.
EquirectMap roomMap();

// An equirectangular .hdr (Radiance RGBE) read with stb_image. Throws
// Error "<path>: <problem>" for a file that is missing, empty, not HDR,
// truncated, with bad run-length data, larger than 16384 x 8192, or with
// radiance that is not finite or over 1e30.
EquirectMap readHdrMap(const std::string& path);
// The same for a file's bytes already read (`path` names it in errors).
EquirectMap decodeHdrMap(const std::vector<unsigned char>& bytes, const std::string& path);

// "none" (nullptr), "room" (made once per process, and shared), or a
// .hdr's path, read and prefiltered.
std::shared_ptr<const Environment> loadEnvironment(const std::string& choice);

}  // namespace illum
