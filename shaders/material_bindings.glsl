// The bindings a material reads: the materials, the texels and the texture
// levels. The compute passes have them through bindings.glsl; gbuffer.frag
// includes this alone (its alpha and side tests), and the set's layout gives
// these three to the fragment stage too (render_pipelines.cpp).
#ifndef ILLUM_MATERIAL_BINDINGS_GLSL
#define ILLUM_MATERIAL_BINDINGS_GLSL

layout(std430, set = 0, binding = ILLUM_BINDING_MATERIALS) readonly buffer Materials { Material materials[]; };
layout(std430, set = 0, binding = ILLUM_BINDING_TEXELS) readonly buffer Texels { uint texels[]; };
layout(std430, set = 0, binding = ILLUM_BINDING_TEXTURE_INFOS) readonly buffer Textures { TextureInfo textures[]; };

#endif
