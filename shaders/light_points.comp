#version 460
// The lights evaluated at a few points, for the methods that interpolate:
// flat (one invocation per triangle, at its centroid, with its face normal)
// and Gouraud (one per vertex, with the vertex normal). shade.comp reads the
// sums back. Phong does not run this pass. Under culling, each point takes
// only the lights of its cell of the world-space light grid (light_grid.h).
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
layout(constant_id = ILLUM_CONST_SHADING) const int SHADING = ILLUM_SHADING_GOURAUD;
layout(constant_id = ILLUM_CONST_SPECULAR) const int SPECULAR = ILLUM_SPECULAR_BLINN;
layout(constant_id = ILLUM_CONST_CULLING) const bool CULLING = false;  // only the lights the world-space grid lists at the point
layout(local_size_x = ILLUM_POINTS_GROUP) in;

#include "bindings.glsl"
#include "illumination.glsl"
#include "light_loops.glsl"
#include "surface.glsl"

void main() {
    // Large meshes are dispatched as a 2-D grid of groups (maxComputeWorkGroupCount).
    uint i = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * ILLUM_POINTS_GROUP + gl_GlobalInvocationID.x;
    vec3 P, N;
    uint material;
    if (SHADING == ILLUM_SHADING_FLAT) {
        if (i >= frame.counts.w) return;
        Triangle t = loadTriangle(i);
        P = (t.position[0] + t.position[1] + t.position[2]) / 3.0;
        N = faceNormal(t);
        material = triangleMaterial(t);
    } else {
        if (i >= frame.counts2.x) return;
        P = vertices[i].position.xyz;
        N = vertices[i].normal.xyz;
        material = uint(vertices[i].normal.w);
    }
    float ns = materials[material].ksShininess.w;
    LightSums sums = CULLING ? lightSumsInCell(P, N, viewVector(P), ns) : lightSums(P, N, viewVector(P), ns);
    pointLighting[2 * i] = vec4(sums.diffuse, 0.0);
    pointLighting[2 * i + 1] = vec4(sums.specular, 0.0);
}
