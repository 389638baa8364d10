// A pixel's k_a, k_d, k_s, n_s and I_e: the material's own, scaled by its
// textures and the vertex colour, or for a glTF metallic-roughness material
// derived from them (src/model/material_mapping.cpp is the same mapping in C++, and
// docs/gltf.md derives it). tests/reference_render.cpp is this file in C++.
// Needs the specialization constant ENVIRONMENT declared before inclusion.
#ifndef ILLUM_MATERIAL_GLSL
#define ILLUM_MATERIAL_GLSL

#include "textures.glsl"
#include "whole_numbers.glsl"

struct Coefficients {
    vec3 ka;
    vec3 kd;
    vec3 ks;
    float ns;
    vec3 emission;
    // Whitted's (the local methods leave them unread): k_r, k_t, the index of refraction.
    vec3 kr;
    vec3 kt;
    float ior;
};

// The material's kind (ILLUM_MATERIAL_*) and its flags (ILLUM_ALPHA_*,
// ILLUM_DOUBLE_SIDED), which its texels hold as floats (Material::kd.w and
// normalScale.w).
int materialKind(Material m) { return wholeToInt(m.kd.w); }
uint materialFlags(Material m) { return uint(wholeToInt(m.normalScale.w)); }

// A metallic-roughness material's k_r and k_t (material_mapping.cpp):
// F0 x (1 - roughness)^2, and the transmission factor x the base colour.
void metallicRoughnessRays(Material m, vec3 base, vec3 f0, float roughness, inout Coefficients c) {
    c.kr = f0 * ((1.0 - roughness) * (1.0 - roughness));
    c.kt = m.transmit.w * base;
}

Coefficients materialCoefficients(Material m) {
    Coefficients c = Coefficients(m.ka.rgb, m.kd.rgb, m.ksShininess.rgb, m.ksShininess.w, m.emission.rgb,
                                  m.reflectIor.rgb, m.transmit.rgb, m.reflectIor.w);
    if (materialKind(m) == ILLUM_MATERIAL_METALLIC_ROUGHNESS) {
        vec3 f0 = mix(vec3(ILLUM_DIELECTRIC_F0), m.baseColor.rgb, m.baseColor.w);
        metallicRoughnessRays(m, m.baseColor.rgb, f0, m.emission.w, c);
        // The host's k_a keeps F0's share (gpu_types.cpp), which an
        // environment's specular term reflects itself (material_mapping.cpp).
        if (ENVIRONMENT) c.ka = c.kd * (1.0 - f0);
    }
    return c;
}

// The texture coordinates at a pixel (xy TEXCOORD_0, zw TEXCOORD_1), and
// how they change to the next pixel right and down (the mip level's footprint).
struct PixelTexcoords {
    vec4 at;
    vec4 dx;
    vec4 dy;
};

// The texture in `slot` (ILLUM_SLOT_*) at the pixel: its TEXCOORD set, then
// its KHR_texture_transform (whose linear part also turns the footprint),
// then its sampler.
vec4 sampleSlot(Material m, int slot, PixelTexcoords uv, bool srgb) {
    bool set1 = m.texCoords[slot / 4][slot % 4] == 1u;
    vec3 at = vec3(set1 ? uv.at.zw : uv.at.xy, 1.0);
    vec2 dx = set1 ? uv.dx.zw : uv.dx.xy, dy = set1 ? uv.dy.zw : uv.dy.xy;
    vec3 row0 = m.transforms[2 * slot].xyz, row1 = m.transforms[2 * slot + 1].xyz;
    return sampleTexture(m.textures[slot / 4][slot % 4], vec2(dot(row0, at), dot(row1, at)),
                         vec2(dot(row0.xy, dx), dot(row1.xy, dx)), vec2(dot(row0.xy, dy), dot(row1.xy, dy)),
                         m.samplers[slot / 4][slot % 4], srgb);
}

bool hasTexture(Material m, int slot) { return m.textures[slot / 4][slot % 4] != ILLUM_NO_TEXTURE; }

// The normal under a normal map, for Phong shading (flat and Gouraud sum the
// lights at the face or vertex, before any pixel's map is known): the map's
// tangent-space normal, x and y times the scale, in the frame of the
// interpolated normal N and tangent (bitangent = cross(N, T) times the sign).
vec3 mappedNormal(Material m, PixelTexcoords texcoords, vec3 N, vec4 tangent) {
    if (!hasTexture(m, ILLUM_SLOT_NORMAL)) return N;
    vec3 t = sampleSlot(m, ILLUM_SLOT_NORMAL, texcoords, false).rgb * 2.0 - 1.0;
    t.xy *= m.normalScale.x;
    vec3 T = tangent.xyz - N * dot(N, tangent.xyz);
    if (dot(T, T) < 1e-12) return N;
    T = normalize(T);
    vec3 B = cross(N, T) * (tangent.w < 0.0 ? -1.0 : 1.0);
    vec3 n = T * t.x + B * t.y + N * t.z;
    return dot(n, n) > 0.0 ? normalize(n) : N;
}

