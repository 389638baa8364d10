// The bindings a material reads: the materials, the texels and the texture
// levels. The compute passes have them through bindings.glsl; gbuffer.frag
// includes this alone (its alpha and side tests), and the set's layout gives
// these three to the fragment stage too (render_pipelines.cpp).
#ifndef ILLUM_MATERIAL_BINDINGS_GLSL
#define ILLUM_MATERIAL_BINDINGS_GLSL

layout(set = 0, binding = ILLUM_BINDING_MATERIALS) uniform usamplerBuffer materialTexels;
layout(std430, set = 0, binding = ILLUM_BINDING_TEXELS) readonly buffer Texels { uint texels[]; };
layout(std430, set = 0, binding = ILLUM_BINDING_TEXTURE_INFOS) readonly buffer Textures { TextureInfo textures[]; };

// Material `index` (shared_types.h, ILLUM_BINDING_MATERIALS). The compiler
// drops the fetches of the members a pass never reads.
Material materialAt(uint index) {
    int at = ILLUM_MATERIAL_TEXELS * int(index);
    Material m;
    m.ka = uintBitsToFloat(texelFetch(materialTexels, at));
    m.kd = uintBitsToFloat(texelFetch(materialTexels, at + 1));
    m.ksShininess = uintBitsToFloat(texelFetch(materialTexels, at + 2));
    m.emission = uintBitsToFloat(texelFetch(materialTexels, at + 3));
    m.baseColor = uintBitsToFloat(texelFetch(materialTexels, at + 4));
    m.normalScale = uintBitsToFloat(texelFetch(materialTexels, at + 5));
    for (int k = 0; k < 2; ++k) {
        m.textures[k] = texelFetch(materialTexels, at + 6 + k);
        m.texCoords[k] = texelFetch(materialTexels, at + 8 + k);
        m.samplers[k] = texelFetch(materialTexels, at + 10 + k);
    }
    for (int k = 0; k < 2 * ILLUM_SLOTS; ++k) m.transforms[k] = uintBitsToFloat(texelFetch(materialTexels, at + 12 + k));
    m.reflectIor = uintBitsToFloat(texelFetch(materialTexels, at + 22));
    m.transmit = uintBitsToFloat(texelFetch(materialTexels, at + 23));
    return m;
}

#endif
