#version 460
#ifdef ILLUM_RAY_QUERIES
#extension GL_EXT_ray_query : require
#endif
// The shading pass: one invocation per pixel. Flat and Gouraud read what
// light_points.comp left per face or per vertex: the colour itself where no
// material varies per pixel, else the two sums, which the pixel's
// coefficients scale; Phong evaluates the lights here, with the normal
// interpolated and renormalised; Whitted as Phong, then adds what its
// reflected and refracted rays bring back (whitted.glsl, in the *_whitted
// builds only: SHADING is Whitted's there and nowhere else).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_shuffle : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "shared_types.h"
layout(constant_id = ILLUM_CONST_SHADING) const int SHADING = ILLUM_SHADING_PHONG;
layout(constant_id = ILLUM_CONST_SPECULAR) const int SPECULAR = ILLUM_SPECULAR_BLINN;
// True: the lights that cast shadows are tested for visibility (shadows.glsl; the *_shadows SPIR-V only).
layout(constant_id = ILLUM_CONST_SHADOWS) const bool SHADOWS = false;
// ILLUM_LIGHTS_*: where the plain loop reads the lights (shared_types.h).
layout(constant_id = ILLUM_CONST_LIGHT_SOURCE) const int LIGHT_SOURCE = ILLUM_LIGHTS_UNIFORM;
// ILLUM_LIGHT_TYPES_*: the light types the frame has (illumination.glsl, light_loops.glsl).
layout(constant_id = ILLUM_CONST_LIGHT_TYPES) const int LIGHT_TYPES = ILLUM_LIGHT_TYPES_ALL;
// False when no material varies per pixel (no textures, no vertex colours):
// lavapipe runs both sides of a branch, so the sampling code would cost every
// pixel even where no material is textured.
layout(constant_id = ILLUM_CONST_MATERIAL_INPUTS) const bool MATERIAL_INPUTS = true;
// ILLUM_VIEW_*: the model's sum, or one part of it (debug views).
layout(constant_id = ILLUM_CONST_VIEW) const int VIEW = ILLUM_VIEW_SHADED;
// True: the scene has an environment, whose light replaces the constant ambient and adds a specular term (environment.glsl).
layout(constant_id = ILLUM_CONST_ENVIRONMENT) const bool ENVIRONMENT = false;
// ILLUM_OUTPUT_*: linear floats into outputImage, or sRGB bytes into displayImage (writePixel).
layout(constant_id = ILLUM_CONST_OUTPUT) const int OUTPUT = ILLUM_OUTPUT_LINEAR;
// True: loop over the pixel's tile's light list (cull.comp ran before); Phong only.
layout(constant_id = ILLUM_CONST_CULLING) const bool CULLING = false;
// With CULLING, true in the dispatch over the tiles whose lists overflowed
// (shared_types.h): their pixels take every light. The other dispatch leaves them.
layout(constant_id = ILLUM_CONST_OVERFLOWING_TILES) const bool OVERFLOWING_TILES = false;
// (GBUFFER, the G-buffer's layout, is surface.glsl's.)
layout(local_size_x = ILLUM_SHADE_GROUP_X, local_size_y = ILLUM_SHADE_GROUP_Y) in;

#include "bindings.glsl"
#include "material.glsl"
#include "surface.glsl"
#include "shadows.glsl"
#include "illumination.glsl"
#include "light_loops.glsl"
#include "environment.glsl"
#include "whitted.glsl"

// Phong and Whitted evaluate the lights at the pixel's own point.
const bool PER_PIXEL = SHADING == ILLUM_SHADING_PHONG || SHADING == ILLUM_SHADING_WHITTED;

// True where the raster pass interpolated Gouraud's colours into the
// position's place (gbuffer.frag's ILLUM_WRITE_COLOURS) and this pass copies
// them: set from render_settings.h's rasterInterpolatesColours, the one rule.
layout(constant_id = ILLUM_CONST_RASTER_COLOURS) const bool RASTER_COLOURS = false;

uint tileOf(uvec2 pixel) {
    uvec2 tile = pixel / ILLUM_TILE_SIZE;
    return tile.y * frame.tiles.x + tile.x;
}

