#version 460
#ifdef ILLUM_RAY_QUERIES
#extension GL_EXT_ray_query : require
#endif
// The lights evaluated at a few points, for the methods that interpolate:
// flat (one invocation per triangle, at its centroid, with its face normal)
// and Gouraud (one per vertex, with the vertex normal). shade.comp reads the
// sums back. Phong does not run this pass. Under culling, each point takes
// only the lights of its cell of the world-space light grid (light_grid.h).
// A double-sided face seen from behind is lit with its normal flipped: flat
// knows per face which side the camera sees; Gouraud's vertices are shared
// by faces seen from either side, so a second dispatch
// (ILLUM_PASS_BACK_FACES) sums each double-sided vertex's lights for its
// flipped normal too, into the second half of pointLighting. Where no
// material varies per pixel (MATERIAL_INPUTS false), the point's colour is
// made here too, with the point's own material, so that the shading pass
// interpolates one value rather than reading two sums and the material.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_shuffle : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "shared_types.h"
layout(constant_id = ILLUM_CONST_SHADING) const int SHADING = ILLUM_SHADING_GOURAUD;
layout(constant_id = ILLUM_CONST_SPECULAR) const int SPECULAR = ILLUM_SPECULAR_BLINN;
// True: the lights that cast shadows are tested for visibility (shadows.glsl; the *_shadows SPIR-V only).
layout(constant_id = ILLUM_CONST_SHADOWS) const bool SHADOWS = false;
// ILLUM_LIGHTS_*: where the plain loop reads the lights (shared_types.h).
layout(constant_id = ILLUM_CONST_LIGHT_SOURCE) const int LIGHT_SOURCE = ILLUM_LIGHTS_UNIFORM;
// ILLUM_LIGHT_TYPES_*: the light types the frame has (illumination.glsl, light_loops.glsl).
layout(constant_id = ILLUM_CONST_LIGHT_TYPES) const int LIGHT_TYPES = ILLUM_LIGHT_TYPES_ALL;
layout(constant_id = ILLUM_CONST_CULLING) const bool CULLING = false;  // only the lights the world-space grid lists at the point
// As shade.comp's: whether textures or vertex colours scale the coefficients per pixel, and the debug view.
layout(constant_id = ILLUM_CONST_MATERIAL_INPUTS) const bool MATERIAL_INPUTS = true;
layout(constant_id = ILLUM_CONST_VIEW) const int VIEW = ILLUM_VIEW_SHADED;
// True: the scene has an environment, whose light replaces the constant ambient and adds a specular term (environment.glsl).
layout(constant_id = ILLUM_CONST_ENVIRONMENT) const bool ENVIRONMENT = false;
layout(local_size_x = ILLUM_POINTS_GROUP) in;

#include "bindings.glsl"
#include "material.glsl"
#include "surface.glsl"
#include "shadows.glsl"
#include "illumination.glsl"
#include "light_loops.glsl"
#include "environment.glsl"

void main() {
    readEnvironmentFrame();
    // Large meshes are dispatched as a 2-D grid of groups (maxComputeWorkGroupCount).
    uint i = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * ILLUM_POINTS_GROUP + gl_GlobalInvocationID.x;
    vec3 P, N;
    uint slot = 2u * i;
    Material m;
    // The point's texture coordinates and footprint (docs/design.md,
    // "Textures at the points"): a square of the face's width, or of the
    // vertex's fan's, sqrt(2 x area) in each texture coordinate set.
    PixelTexcoords texcoords;
    if (SHADING == ILLUM_SHADING_FLAT) {
        if (i >= frame.counts.w) return;
        Triangle t = loadTriangle(i);
        P = (t.position[0] + t.position[1] + t.position[2]) / 3.0;
        m = materialAt(triangleMaterial(t));
        N = doubleSided(m) && seenFromBehind(t) ? -faceNormal(t) : faceNormal(t);
        vec4 uv0 = vertices[t.index[0]].texcoord, uv1 = vertices[t.index[1]].texcoord, uv2 = vertices[t.index[2]].texcoord;
        vec4 e1 = uv1 - uv0, e2 = uv2 - uv0;
        float width0 = sqrt(abs(e1.x * e2.y - e1.y * e2.x)), width1 = sqrt(abs(e1.z * e2.w - e1.w * e2.z));
        texcoords = PixelTexcoords((uv0 + uv1 + uv2) / 3.0, vec4(width0, 0.0, width1, 0.0), vec4(0.0, width0, 0.0, width1));
    } else {
        if (i >= frame.counts2.x) return;
        P = vertices[i].position.xyz;
        N = vertices[i].normal.xyz;
        m = materialAt(uint(vertices[i].normal.w));
        float width = vertices[i].position.w;
        texcoords = PixelTexcoords(vertices[i].texcoord, vec4(width, 0.0, width, 0.0), vec4(0.0, width, 0.0, width));
        if ((lightPass.z & ILLUM_PASS_BACK_FACES) != 0u) {
            if (!doubleSided(m)) return;
            N = -N;
            slot = 2u * (frame.counts2.x + i);
        }
    }
    // Without textures or vertex colours (MATERIAL_INPUTS false) no material reads a roughness texture.
    PointShininess shininess = MATERIAL_INPUTS ? pointShininess(m, texcoords) : PointShininess(m.ksShininess.w, 1.0);
    float ns = shininess.ns;
    LightSums sums = lightSumsAt(P, N, viewVector(P), ns, CULLING);
    // The environment's specular sum at the point, as the lights'; its
    // irradiance is the shading pass's, which has the material's k_a.
    addEnvironmentSpecular(sums, N, viewVector(P), ns);
    if (MATERIAL_INPUTS) {
        pointLighting[slot] = vec4(sums.diffuse, 0.0);
        pointLighting[slot + 1u] = vec4(sums.specular * shininess.specularScale, 0.0);
    } else {
        pointLighting[slot] = vec4(viewedColour(materialCoefficients(m), sums, ambientLight(N)), 0.0);
    }
}