float shininessForRoughness(float roughness) {
    float alpha = roughness * roughness;
    return clamp(2.0 / max(alpha * alpha, 1e-8) - 2.0, 1.0, 2048.0);
}

// What flat and Gouraud take from the textures where they evaluate the
// model, at a face's centroid or a vertex (docs/design.md, "Textures at the
// points"): the inputs that enter it nonlinearly. For a metallic-roughness
// material with a roughness texture, n_s from the roughness there, and the
// part of k_s that follows n_s, (n_s + 2) / 8, which scales the point's
// specular sum (pixelCoefficients then leaves k_s at F0). Otherwise the
// material's own n_s, and 1.
struct PointShininess {
    float ns;
    float specularScale;
};

PointShininess pointShininess(Material m, PixelTexcoords texcoords) {
    if (materialKind(m) != ILLUM_MATERIAL_METALLIC_ROUGHNESS || !hasTexture(m, ILLUM_SLOT_METALLIC_ROUGHNESS))
        return PointShininess(m.ksShininess.w, 1.0);
    float roughness = m.emission.w * sampleSlot(m, ILLUM_SLOT_METALLIC_ROUGHNESS, texcoords, false).g;
    float ns = shininessForRoughness(roughness);
    return PointShininess(ns, (ns + 2.0) / 8.0);
}

// `textureRoughness`: false for flat and Gouraud, whose sums were made at
// the face or vertex with that point's n_s (pointShininess); roughness here
// is then the factor alone, and where a texture gave the points their n_s,
// k_s is F0 alone.
Coefficients pixelCoefficients(Material m, PixelTexcoords texcoords, vec3 vertexColour, bool textureRoughness) {
    Coefficients c = materialCoefficients(m);
    vec3 surface = sampleSlot(m, ILLUM_SLOT_BASE_COLOR, texcoords, true).rgb * vertexColour;
    c.emission *= sampleSlot(m, ILLUM_SLOT_EMISSION, texcoords, true).rgb;
    int kind = materialKind(m);
    if (kind == ILLUM_MATERIAL_COEFFICIENTS) {
        c.ka *= surface;
        c.kd *= surface;
    } else if (kind == ILLUM_MATERIAL_METALLIC_ROUGHNESS) {
        vec3 metallicRoughness = sampleSlot(m, ILLUM_SLOT_METALLIC_ROUGHNESS, texcoords, false).rgb;
        float occlusion = 1.0 + m.ka.w * (sampleSlot(m, ILLUM_SLOT_OCCLUSION, texcoords, false).r - 1.0);
        float metallic = m.baseColor.w * metallicRoughness.b;
        float roughness = m.emission.w * (textureRoughness ? metallicRoughness.g : 1.0);
        vec3 base = m.baseColor.rgb * surface;
        vec3 f0 = mix(vec3(ILLUM_DIELECTRIC_F0), base, metallic);
        c.kd = base * (1.0 - metallic);
        c.ns = textureRoughness ? shininessForRoughness(roughness) : m.ksShininess.w;
        bool scaledAtPoints = !textureRoughness && hasTexture(m, ILLUM_SLOT_METALLIC_ROUGHNESS);
        c.ks = scaledAtPoints ? f0 : f0 * ((c.ns + 2.0) / 8.0);
        c.ka = (c.kd * (1.0 - f0) + (ENVIRONMENT ? vec3(0.0) : f0)) * occlusion;
        metallicRoughnessRays(m, base, f0, roughness, c);
    } else {  // unlit: the base colour, emitted
        c.emission = m.baseColor.rgb * surface;
    }
    return c;
}

// glTF's alpha at a pixel: the factor, the base colour texture's alpha and
// COLOR_0's alpha (`vertexAlpha`).
float pixelAlpha(Material m, PixelTexcoords texcoords, float vertexAlpha) {
    return m.normalScale.y * vertexAlpha * sampleSlot(m, ILLUM_SLOT_BASE_COLOR, texcoords, true).a;
}

// Whether the pixel keeps the surface, by its alpha mode (Material::normalScale.w):
// opaque always; masked where alpha >= the cutoff; blended with probability
// alpha, against `threshold`, uniform in [0, 1) (stochastic transparency).
bool alphaKeeps(Material m, float alpha, float threshold) {
    uint flags = materialFlags(m);
    if ((flags & ILLUM_ALPHA_MASK) != 0u) return alpha >= m.normalScale.z;
    if ((flags & ILLUM_ALPHA_BLEND) != 0u) return alpha > threshold;
    return true;
}

// The threshold a blended fragment's alpha must pass: uniform in [0, 1), a
// hash of the pixel and the triangle, so that neighbouring pixels and the
// layers behind one another are uncorrelated, and every frame is the same.
// tests/reference_render.cpp has the same hash.
float blendThreshold(uvec2 pixel, uint triangle) {
    uint h = pixel.x * 0x8da6b343u ^ pixel.y * 0xd8163841u ^ triangle * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return float(h >> 8) * (1.0 / 16777216.0);
}

bool doubleSided(Material m) { return (materialFlags(m) & ILLUM_DOUBLE_SIDED) != 0u; }

#endif