// This invocation's pixel within its group's block. In the pass over the
// tiles' lists, each run of 8 invocations (a subgroup on lavapipe, a part
// of one elsewhere) takes 4x2 pixels, not a row of 8, so that the tiled
// loop's subgroup box (light_loops.glsl, addListedLights) holds nearer
// points; groups are a multiple of 4 across and of 2 down (shared_types.h).
// The other passes, the overflowing tiles' too, read no box and keep rows,
// which were 1-2 ms faster for flat and Gouraud on Mesa 25.
uvec2 pixelInGroup() {
    if (!CULLING || OVERFLOWING_TILES) return gl_LocalInvocationID.xy;
    uint i = gl_LocalInvocationIndex;
    const uint blocksAcross = ILLUM_SHADE_GROUP_X / 4u;
    uint block = i >> 3u;
    return uvec2(block % blocksAcross * 4u + (i & 3u), block / blocksAcross * 2u + (i >> 2u & 1u));
}

// This invocation's pixel in the dispatch over the overflowing tiles: the
// tile in the list's slot (y, z), its quarter (with 8x8 groups) by x.
uvec2 overflowingTilePixel() {
    uvec3 group = gl_WorkGroupID;
    uint slot = group.z * ILLUM_OVERFLOW_ROW + group.y;
    // The last row of slots may run past the list: frame.counts.xy stops those.
    if (slot >= overflowDispatch.w) return frame.counts.xy;
    uint tile = overflowingTiles[slot];
    const uint across = ILLUM_TILE_SIZE / ILLUM_SHADE_GROUP_X;
    uvec2 origin = uvec2(tile % frame.tiles.x, tile / frame.tiles.x) * ILLUM_TILE_SIZE;
    return origin + uvec2(group.x % across * ILLUM_SHADE_GROUP_X, group.x / across * ILLUM_SHADE_GROUP_Y) +
           pixelInGroup();
}

// The Khronos PBR Neutral tone map, as colour_encoding.cpp's khronosPbrNeutral.
vec3 khronosPbrNeutral(vec3 c) {
    const float f90 = 0.04, ks = 0.8 - f90, kd = 0.15;
    c = max(c, vec3(0.0));
    float x = min(c.r, min(c.g, c.b));
    c -= x <= 2.0 * f90 ? x - x * x / (4.0 * f90) : f90;
    float p = max(c.r, max(c.g, c.b));
    if (p <= ks) return c;
    float pn = 1.0 - (1.0 - ks) * (1.0 - ks) / (p + 1.0 - 2.0 * ks);
    float g = 1.0 / (kd * (p - pn) + 1.0);
    return c * (pn / p) * g + vec3(pn * (1.0 - g));
}

// The pixel's value as OUTPUT asks: for a window, clamped and sRGB-encoded
// as image_output.cpp encodes a .png, so that presenting it is a copy. The
// demo's tone applies first (frame.tone; 1 and clip for a render).
void writePixel(uvec2 pixel, vec3 value) {
    value *= frame.tone.x;
    if (frame.tone.y != 0.0) value = khronosPbrNeutral(value);
    if (OUTPUT == ILLUM_OUTPUT_LINEAR) {
        imageStore(outputImage, ivec2(pixel), vec4(value, 1.0));
        return;
    }
    vec3 c = clamp(value, 0.0, 1.0);
    vec3 encoded = mix(1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, 12.92 * c, lessThanEqual(c, vec3(0.0031308)));
    imageStore(displayImage, ivec2(pixel), vec4(OUTPUT == ILLUM_OUTPUT_SRGB_BGRA ? encoded.bgr : encoded, 1.0));
}

