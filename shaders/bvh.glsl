// Rays through the scene's BVH in compute, where the device has no ray
// queries (or --rays compute chose this path): the same hierarchy and the
// same watertight triangle test as src/scene/bvh.cpp, which the BVH's unit
// tests check against brute force. Needs bindings.glsl before inclusion.
//
// A ray here is (origin, direction, tMax) with t in (0, tMax) in units of
// the direction's length, as a ray query's is with tMin 0.
#ifndef ILLUM_BVH_GLSL
#define ILLUM_BVH_GLSL

// Texel buffers, not storage buffers: lavapipe fetches a texel as one
// vector, where it loads a storage buffer's components one by one.
layout(set = 0, binding = ILLUM_BINDING_BVH_NODES) uniform samplerBuffer bvhNodes;
layout(set = 0, binding = ILLUM_BINDING_BVH_TRIANGLES) uniform samplerBuffer bvhTriangles;

const float kBvhInfinity = 1.0 / 0.0;
// A box's far distance is scaled up by this much (three roundings of the
// slab test; Ize, "Robust BVH ray traversal", 2013), so that a ray that
// touches a triangle also enters the boxes around it.
const float kBvhFarScale = 1.0 + 2.0 * (3.0 * 5.9604645e-8) / (1.0 - 3.0 * 5.9604645e-8);

// The ray set up for the watertight test (Woop, Benthin and Wald, 2013):
// its axes permuted so that z is its largest component, and the shear that
// takes it to +z.
struct BvhRay {
    vec3 origin;
    vec3 inverseDirection;
    int kx, ky, kz;
    vec3 shear;  // sx, sy, sz
};

BvhRay bvhRay(vec3 origin, vec3 d) {
    BvhRay ray;
    ray.origin = origin;
    vec3 a = abs(d);
    ray.kz = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
    ray.kx = ray.kz == 2 ? 0 : ray.kz + 1;
    ray.ky = ray.kx == 2 ? 0 : ray.kx + 1;
    if (d[ray.kz] < 0.0) {  // keeps the triangles' winding
        int swap = ray.kx;
        ray.kx = ray.ky;
        ray.ky = swap;
    }
    ray.shear = vec3(d[ray.kx], d[ray.ky], 1.0) / d[ray.kz];
    // A zero component's slab is then crossed at +-1e30 times the distance, never at 0 x infinity.
    vec3 safe = mix(sign(d) * 1e-30, d, greaterThan(a, vec3(1e-30)));
    safe = mix(vec3(1e-30), safe, notEqual(safe, vec3(0.0)));
    ray.inverseDirection = 1.0 / safe;
    return ray;
}

// The distance at which the ray enters the box [lower, upper] within
// (0, tMax), or infinity where it misses it.
float bvhEntry(BvhRay ray, vec3 lower, vec3 upper, float tMax) {
    vec3 t0 = (lower - ray.origin) * ray.inverseDirection;
    vec3 t1 = (upper - ray.origin) * ray.inverseDirection;
    vec3 nearest = min(t0, t1), farthest = max(t0, t1);
    float near = max(max(0.0, nearest.x), max(nearest.y, nearest.z));
    float far = min(min(tMax, farthest.x), min(farthest.y, farthest.z)) * kBvhFarScale;
    return near <= far ? near : kBvhInfinity;
}

// The watertight test of the triangle (p0, p1, p2), either side facing: true
// with t in (0, tMax) and the barycentrics of corners 1 and 2. Unlike the
// CPU's, a corner's edge function that is exactly 0 in float is not decided
// again in double: the test stays watertight (0 counts as inside on either
// side), it only settles a ray exactly on an edge for both triangles.
bool bvhTriangleHit(BvhRay ray, vec3 p0, vec3 p1, vec3 p2, float tMax, out float t, out vec2 barycentrics) {
    vec3 a = p0 - ray.origin, b = p1 - ray.origin, c = p2 - ray.origin;
    float ax = a[ray.kx] - ray.shear.x * a[ray.kz], ay = a[ray.ky] - ray.shear.y * a[ray.kz];
    float bx = b[ray.kx] - ray.shear.x * b[ray.kz], by = b[ray.ky] - ray.shear.y * b[ray.kz];
    float cx = c[ray.kx] - ray.shear.x * c[ray.kz], cy = c[ray.ky] - ray.shear.y * c[ray.kz];
    // Scaled barycentrics: twice the signed areas of the edges with the origin.
    float u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
    float det = u + v + w;
    if (det == 0.0) return false;
    float z = u * a[ray.kz] + v * b[ray.kz] + w * c[ray.kz];
    t = ray.shear.z * z / det;
    barycentrics = vec2(v, w) / det;
    return t > 0.0 && t < tMax;
}

// Whether the triangle a ray met stops it (shadows.glsl's candidateStops:
// the alpha of masked and blended materials).
bool candidateStops(uint triangle, vec2 hit);

// Whether a triangle that stops rays meets the ray (origin, direction) with t
// in (0, tMax): depth first, the nearer child first, ended by the first
// such hit (a shadow ray's question).
bool bvhOccluded(vec3 origin, vec3 direction, float tMax, bool opaque) {
    BvhRay ray = bvhRay(origin, direction);
    if (bvhEntry(ray, texelFetch(bvhNodes, 0).xyz, texelFetch(bvhNodes, 1).xyz, tMax) == kBvhInfinity) return false;
    uint stack[ILLUM_BVH_MAX_DEPTH];
    int size = 0;
    uint current = 0u;
    for (;;) {
        vec4 lower = texelFetch(bvhNodes, int(2u * current)), upper = texelFetch(bvhNodes, int(2u * current + 1u));
        uint offset = floatBitsToUint(lower.w), count = floatBitsToUint(upper.w);
        if (count > 0u) {
            for (uint i = offset; i < offset + count; ++i) {
                vec4 p0 = texelFetch(bvhTriangles, int(3u * i));
                float t;
                vec2 barycentrics;
                if (bvhTriangleHit(ray, p0.xyz, texelFetch(bvhTriangles, int(3u * i + 1u)).xyz,
                                   texelFetch(bvhTriangles, int(3u * i + 2u)).xyz, tMax, t, barycentrics) &&
                    (opaque || candidateStops(floatBitsToUint(p0.w), barycentrics)))
                    return true;
            }
        } else {
            uint first = offset, second = offset + 1u;
            float near = bvhEntry(ray, texelFetch(bvhNodes, int(2u * first)).xyz,
                                  texelFetch(bvhNodes, int(2u * first + 1u)).xyz, tMax);
            float far = bvhEntry(ray, texelFetch(bvhNodes, int(2u * second)).xyz,
                                 texelFetch(bvhNodes, int(2u * second + 1u)).xyz, tMax);
            if (far < near) {
                float d = near;
                near = far;
                far = d;
                first = second;
                second = offset;
            }
            if (near != kBvhInfinity) {
                if (far != kBvhInfinity) stack[size++] = second;
                current = first;
                continue;
            }
        }
        if (size == 0) return false;
        current = stack[--size];
    }
}

#endif
