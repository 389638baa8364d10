// nlohmann::json and tinygltf parse nested arrays and objects by recursion,
// so a few kilobytes of '[' overflow the stack. Every JSON text illum reads
// (scene files, glTF) is checked with this first.
#pragma once

#include <cstddef>
#include <string>

namespace illum {

constexpr size_t kMaxJsonDepth = 128;

// Throws Error "<path>: JSON nested deeper than 128 levels".
void checkJsonDepth(const std::string& path, const char* text, size_t size);

}  // namespace illum