// The pixel's colour, but for what it reads of the environment: `look`
// says that, and main() adds it, so that the ladder is sampled in one place
// (environment.glsl, EnvironmentLookup). False where this dispatch leaves the
// pixel to another: the light sums to the next block's (Phong's blocks), or
// an overflowing tile to the dispatch over those (OVERFLOWING_TILES).
bool shadePixel(uvec2 pixel, out vec3 colour, inout EnvironmentLookup look) {
    uint id = imageLoad(visibility, ivec2(pixel)).r;
    if (id == 0u) {
        vec3 origin, direction;
        cameraRay(pixel, origin, direction);
        if (backgroundShowsEnvironment()) {
            colour = vec3(0.0);
            look = backgroundLookup(direction);
        } else {
            colour = frame.background.rgb;
        }
        return true;
    }
    if (isStroke(id)) {
        colour = strokeColour(pixel, id);
        return true;
    }
    if (RASTER_COLOURS) {
        colour = imageLoad(positions, ivec2(pixel)).rgb;
        return true;
    }
    // Phong without textures or shadows shades from the attributes alone.
    const bool withTriangle = SHADING != ILLUM_SHADING_PHONG || MATERIAL_INPUTS || SHADOWS;
    Surface s = recoverSurface(pixel, id, withTriangle);
    uint triangle = s.triangle;
    Triangle t = s.t;
    vec3 b = s.b;
    vec3 P = s.P;

    Material m = materialAt(s.material);
    vec3 N = s.N;
    if (SHADING == ILLUM_SHADING_FLAT) N = faceNormal(t);
    Coefficients c = materialCoefficients(m);
    if (MATERIAL_INPUTS) {
        vec3 centre, right, below;
        footprintBarycentrics(t, pixel, centre, right, below);
        PixelTexcoords texcoords = PixelTexcoords(vec4(0.0), vec4(0.0), vec4(0.0));
        vec4 tangent = vec4(0.0);
        vec3 colour = vec3(0.0);
        for (int k = 0; k < 3; ++k) {
            vec4 uv = vertices[t.index[k]].texcoord;
            texcoords.at += b[k] * uv;
            texcoords.dx += (right[k] - centre[k]) * uv;
            texcoords.dy += (below[k] - centre[k]) * uv;
            colour += b[k] * vertices[t.index[k]].colour.rgb;
            tangent += b[k] * vertices[t.index[k]].tangent;
        }
        c = pixelCoefficients(m, texcoords, colour, PER_PIXEL);
        if (PER_PIXEL) N = mappedNormal(m, texcoords, N, tangent);
    }
    // A face seen from behind is double-sided (the G-buffer pass culled the
    // others): it is lit with its normal flipped toward the viewer.
    bool back = doubleSided(m) && s.fromBehind;
    if (back) N = -N;
    if (SHADOWS && PER_PIXEL) shadowLift = liftToSmoothSurface(t, b, P, back ? -1.0 : 1.0);
    if (VIEW == ILLUM_VIEW_NORMALS) {
        colour = N * 0.5 + 0.5;
        return true;
    }
    if (VIEW == ILLUM_VIEW_POSITIONS) {
        vec3 extent = max(frame.boundsMax.xyz - frame.boundsMin.xyz, vec3(1e-6));
        colour = (P - frame.boundsMin.xyz) / extent;
        return true;
    }

    // The back faces' per-vertex values are in pointLighting's second half (light_points.comp).
    const uint backHalf = SHADING == ILLUM_SHADING_GOURAUD && back ? frame.counts2.x : 0u;
    if (!PER_PIXEL && !MATERIAL_INPUTS) {
        if (SHADING == ILLUM_SHADING_FLAT) {
            colour = pointLighting[2u * triangle].rgb;
        } else {
            colour = vec3(0.0);
            for (int k = 0; k < 3; ++k) colour += b[k] * pointLighting[2u * (backHalf + t.index[k])].rgb;
        }
        return true;
    }

    LightSums sums;
    if (SHADING == ILLUM_SHADING_FLAT) {
        sums.diffuse = pointLighting[2 * triangle].rgb;
        sums.specular = pointLighting[2 * triangle + 1].rgb;
    } else if (SHADING == ILLUM_SHADING_GOURAUD) {
        sums = LightSums(vec3(0.0), vec3(0.0));
        for (int k = 0; k < 3; ++k) {
            sums.diffuse += b[k] * pointLighting[2u * (backHalf + t.index[k])].rgb;
            sums.specular += b[k] * pointLighting[2u * (backHalf + t.index[k]) + 1u].rgb;
        }
    } else if (CULLING ? OVERFLOWING_TILES : LIGHT_SOURCE == ILLUM_LIGHTS_TEXELS) {
        // Every light from the texel buffer. (One call site a loop, here as in
        // lightSumsAt: each site is compiled before the constants drop it.)
        sums = texelLightSums(P, N, viewVector(P), c.ns);
    } else if (CULLING) {
        uint tile = tileOf(pixel);
        uvec4 counts = tileCounts[tile];
        if (counts.x == ILLUM_TILE_OVERFLOW) return false;  // the pixel is the other dispatch's
        sums = lightSumsInTile(P, N, viewVector(P), c.ns, tile, counts);
    } else {
        // Every light from the uniform buffer, or in blocks, one a dispatch
        // (shared_types.h): then add to the sums so far, and leave them for
        // the next pass unless this is the last.
        const bool blocks = LIGHT_SOURCE == ILLUM_LIGHTS_BLOCKS;
        sums = uniformLightSums(blocks ? lightPass.x : 0u, blocks ? lightPass.y : frame.counts.z, P, N, viewVector(P), c.ns);
        uint slot = 2u * (pixel.y * frame.counts.x + pixel.x);
        if (blocks && (lightPass.z & ILLUM_PASS_FIRST) == 0u) {
            sums.diffuse += partialSums[slot].rgb;
            sums.specular += partialSums[slot + 1u].rgb;
        }
        if (blocks && (lightPass.z & ILLUM_PASS_LAST) == 0u) {
            partialSums[slot] = vec4(sums.diffuse, 0.0);
            partialSums[slot + 1u] = vec4(sums.specular, 0.0);
            return false;
        }
    }
    // The ambient light where the method evaluates the model: Phong's at the
    // pixel, flat's at the face, Gouraud's interpolated from its vertices
    // (without an environment, I_a itself, which the weights would round).
    // (Flat and Gouraud added the environment's specular sum where they
    // summed the lights, light_points.comp.)
    vec3 ambient;
    if (ENVIRONMENT && SHADING == ILLUM_SHADING_GOURAUD) {
        ambient = vec3(0.0);
        for (int k = 0; k < 3; ++k) ambient += b[k] * ambientLight((back ? -1.0 : 1.0) * vertices[t.index[k]].normal.xyz);
    } else {
        ambient = ambientLight(N);
    }
    if (ENVIRONMENT && PER_PIXEL) {
        look = specularLookup(N, viewVector(P), c.ns);
        look.weight *= shownSpecular(c);
    }
    colour = viewedColour(c, sums, ambient);
#ifdef ILLUM_WHITTED
    // The primary ray's direction from the eye to P, under either camera.
    if (SHADING == ILLUM_SHADING_WHITTED && VIEW == ILLUM_VIEW_SHADED && frame.counts2.w > 0u)
        colour += tracedLight(P, N, geometricNormal(t), normalize(P - frame.eye.xyz), c);
#endif
    return true;
}

