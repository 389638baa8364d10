// The illumination model of shared/docs/illumination.md, once, in GLSL.
// src/reference_model.cpp is the same model in C++ (double precision); the
// tests compare the two.
//
// lightSums() returns the two sums the model multiplies by k_d and k_s:
//   diffuse  = sum_l f_rad f_ang I_l (N.L)
//   specular = sum_l f_rad f_ang I_l (V.R)^n_s   or   (N.H)^n_s
// so that a texture can scale k_d per pixel after Gouraud interpolation.
// Needs the specialization constant SPECULAR declared before inclusion.
#ifndef ILLUM_ILLUMINATION_GLSL
#define ILLUM_ILLUMINATION_GLSL

// pow() is undefined for x <= 0 in GLSL; the model wants 0^n = 0 (n > 0), x^0 = 1.
float powNonNegative(float x, float n) {
    if (n == 0.0) return 1.0;
    return x > 0.0 ? pow(x, n) : 0.0;
}

float radialAttenuation(Light light, float d) {
    vec4 a = light.attenuationRange;
    float f = 1.0 / (a.x + a.y * d + a.z * d * d);
    if (a.w > 0.0) {
        float ratio = d / a.w;
        float window = clamp(1.0 - ratio * ratio * ratio * ratio, 0.0, 1.0);
        f *= window * window;
    }
    return f;
}

struct LightSums {
    vec3 diffuse;
    vec3 specular;
};

// `type` is ILLUM_LIGHT_POINT, _SPOT or _DIRECTIONAL where the caller knows
// it (a loop over lights of one type: the renderer sorts them so), and the
// other branches fold away. lavapipe runs both sides of every branch, so for
// a point light this drops the spot cone's pow(): 61 to 50 ms for 256 lights
// at 320x180 (docs/benchmarks.md). ILLUM_LIGHT_ANY reads it from the light.
#define ILLUM_LIGHT_ANY (-1)
void addLightOfType(int knownType, Light light, vec3 P, vec3 N, vec3 V, float ns, inout LightSums sums) {
    int type = knownType == ILLUM_LIGHT_ANY ? int(light.positionType.w) : knownType;
    vec3 L;
    float attenuation = 1.0;
    if (type == ILLUM_LIGHT_DIRECTIONAL) {
        L = -light.directionCosCutoff.xyz;
    } else {
        vec3 toLight = light.positionType.xyz - P;
        float d = length(toLight);
        L = toLight / d;
        attenuation = radialAttenuation(light, d);
        if (type == ILLUM_LIGHT_SPOT) {
            float cosAlpha = dot(-L, light.directionCosCutoff.xyz);
            attenuation *= cosAlpha < light.directionCosCutoff.w
                               ? 0.0
                               : powNonNegative(cosAlpha, light.intensityExponent.w);
        }
    }
    float NdotL = dot(N, L);
    if (NdotL <= 0.0) return;  // no diffuse and no specular from behind
    float specular;
    if (SPECULAR == ILLUM_SPECULAR_PHONG) {
        vec3 R = 2.0 * NdotL * N - L;
        specular = powNonNegative(dot(V, R), ns);
        if (dot(V, R) <= 0.0) specular = 0.0;
    } else {
        vec3 H = normalize(L + V);
        specular = powNonNegative(max(0.0, dot(N, H)), ns);
    }
    vec3 I = attenuation * light.intensityExponent.rgb;
    sums.diffuse += I * NdotL;
    sums.specular += I * specular;
}

void addLight(Light light, vec3 P, vec3 N, vec3 V, float ns, inout LightSums sums) {
    addLightOfType(ILLUM_LIGHT_ANY, light, P, N, V, ns, sums);
}

// lavapipe 22.3 ends an invocation's loops after 65,535 iterations in all
// (it counts every loop's iterations together, without a message), so the
// loops over lights take two lights an iteration (four measured slower):
// with the chunks' outer loop that leaves room for about 130,000 lights (the
// renderer refuses more on lavapipe). Other drivers have no such limit.
#define ILLUM_LIGHT_LOOP(COUNT, LIGHT, TYPE)                                          \
    {                                                                                 \
        uint k = 0u;                                                                  \
        for (; k + 2u <= (COUNT); k += 2u) {                                          \
            addLightOfType(TYPE, LIGHT(k), P, N, V, ns, chunk);                       \
            addLightOfType(TYPE, LIGHT(k + 1u), P, N, V, ns, chunk);                  \
        }                                                                             \
        for (; k < (COUNT); ++k) addLightOfType(TYPE, LIGHT(k), P, N, V, ns, chunk);  \
    }

#define ILLUM_STORAGE_LIGHT(K) lights[start + (K)]

// The lights [first, end) of one type from the storage buffer, ILLUM_LIGHT_CHUNK
// at a time, then the chunks' sums (a float sum of 65,536 small terms in one
// run would lose about 1e-3).
void addStorageLights(int type, uint first, uint end, vec3 P, vec3 N, vec3 V, float ns, inout LightSums sums) {
    for (uint start = first; start < end; start += ILLUM_LIGHT_CHUNK) {
        LightSums chunk = LightSums(vec3(0.0), vec3(0.0));
        uint n = min(ILLUM_LIGHT_CHUNK, end - start);
        ILLUM_LIGHT_LOOP(n, ILLUM_STORAGE_LIGHT, type)
        sums.diffuse += chunk.diffuse;
        sums.specular += chunk.specular;
    }
}

