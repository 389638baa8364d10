// Rays through the scene's BVH in compute: the compute ray path (--rays
// compute, and auto where the device has no ray queries or they were
// measured slower). The same hierarchy and the same watertight triangle
// test as src/scene/bvh.cpp, which the BVH's unit tests check against
// brute force. Needs bindings.glsl before inclusion.
//
// A ray here is (origin, direction, tMax) with t in (0, tMax) in units of
// the direction's length, as a ray query's is with tMin 0.
#ifndef ILLUM_BVH_GLSL
#define ILLUM_BVH_GLSL

// Texel buffers, not storage buffers: lavapipe fetches a texel as one
// vector, where it loads a storage buffer's components one by one (Mesa
// 22.3's traversal was the faster for it; docs/benchmarks.md, "Rays").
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
    // The permutation and shear as three rows, so that a corner c (relative
    // to the origin) becomes (dot(c, toX), dot(c, toY), dot(c, toZ)): the
    // paper's c[kx] - sx c[kz], c[ky] - sy c[kz] and sz c[kz], each with the
    // same rounding (the other products are exact zeros), without indexing
    // a vector by a lane's own axis, which lavapipe does lane by lane.
    vec3 toX, toY, toZ;
};

BvhRay bvhRay(vec3 origin, vec3 d) {
    BvhRay ray;
    ray.origin = origin;
    vec3 a = abs(d);
    // The largest axis z, and x, y after it in turn (swapped where d_z < 0, which keeps the winding).
    vec3 ez = a.x >= a.y && a.x >= a.z ? vec3(1, 0, 0) : a.y >= a.z ? vec3(0, 1, 0) : vec3(0, 0, 1);
    vec3 ex = ez.zxy, ey = ez.yzx;
    float dz = dot(d, ez);
    if (dz < 0.0) {
        vec3 swap = ex;
        ex = ey;
        ey = swap;
    }
    ray.toX = ex - (dot(d, ex) / dz) * ez;
    ray.toY = ey - (dot(d, ey) / dz) * ez;
    ray.toZ = ez / dz;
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
    float ax = dot(a, ray.toX), ay = dot(a, ray.toY);
    float bx = dot(b, ray.toX), by = dot(b, ray.toY);
    float cx = dot(c, ray.toX), cy = dot(c, ray.toY);
    // Scaled barycentrics: twice the signed areas of the edges with the
    // origin. `precise`: no product fused into a sum, so that the triangle
    // on the other side of an edge computes exactly its negation.
    precise float u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
    float det = u + v + w;
    if (det == 0.0) return false;
    t = (u * dot(a, ray.toZ) + v * dot(b, ray.toZ) + w * dot(c, ray.toZ)) / det;
    barycentrics = vec2(v, w) / det;
    return t > 0.0 && t < tMax;
}

// Whether the triangle a ray met stops it (shadows.glsl's candidateStops:
// the alpha of masked and blended materials).
bool candidateStops(uint triangle, vec2 hit);

// The traversal stacks, in workgroup memory, one per invocation: lavapipe
// keeps a local array indexed by a variable in memory lane by lane, which
// made each step of the traversal dearer. An entry is a node's (offset,
// count) in one uint (bvhEntryBits), so a pop needs no fetch: 12 KiB for 64
// invocations, inside Vulkan's least maxComputeSharedMemorySize (16 KiB).
shared uint bvhStacks[gl_WorkGroupSize.x * gl_WorkGroupSize.y * gl_WorkGroupSize.z][ILLUM_BVH_MAX_DEPTH];

uint bvhEntryBits(uvec2 node) { return (node.x << ILLUM_BVH_COUNT_BITS) | node.y; }
uvec2 bvhEntryNode(uint bits) { return uvec2(bits >> ILLUM_BVH_COUNT_BITS, bits & ((1u << ILLUM_BVH_COUNT_BITS) - 1u)); }

// Where a ray met a triangle: the triangle (its index in the index list,
// / 3), the distance along the ray, and the barycentrics of corners 1 and 2.
struct BvhHit {
    uint triangle;
    float t;
    vec2 barycentrics;
};

