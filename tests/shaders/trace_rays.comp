#version 460
// The BVH's GLSL traversal (shaders/bvh.glsl) on its own, for
// tests/bvh_shader_test.cpp: for each ray, its closest hit, and whether
// anything blocks it short of its end.
#extension GL_GOOGLE_include_directive : require
#include "../../shaders/shared_types.h"
layout(local_size_x = 64) in;

// Per ray: origin and tMax (w), direction and the any-hit question's end (w).
layout(std430, set = 0, binding = 0) readonly buffer Rays { vec4 rays[]; };
// Per ray: (t or -1, the triangle as bits, the barycentrics), then (1 if blocked, else 0, 0, 0, 0).
layout(std430, set = 0, binding = 1) writeonly buffer Hits { vec4 hits[]; };
layout(push_constant) uniform Count { uint rayCount; };

bool candidateStops(uint triangle, vec2 hit) { return true; }
#include "../../shaders/bvh.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= rayCount) return;
    vec4 origin = rays[2 * i], direction = rays[2 * i + 1];
    BvhHit hit;
    bool found = bvhClosestHit(origin.xyz, direction.xyz, origin.w, hit);
    hits[2 * i] = found ? vec4(hit.t, uintBitsToFloat(hit.triangle), hit.barycentrics) : vec4(-1.0);
    hits[2 * i + 1] = vec4(bvhOccluded(origin.xyz, direction.xyz, direction.w, true) ? 1.0 : 0.0);
}