// The renderer sorts the lights by type: frame.counts2.y point lights, then
// frame.counts2.z spot lights, then the directional ones.
uvec2 lightTypeEnds() { return uvec2(frame.counts2.y, frame.counts2.y + frame.counts2.z); }

// Every light from the storage buffer, a loop per type.
LightSums storageLightSums(vec3 P, vec3 N, vec3 V, float ns) {
    uvec2 ends = lightTypeEnds();
    LightSums sums = LightSums(vec3(0.0), vec3(0.0));
    addStorageLights(ILLUM_LIGHT_POINT, 0u, ends.x, P, N, V, ns, sums);
    addStorageLights(ILLUM_LIGHT_SPOT, ends.x, ends.y, P, N, V, ns, sums);
    addStorageLights(ILLUM_LIGHT_DIRECTIONAL, ends.y, frame.counts.z, P, N, V, ns, sums);
    return sums;
}

// The lights [first, end) from the uniform-buffer block that starts at
// light `first` (at most ILLUM_UNIFORM_LIGHTS), a loop per type.
LightSums uniformLightSums(uint first, uint end, vec3 P, vec3 N, vec3 V, float ns) {
    uvec2 ends = lightTypeEnds();
    LightSums sums = LightSums(vec3(0.0), vec3(0.0));
    uint k = first;
    for (; k < min(ends.x, end); ++k) addLightOfType(ILLUM_LIGHT_POINT, uniformLights[k - first], P, N, V, ns, sums);
    for (; k < min(ends.y, end); ++k) addLightOfType(ILLUM_LIGHT_SPOT, uniformLights[k - first], P, N, V, ns, sums);
    for (; k < end; ++k) addLightOfType(ILLUM_LIGHT_DIRECTIONAL, uniformLights[k - first], P, N, V, ns, sums);
    return sums;
}

// Every light: from the uniform buffer when they fit one block, else from
// the storage buffer.
LightSums lightSums(vec3 P, vec3 N, vec3 V, float ns) {
    uint count = frame.counts.z;
    if (count > ILLUM_UNIFORM_LIGHTS) return storageLightSums(P, N, V, ns);
    return uniformLightSums(0u, count, P, N, V, ns);
}

// The same sum over the lights tile `tile`'s list names (cull.comp): the
// others are beyond their range here, where their window makes them exactly 0.
// Lights from the storage buffer only: the culled path's shader stays small
// (with a uniform-buffer loop beside it, its list loop measured 1.6x slower on
// lavapipe).
LightSums lightSumsInTile(vec3 P, vec3 N, vec3 V, float ns, uint tile) {
    uvec4 counts = tileCounts[tile];
    uint base = tile * ILLUM_TILE_CAPACITY;
    LightSums sums = LightSums(vec3(0.0), vec3(0.0));
    if (counts.x != ILLUM_TILE_OVERFLOW) {
        // At most ILLUM_TILE_CAPACITY: plain loops (the two-a-time loop measured 1.5x slower here),
        // the point lights with their type known, then the rest from the list's back.
        for (uint i = 0u; i < counts.z; ++i)
            addLightOfType(ILLUM_LIGHT_POINT, lights[tileLights[base + i]], P, N, V, ns, sums);
        for (uint i = 0u; i < counts.x - counts.z; ++i)
            addLight(lights[tileLights[base + ILLUM_TILE_CAPACITY - 1u - i]], P, N, V, ns, sums);
        return sums;
    }
    return storageLightSums(P, N, V, ns);  // an overflowing tile: every light
}

// The same sum at one point P over the lights that can reach it, for the
// per-face and per-vertex passes under culling: the lights without a range,
// and those the world-space light grid lists in P's cell. A light is listed
// in every cell its range sphere's box touches, so a light within range of P
// is in P's cell; the rest are beyond their range, where the window makes
// them exactly 0. A cell with more than ILLUM_LIGHT_CHUNK lights in all takes
// the chunked sum over every light instead, as an overflowing tile does.
#define ILLUM_GLOBAL_LIGHT(K) lights[globalLights[K]]
#define ILLUM_CELL_LIGHT(K) lights[gridLights[entry.x + (K)]]
LightSums lightSumsInCell(vec3 P, vec3 N, vec3 V, float ns) {
    uint global = frame.gridDims.w;
    ivec3 dims = ivec3(frame.gridDims.xyz);
    vec3 g = (P - frame.gridMin.xyz) / frame.gridCell.xyz;  // in cells
    // Within rounding of the grid (light_grid.cpp widens cells by 1e-3 for the same reason).
    bool inGrid = all(greaterThanEqual(g, vec3(-1e-3))) && all(lessThanEqual(g, vec3(dims) + 1e-3));
    ivec3 at = clamp(ivec3(floor(g)), ivec3(0), dims - 1);
    uvec2 entry = inGrid ? gridCells[uint(at.x + dims.x * (at.y + dims.y * at.z))] : uvec2(0u);
    if (global + entry.y > ILLUM_LIGHT_CHUNK) return storageLightSums(P, N, V, ns);
    LightSums chunk = LightSums(vec3(0.0), vec3(0.0));
    ILLUM_LIGHT_LOOP(global, ILLUM_GLOBAL_LIGHT, ILLUM_LIGHT_ANY)
    ILLUM_LIGHT_LOOP(entry.y, ILLUM_CELL_LIGHT, ILLUM_LIGHT_ANY)
    return chunk;
}

// V points from the surface to the eye, under either camera.
vec3 viewVector(vec3 P) { return normalize(frame.eye.xyz - P); }

#endif
