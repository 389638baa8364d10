// Whitted ray tracing (SHADING == ILLUM_SHADING_WHITTED): what a pixel adds
// to Phong's local model at its surface, the light its reflected and
// refracted rays bring back, each hit lit by the same model in turn
// (shared/docs/illumination.md; docs/design.md, "Whitted ray tracing").
// src/reference/reference_rays.cpp is the same ray tree in C++ (double
// precision). Only the *_whitted SPIR-V has it (ILLUM_WHITTED, with one of
// the ray paths' defines: shadows.glsl). Needs
// bindings.glsl, material.glsl, surface.glsl, shadows.glsl,
// illumination.glsl, light_loops.glsl and environment.glsl before inclusion, and the
// constants CULLING and MATERIAL_INPUTS declared.
#ifndef ILLUM_WHITTED_GLSL
#define ILLUM_WHITTED_GLSL

#ifdef ILLUM_WHITTED

// The nearest triangle the ray (origin, unit direction) meets with t in
// (0, tMax), from either side and whatever its material: its index and the
// barycentrics of its corners 1 and 2.
bool nearestHit(vec3 origin, vec3 direction, float tMax, out uint triangle, out vec2 barycentrics) {
#ifdef ILLUM_RAY_QUERIES
    rayQueryEXT query;
    // Opaque: a masked or blended triangle is met as any other (the ray tree
    // does not model alpha); and no candidate comes back to the shader.
    rayQueryInitializeEXT(query, shadowScene, gl_RayFlagsOpaqueEXT, 0xffu, origin, 0.0, direction, tMax);
    while (rayQueryProceedEXT(query)) {
    }
    if (rayQueryGetIntersectionTypeEXT(query, true) != gl_RayQueryCommittedIntersectionTriangleEXT) return false;
    triangle = uint(rayQueryGetIntersectionPrimitiveIndexEXT(query, true));
    barycentrics = rayQueryGetIntersectionBarycentricsEXT(query, true);
    return true;
#else
    BvhHit hit;
    bool found = bvhClosestHit(origin, direction, tMax, hit);
    triangle = hit.triangle;
    barycentrics = hit.barycentrics;
    return found;
#endif
}

// The hit triangle's geometric normal, normalize(cross(p1 - p0, p2 - p0)).
vec3 geometricNormal(Triangle t) {
    return normalize(cross(t.position[1] - t.position[0], t.position[2] - t.position[0]));
}

// A secondary ray leaves the surface at P by the scene-scaled offset
// (frame.shadowRays.x, the shadow rays' own) along the geometric normal, to
// the side the ray goes.
vec3 secondaryOrigin(vec3 P, vec3 Ng, vec3 direction) {
    return P + (dot(Ng, direction) >= 0.0 ? 1.0 : -1.0) * frame.shadowRays.x * Ng;
}

// The refracted direction of a ray of unit direction d at a surface of
// normal N and index of refraction ior (relative to the outside): entering
// where d.N <= 0 (eta = 1/ior, about N), leaving where d.N > 0 (eta = ior,
// about -N). False at total internal reflection, where no ray is cast.
bool refractedDirection(vec3 d, vec3 N, float ior, out vec3 T) {
    float c = dot(d, N);
    bool entering = c <= 0.0;
    float eta = entering ? 1.0 / ior : ior;
    vec3 n = entering ? N : -N;
    float cosIncidence = entering ? -c : c;
    float k = 1.0 - eta * eta * (1.0 - cosIncidence * cosIncidence);
    T = vec3(0.0);
    if (k < 0.0) return false;
    T = normalize(eta * d + (eta * cosIncidence - sqrt(k)) * n);
    return true;
}

// A ray waiting to be traced: what it finds counts `weight` times (the
// product of the k_r and k_t above it), and its hit is at `depth`.
struct PendingRay {
    vec3 origin;
    vec3 direction;
    vec3 weight;
    uint depth;
};

// The reflected and refracted rays this invocation traced (shade.comp's countRays).
uint raysTraced = 0u;

