// Reads a whole file a user named (a scene file, a glTF or GLB), with the
// checks every such read needs first: it exists, it is a regular file, and
// it is no larger than the caller allows.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace illum {

// Throws Error "<path>: no such file", "<path>: not a regular file",
// "<path>: <tooLarge>" past maxBytes, or "<path>: cannot be read".
std::vector<unsigned char> readInputFile(const std::string& path, uint64_t maxBytes, const std::string& tooLarge);

}  // namespace illum
