// Writes a render to a file, all or nothing: the bytes go to a temporary file
// beside the target, which is renamed over it only when complete.
//   .png  8-bit RGBA: the linear value exposed and mapped as `tone` says
//         (clamped to [0, 1] by default), sRGB-encoded unless `encoding` is
//         Linear
//   .pfm  32-bit float RGB, the linear sum, unclamped, with no exposure or
//         tone mapping (rows stored bottom to top, as the format wants)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "colour_encoding.h"

namespace illum {

// Throws Error naming the file for an unknown extension or a failed write.
void writeImage(const std::string& path, uint32_t width, uint32_t height, const std::vector<float>& rgba,
                Encoding encoding, const Tone& tone = {});

// Writes `bytes` to `path` through a temporary file renamed over it.
void writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes);
void writeTextFile(const std::string& path, const std::string& text);

// Writes 8-bit RGBA (rows top to bottom) as a PNG, all or nothing.
void writePng(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba8);

// Averages each `factor` x `factor` block of an RGBA float image (a box
// filter, in whatever light the values are in: linear, for illum's renders).
// `width` and `height` are the large image's, multiples of `factor`.
std::vector<float> boxDownsample(const std::vector<float>& rgba, uint32_t width, uint32_t height, uint32_t factor);

// True for the extensions writeImage takes (checked before rendering).
bool isSupportedImagePath(const std::string& path);

// Reads a PFM that writeImage wrote (for tests and tools): RGB floats, row 0 at the top.
bool readPfm(const std::string& path, uint32_t& width, uint32_t& height, std::vector<float>& rgb);

}  // namespace illum