// Depth first: a hit leaves at most one of its two rays here while the
// other goes on, so a tree of depth D never holds more than D + 1.
PendingRay pendingRays[ILLUM_MAX_DEPTH + 1];

// The reflected and refracted rays of a hit at P (normals N and Ng) that a
// ray of direction d reached with `weight`, whose own hits are at `depth`.
void castSecondaryRays(vec3 P, vec3 N, vec3 Ng, vec3 d, Coefficients c, vec3 weight, uint depth, inout int pending) {
    if (any(notEqual(c.kt, vec3(0.0)))) {
        vec3 T;
        if (refractedDirection(d, N, c.ior, T))
            pendingRays[pending++] = PendingRay(secondaryOrigin(P, Ng, T), T, weight * c.kt, depth);
    }
    if (any(notEqual(c.kr, vec3(0.0)))) {
        vec3 R = normalize(d - 2.0 * dot(d, N) * N);
        pendingRays[pending++] = PendingRay(secondaryOrigin(P, Ng, R), R, weight * c.kr, depth);
    }
}

// What the rays of the primary hit at P bring back: the sum over the ray
// tree below it of each hit's weight times its local model, with the
// environment's L(d) (or without one the background colour) for a ray that
// meets nothing. `d` the primary ray's direction, from the eye to P; `Ng`
// the hit triangle's geometric normal.
vec3 tracedLight(vec3 P, vec3 N, vec3 Ng, vec3 d, Coefficients c) {
    const uint depthLimit = frame.counts2.w;
    int pending = 0;
    castSecondaryRays(P, N, Ng, d, c, vec3(1.0), 1u, pending);
    vec3 sum = vec3(0.0);
    while (pending > 0) {
        PendingRay ray = pendingRays[--pending];
        ++raysTraced;
        uint triangle;
        vec2 hit;
        if (!nearestHit(ray.origin, ray.direction, frame.shadowRays.y, triangle, hit)) {
            sum += ray.weight * (ENVIRONMENT ? environmentRadiance(ray.direction) : frame.background.rgb);
            continue;
        }
        Triangle t = loadTriangle(triangle);
        vec3 b = vec3(1.0 - hit.x - hit.y, hit.x, hit.y);
        vec3 hitP = b.x * t.position[0] + b.y * t.position[1] + b.z * t.position[2];
        // The interpolated normal as it is: never flipped toward the ray.
        vec3 hitN = normalize(b.x * vertices[t.index[0]].normal.xyz + b.y * vertices[t.index[1]].normal.xyz +
                              b.z * vertices[t.index[2]].normal.xyz);
        Material m = materialAt(triangleMaterial(t));
        Coefficients hitC = materialCoefficients(m);
        if (MATERIAL_INPUTS) {
            // A ray has no footprint: the textures' full resolution.
            PixelTexcoords texcoords = PixelTexcoords(vec4(0.0), vec4(0.0), vec4(0.0));
            vec3 colour = vec3(0.0);
            for (int k = 0; k < 3; ++k) {
                texcoords.at += b[k] * vertices[t.index[k]].texcoord;
                colour += b[k] * vertices[t.index[k]].colour.rgb;
            }
            hitC = pixelCoefficients(m, texcoords, colour, true);
        }
        if (SHADOWS) shadowLift = liftToSmoothSurface(t, b, hitP, 1.0);
        // Every light, or under culling the lights of P's light-grid cell (as
        // flat and Gouraud take theirs: a secondary hit is in no screen tile).
        LightSums hitSums = lightSumsAt(hitP, hitN, -ray.direction, hitC.ns, CULLING);
        addEnvironmentSpecular(hitSums, hitN, -ray.direction, hitC.ns);
        sum += ray.weight * viewedColour(hitC, hitSums, ambientLight(hitN));
        if (ray.depth < depthLimit)
            castSecondaryRays(hitP, hitN, geometricNormal(t), ray.direction, hitC, ray.weight, ray.depth + 1u, pending);
    }
    return sum;
}

#endif
#endif
