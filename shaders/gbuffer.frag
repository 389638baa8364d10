#version 460
// The G-buffer. The visibility layout is the triangle id (+1, 0 is
// background) of the nearest surface alone: shade.comp recovers position,
// normal, texture coordinates and barycentrics from it, for all three
// shading methods. Built with ILLUM_WRITE_ATTRIBUTES, this pass also
// writes the position and the normal as the rasteriser interpolated them
// (perspective-correct, at the pixel centre), with the material and the
// facing, which Phong then shades from without the triangle
// (ILLUM_GBUFFER_*, surface.glsl). Built with ILLUM_WRITE_COLOURS, it
// writes instead, in the position's place, Gouraud's colour: the vertices'
// colours interpolated, which shade.comp copies (a build, not a constant:
// the targets differ, and a write to a missing one is a validation warning).
//
// With FACE_TESTS (gpu_types.h, faceRules) each fragment looks at its
// material first: a single-sided face seen from behind is dropped (where the
// pipeline cannot cull them all), and so is a fragment that its alpha
// (glTF's MASK, or BLEND as stochastic transparency) does not keep.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
layout(constant_id = ILLUM_CONST_FACE_TESTS) const bool FACE_TESTS = false;
layout(location = 0) flat in uint material;
layout(location = 1) in vec4 texcoord;
layout(location = 2) in float vertexAlpha;
layout(location = 0) out uint triangleId;
#if defined(ILLUM_WRITE_ATTRIBUTES) || defined(ILLUM_WRITE_COLOURS)
layout(location = 1) out vec4 positionMaterial;
#endif
#ifdef ILLUM_WRITE_ATTRIBUTES
layout(location = 3) in vec3 position;
layout(location = 4) in vec3 normal;
layout(location = 2) out vec4 normalFacing;
#endif
#ifdef ILLUM_WRITE_COLOURS
layout(location = 5) in vec3 frontColour;
layout(location = 6) in vec3 backColour;
#endif

// material.glsl's k_a reads it; this pass tests alpha and sides only, and reads no k_a.
const bool ENVIRONMENT = false;
#include "material_bindings.glsl"
#include "material.glsl"

void main() {
    if (FACE_TESTS) {
        // The footprint for the mip level, before any fragment of the quad is discarded.
        PixelTexcoords uv = PixelTexcoords(texcoord, dFdx(texcoord), dFdy(texcoord));
        Material m = materialAt(material);
        if (!gl_FrontFacing && !doubleSided(m)) discard;
        if (!alphaKeeps(m, pixelAlpha(m, uv, vertexAlpha), blendThreshold(uvec2(gl_FragCoord.xy), uint(gl_PrimitiveID))))
            discard;
    }
    triangleId = uint(gl_PrimitiveID) + 1u;
#ifdef ILLUM_WRITE_ATTRIBUTES
    positionMaterial = vec4(position, float(material));
    normalFacing = vec4(normal, gl_FrontFacing ? 1.0 : -1.0);
#endif
#ifdef ILLUM_WRITE_COLOURS
    // A face seen from behind that gets here is double-sided: the pipeline
    // or the test above drops the single-sided ones.
    positionMaterial = vec4(gl_FrontFacing ? frontColour : backColour, float(material));
#endif
}
