// Mip chains for the textures: each level half the one before (rounded
// down, at least 1), each texel the mean of the 2 x 2 (or fewer, at an odd
// edge) texels below it. Colour textures are averaged in linear light and
// stored sRGB-encoded again; data textures are averaged as they are.
#pragma once

#include <vector>

#include "material.h"

namespace illum {

// Level 0 (the texture itself) and every level down to 1 x 1.
std::vector<Texture> mipChain(const Texture& texture, bool srgb);
// The same levels written back to back into `out`, with no level copied on
// the way (gpu_types.h's textureLayout says where each starts).
void writeMipChain(const Texture& texture, bool srgb, uint32_t* out);

// Whether a colour slot (base colour, emission) reads each texture: its
// chain is then made in linear light (a texture read both ways is rare,
// and gets that chain in both).
std::vector<bool> texturesReadAsColour(const std::vector<Material>& materials, size_t textureCount);

// Where flat and Gouraud read a texture (docs/design.md, "Textures at the
// points"): a triangle's area in texture coordinates, and the width of the
// square footprint of a point that stands for an area A, sqrt(2 A).
double texcoordTriangleArea(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);
double pointFootprintWidth(double area);

}  // namespace illum
