// Texture sampling from the texel buffer (shared_types.h, TextureInfo):
// wrap modes, nearest or bilinear filtering, and mip levels, as glTF's
// samplers say. Needs `texels` and `textures` (material_bindings.glsl).
#ifndef ILLUM_TEXTURES_GLSL
#define ILLUM_TEXTURES_GLSL

float srgbToLinear(float c) {
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

// Texel index i on an axis of n texels, wrapped as `mode` (ILLUM_WRAP_*).
int wrapTexel(int i, int n, uint mode) {
    if (mode == ILLUM_WRAP_CLAMP_TO_EDGE) return clamp(i, 0, n - 1);
    if (mode == ILLUM_WRAP_MIRRORED_REPEAT) {
        int period = ((i % (2 * n)) + 2 * n) % (2 * n);
        return period < n ? period : 2 * n - 1 - period;
    }
    return ((i % n) + n) % n;
}

// RGBA; `srgb` decodes RGB (alpha is always linear).
vec4 texel(TextureInfo info, int x, int y, uint samplerMode, bool srgb) {
    int w = int(info.offsetSize.y), h = int(info.offsetSize.z);
    x = wrapTexel(x, w, samplerMode & 3u);
    y = wrapTexel(y, h, (samplerMode >> 2) & 3u);
    vec4 c = unpackUnorm4x8(texels[info.offsetSize.x + uint(y * w + x)]);
    return srgb ? vec4(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), c.a) : c;
}

// One level, bilinear, or nearest: the same four texels, with the weights
// snapped to 0 or 1 (lavapipe runs both sides of a branch, so one path
// serves both filters). sRGB textures are decoded to linear before filtering.
vec4 sampleLevel(TextureInfo info, vec2 uv, bool nearest, uint samplerMode, bool srgb) {
    vec2 coord = uv * vec2(info.offsetSize.yz) - 0.5;
    vec2 base = floor(coord);
    vec2 f = coord - base;
    if (nearest) f = step(vec2(0.5), f);
    int x = int(base.x), y = int(base.y);
    vec4 top = mix(texel(info, x, y, samplerMode, srgb), texel(info, x + 1, y, samplerMode, srgb), f.x);
    vec4 bottom = mix(texel(info, x, y + 1, samplerMode, srgb), texel(info, x + 1, y + 1, samplerMode, srgb), f.x);
    return mix(top, bottom, f.y);
}

// The texture at `uv`, filtered as `samplerMode` says (Material::samplers).
// `dx`, `dy`: how uv changes to the next pixel right and down, the sides of
// the pixel's footprint. Magnified (the longer side at most one level-0
// texel), level 0 with the magnification filter. Minified without mipmaps,
// level 0. Minified with mipmaps, the footprint is anisotropic: N taps
// spaced evenly along its longer side, N = longer / shorter rounded (a
// footprint less than 1.5 times as long as it is wide takes one), up to
// ILLUM_ANISOTROPIC_TAPS, each at the level of detail log2(max(shorter,
// longer / N)), so the taps tile the footprint. Each tap is the nearest level
// or the two nearest blended (trilinear). A tap is always two samples, for
// the same reason as above. src/reference/reference_textures.cpp is this in
// C++, and docs/design.md, "Texture filtering", says why.
vec4 sampleTexture(uint firstLevel, vec2 uv, vec2 dx, vec2 dy, uint samplerMode, bool srgb) {
    if (firstLevel == ILLUM_NO_TEXTURE) return vec4(1.0);
    TextureInfo info = textures[firstLevel];
    vec2 size = vec2(info.offsetSize.yz);
    vec2 a = dx * size, b = dy * size;
    float longer = max(dot(a, a), dot(b, b)), shorter = min(dot(a, a), dot(b, b));
    float lod = 0.5 * log2(max(longer, 1e-30));
    bool magnified = !(lod > 0.0);
    uint mip = magnified ? ILLUM_MIP_NONE : (samplerMode >> ILLUM_MIP_SHIFT) & 3u;
    bool nearest = (samplerMode & (magnified ? ILLUM_SAMPLER_MAGNIFY_NEAREST : ILLUM_SAMPLER_MINIFY_NEAREST)) != 0u;
    uint taps = 1u;
    vec2 axis = vec2(0.0);
    if (mip != ILLUM_MIP_NONE) {
        float ratio = sqrt(longer / max(shorter, 1e-30));
        taps = uint(min(floor(ratio + 0.5), float(ILLUM_ANISOTROPIC_TAPS)));
        lod = max(0.5 * log2(max(shorter, 1e-30)), lod - log2(float(taps)));
        axis = dot(a, a) >= dot(b, b) ? dx : dy;
    }
    float top = float(info.offsetSize.w - 1u);
    float level = mip == ILLUM_MIP_NONE ? 0.0 : mip == ILLUM_MIP_NEAREST ? clamp(floor(lod + 0.5), 0.0, top) : clamp(lod, 0.0, top);
    uint lower = uint(floor(level)), upper = min(lower + 1u, uint(top));
    vec4 sum = vec4(0.0);
    for (uint i = 0u; i < taps; ++i) {
        vec2 at = uv + axis * ((float(i) + 0.5) / float(taps) - 0.5);
        sum += mix(sampleLevel(textures[firstLevel + lower], at, nearest, samplerMode, srgb),
                   sampleLevel(textures[firstLevel + upper], at, nearest, samplerMode, srgb), level - float(lower));
    }
    return sum / float(taps);
}

#endif