// The traversal both questions share: depth first, the nearer child first.
// `anyHit`: a shadow ray's question, ended by the first hit whose triangle
// stops it (candidateStops, unless `opaque`); else the nearest hit, the
// range shrinking to each hit found. Callers pass both as constants, so
// each call compiles to one of the two. Each invocation traverses alone:
// visiting the union of a subgroup's nodes together, as a packet, was
// measured only a little faster on lavapipe, and is not kept
// (docs/benchmarks.md, "Rays", says why).
//
// A node is visited with its (offset, count) as its parent's fetch found
// them: an inner node's children lie side by side, so one step fetches both
// boxes and both children's (offset, count) in four texels, and the stack
// keeps the (offset, count) of the child left for later. The inner nodes
// are walked until the ray has a leaf, then the leaf's triangles tested.
bool bvhTrace(vec3 origin, vec3 direction, float tMax, bool anyHit, bool opaque, out BvhHit hit) {
    hit = BvhHit(0u, 0.0, vec2(0.0));
    BvhRay ray = bvhRay(origin, direction);
    vec4 rootLower = texelFetch(bvhNodes, 0), rootUpper = texelFetch(bvhNodes, 1);
    if (bvhEntry(ray, rootLower.xyz, rootUpper.xyz, tMax) == kBvhInfinity) return false;
    bool found = false;
    int size = 0;
    uvec2 current = floatBitsToUint(vec2(rootLower.w, rootUpper.w));  // (offset, count)
    for (;;) {
        // Inner nodes, until this ray has a leaf to test.
        while (current.y == 0u) {
            int at = int(2u * current.x);
            vec4 lower0 = texelFetch(bvhNodes, at), upper0 = texelFetch(bvhNodes, at + 1);
            vec4 lower1 = texelFetch(bvhNodes, at + 2), upper1 = texelFetch(bvhNodes, at + 3);
            float near = bvhEntry(ray, lower0.xyz, upper0.xyz, tMax), far = bvhEntry(ray, lower1.xyz, upper1.xyz, tMax);
            uvec2 first = floatBitsToUint(vec2(lower0.w, upper0.w)), second = floatBitsToUint(vec2(lower1.w, upper1.w));
            if (far < near) {
                float d = near;
                near = far;
                far = d;
                uvec2 swap = first;
                first = second;
                second = swap;
            }
            if (near != kBvhInfinity) {
                if (far != kBvhInfinity) bvhStacks[gl_LocalInvocationIndex][size++] = bvhEntryBits(second);
                current = first;
            } else {
                if (size == 0) return found;
                current = bvhEntryNode(bvhStacks[gl_LocalInvocationIndex][--size]);
            }
        }
        for (uint i = current.x; i < current.x + current.y; ++i) {
            vec4 p0 = texelFetch(bvhTriangles, int(3u * i));
            float t;
            vec2 barycentrics;
            if (bvhTriangleHit(ray, p0.xyz, texelFetch(bvhTriangles, int(3u * i + 1u)).xyz,
                               texelFetch(bvhTriangles, int(3u * i + 2u)).xyz, tMax, t, barycentrics) &&
                (opaque || candidateStops(floatBitsToUint(p0.w), barycentrics))) {
                hit = BvhHit(floatBitsToUint(p0.w), t, barycentrics);
                if (anyHit) return true;
                found = true;
                tMax = t;
            }
        }
        if (size == 0) return found;
        current = bvhEntryNode(bvhStacks[gl_LocalInvocationIndex][--size]);
    }
}

// Whether a triangle that stops rays meets the ray (origin, direction) with
// t in (0, tMax): a shadow ray's question.
bool bvhOccluded(vec3 origin, vec3 direction, float tMax, bool opaque) {
    BvhHit hit;
    return bvhTrace(origin, direction, tMax, true, opaque, hit);
}

// The nearest triangle the ray meets with t in (0, tMax), whatever its
// material: true and `hit`, or false where it meets none (the CPU's
// closestHit, src/scene/bvh.h).
bool bvhClosestHit(vec3 origin, vec3 direction, float tMax, out BvhHit hit) {
    return bvhTrace(origin, direction, tMax, false, true, hit);
}

#endif
