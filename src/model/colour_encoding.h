// How a linear value becomes an 8-bit channel: first brought into [0, 1]
// (an exposure, then clipped or tone-mapped), then sRGB-encoded, as colour
// textures and PNGs store it, or the clamped linear value as it is.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>

#include "named_values.h"

namespace illum {

enum class Encoding { Srgb, Linear };
inline constexpr NameTable<Encoding, 2> kEncodingNames{{{Encoding::Srgb, "srgb"}, {Encoding::Linear, "linear"}}};

// `linear` clamped to [0, 1] (NaN as 0), encoded, and rounded to 0..255.
uint8_t encodeChannel(float linear, Encoding encoding);

// --tonemap: clip each channel at 1, or the Khronos PBR Neutral tone mapper
// (2024), which keeps base colours between 0.08 and 0.8 as they are (less
// 0.04) and rolls brighter values off toward white without a hue shift.
enum class ToneMap { Clip, Neutral };
inline constexpr NameTable<ToneMap, 2> kToneMapNames{{{ToneMap::Clip, "clip"}, {ToneMap::Neutral, "neutral"}}};

// What a displayed image does to the linear sum before encoding it: scale it
// by 2^exposure (EV), then map it. PFM files take the sum as it is.
struct Tone {
    ToneMap map = ToneMap::Clip;
    double exposure = 0.0;
    bool identity() const { return map == ToneMap::Clip && exposure == 0.0; }
};

// What a command asks for (--tonemap, --exposure): the map unless given is
// Neutral for a glTF model, as glTF viewers show one, and Clip for the rest,
// whose images stay as they were.
struct ToneChoice {
    std::optional<ToneMap> map;
    double exposure = 0.0;
    Tone resolved(bool gltfModel) const {
        return {map.value_or(gltfModel ? ToneMap::Neutral : ToneMap::Clip), exposure};
    }
};

// The Khronos PBR Neutral mapping of a linear Rec. 709 colour (negative
// channels and NaN taken as 0); the result lies in [0, 1].
glm::dvec3 khronosPbrNeutral(glm::dvec3 linear);

// `linear` with the exposure applied and mapped: in [0, 1] for Neutral;
// for Clip, scaled only (encodeChannel clamps).
glm::dvec3 toneMapped(glm::dvec3 linear, const Tone& tone);

}  // namespace illum
