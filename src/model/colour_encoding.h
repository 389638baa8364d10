// How a linear value becomes an 8-bit channel: sRGB-encoded, as colour
// textures and PNGs store it, or the clamped linear value as it is.
#pragma once

#include <cstdint>

#include "named_values.h"

namespace illum {

enum class Encoding { Srgb, Linear };
inline constexpr NameTable<Encoding, 2> kEncodingNames{{{Encoding::Srgb, "srgb"}, {Encoding::Linear, "linear"}}};

// `linear` clamped to [0, 1] (NaN as 0), encoded, and rounded to 0..255.
uint8_t encodeChannel(float linear, Encoding encoding);

}  // namespace illum