#ifdef ILLUM_WHITTED
// Adds this invocation's rays to the frame's counts (the benchmark reports
// them): a sum over the subgroup, and one atomic add for it.
void countRays() {
    uvec2 counts = subgroupAdd(uvec2(raysTraced, shadowRaysCast));
    if (subgroupElect()) {
        atomicAdd(rayCounts.x, counts.x);
        atomicAdd(rayCounts.y, counts.y);
    }
}
#endif

void main() {
    readEnvironmentFrame();
    readCameraFrame();
    uvec2 pixel = OVERFLOWING_TILES ? overflowingTilePixel()
                                    : gl_WorkGroupID.xy * uvec2(ILLUM_SHADE_GROUP_X, ILLUM_SHADE_GROUP_Y) + pixelInGroup();
    if (any(greaterThanEqual(pixel, frame.counts.xy))) return;
    // One store (and sRGB encoding) in one place: lavapipe runs every side of
    // a branch, so a store on each early way out cost each (docs/benchmarks.md).
    vec3 colour;
    EnvironmentLookup look = kNoEnvironmentLookup;
    if (shadePixel(pixel, colour, look)) {
        if (ENVIRONMENT) colour += lookUp(look);
        writePixel(pixel, colour);
    }
#ifdef ILLUM_WHITTED
    if (SHADING == ILLUM_SHADING_WHITTED) countRays();
#endif
}
