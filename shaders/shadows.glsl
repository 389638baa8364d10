// The visibility S of a light at a surface point: a shadow ray, cast one of
// two ways with the same rules. Only the *_shadows SPIR-V has rays
// (compiled with ILLUM_RAY_QUERIES: through the scene's acceleration
// structure, VK_KHR_ray_query, which the define also enables at the top of
// the shader) and the *_bvh_shadows SPIR-V (compiled with ILLUM_BVH_RAYS:
// through the scene's BVH in compute, bvh.glsl, on any device); elsewhere
// every light is visible. Needs bindings.glsl and material.glsl before
// inclusion.
//
// The ray starts at P (lifted by shadowLift) moved off the surface along N
// by frame.shadowRays.x (the scene-scaled offset, docs/design.md "Shadows")
// and ends that far short of a point or spot light; a directional light's runs past the scene.
// Every triangle stops it, except where an alpha-masked or blended one's
// alpha lets it through.
#ifndef ILLUM_SHADOWS_GLSL
#define ILLUM_SHADOWS_GLSL

// Added to every shadow ray's origin: shade.comp sets it per pixel (liftToSmoothSurface).
vec3 shadowLift = vec3(0.0);
// The shadow rays this invocation cast (Whitted's frames count them: shade.comp's countRays).
uint shadowRaysCast = 0u;

#if defined(ILLUM_RAY_QUERIES) || defined(ILLUM_BVH_RAYS)
#ifdef ILLUM_ALPHA_OCCLUDERS
// The *_alpha builds, for a scene where some material's alpha can let a
// shadow ray through. The others take every triangle as opaque: this test,
// a texture read inlined into every traversal, was two thirds of what the
// driver compiled for a Whitted pipeline, even behind a constant.
const bool OPAQUE_OCCLUDERS = false;

// Whether the candidate triangle a ray met stops it: its material's alpha at
// the hit, at the texture's full resolution (a ray has no footprint). MASK
// stops where alpha >= the cutoff; BLEND where alpha >= 0.5 (one ray is one
// sample: it cannot be half in shadow).
bool candidateStops(uint triangle, vec2 hit) {
    vec3 b = vec3(1.0 - hit.x - hit.y, hit.x, hit.y);
    uint corner[3] = {indices[3 * triangle], indices[3 * triangle + 1], indices[3 * triangle + 2]};
    Material m = materialAt(uint(vertices[corner[0]].normal.w));
    uint flags = materialFlags(m);
    if ((flags & (ILLUM_ALPHA_MASK | ILLUM_ALPHA_BLEND)) == 0u) return true;
    PixelTexcoords uv = PixelTexcoords(vec4(0.0), vec4(0.0), vec4(0.0));
    float vertexAlpha = 0.0;
    for (int k = 0; k < 3; ++k) {
        uv.at += b[k] * vertices[corner[k]].texcoord;
        vertexAlpha += b[k] * vertices[corner[k]].colour.w;
    }
    float alpha = pixelAlpha(m, uv, vertexAlpha);
    return (flags & ILLUM_ALPHA_MASK) != 0u ? alpha >= m.normalScale.z : alpha >= 0.5;
}
#else
// No material's alpha lets a shadow ray through: every triangle met stops it.
const bool OPAQUE_OCCLUDERS = true;
bool candidateStops(uint triangle, vec2 hit) { return true; }
#endif

#ifdef ILLUM_RAY_QUERIES
layout(set = 0, binding = ILLUM_BINDING_SHADOW_SCENE) uniform accelerationStructureEXT shadowScene;

// Whether the ray (origin, unit direction L) reaches `end` unblocked.
bool rayReaches(vec3 origin, vec3 L, float end) {
    rayQueryEXT query;
    // Any hit will do: the first one ends the search. Opaque triangles
    // (the acceleration structure marks them so) never come back as candidates.
    rayQueryInitializeEXT(query, shadowScene, gl_RayFlagsTerminateOnFirstHitEXT, 0xffu, origin, 0.0, L, end);
    while (rayQueryProceedEXT(query)) {
        if (candidateStops(rayQueryGetIntersectionPrimitiveIndexEXT(query, false),
                           rayQueryGetIntersectionBarycentricsEXT(query, false)))
            rayQueryConfirmIntersectionEXT(query);
    }
    return rayQueryGetIntersectionTypeEXT(query, true) == gl_RayQueryCommittedIntersectionNoneEXT;
}
#else
#include "bvh.glsl"

bool rayReaches(vec3 origin, vec3 L, float end) { return !bvhOccluded(origin, L, end, OPAQUE_OCCLUDERS); }
#endif

// d: the distance to the light, or < 0 for a directional light.
bool lightVisible(vec3 P, vec3 N, vec3 L, float d) {
    float offset = frame.shadowRays.x;
    float end = d < 0.0 ? frame.shadowRays.y : d - offset;
    if (end <= 0.0) return true;
    ++shadowRaysCast;
    return rayReaches(P + shadowLift + N * offset, L, end);
}
#else
bool lightVisible(vec3 P, vec3 N, vec3 L, float d) { return true; }
#endif

// How far a point P (barycentrics b) on a flat triangle lies below the
// smooth surface its vertex normals describe, as a lift: P projected onto
// each vertex's tangent plane that it is under, blended by b (Hanika, "Hacking
// the shadow terminator", 2021). From the lifted point, a coarse mesh lit by
// interpolated normals does not shadow itself near its terminator.
// `side`: -1 on a double-sided face seen from behind (its normals flipped).
vec3 liftToSmoothSurface(Triangle t, vec3 b, vec3 P, float side) {
    vec3 lift = vec3(0.0);
    for (int k = 0; k < 3; ++k) {
        vec3 n = side * vertices[t.index[k]].normal.xyz;
        lift -= b[k] * min(0.0, dot(P - t.position[k], n)) * n;
    }
    return lift;
}

#endif
