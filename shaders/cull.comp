#version 460
// Tiled light culling: one workgroup per ILLUM_TILE_SIZE^2 screen tile.
//  1. every invocation recovers its pixels' surface points (as shade.comp
//     does) and the group reduces them to the tile's world-space bounding box;
//  2. the group walks the cells of the world-space light grid that the box
//     overlaps and keeps each light whose range sphere meets the box.
// A light outside the box's reach is beyond its range at every point of the
// tile, where the model's window makes its contribution exactly zero, so
// culling changes no pixel. Lights without a range are in every list.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_basic : require
#include "shared_types.h"
// 4x4 invocations, each for 4x4 pixels of the tile: lavapipe runs a group's
// invocations as fibres that switch at every barrier, so fewer is cheaper
// (16 were cheaper than 64 on both drivers, and than 8 on Mesa 25:
// docs/benchmarks.md).
layout(local_size_x = ILLUM_TILE_SIZE / 4, local_size_y = ILLUM_TILE_SIZE / 4) in;

#include "bindings.glsl"
#include "surface.glsl"

shared uint boxMin[3], boxMax[3];  // floats as order-preserving uints, for atomicMin/Max
shared uint covered;
shared uint listed, listedPoints, listedOthers;

uint orderedBits(float f) {
    uint u = floatBitsToUint(f);
    return (u & 0x80000000u) != 0u ? ~u : u | 0x80000000u;
}

float fromOrderedBits(uint u) { return uintBitsToFloat((u & 0x80000000u) != 0u ? u & 0x7fffffffu : ~u); }

// Point lights fill the tile's list from the front and the other types from
// the back, so that shade.comp loops over the point lights with their type
// known (illumination.glsl, addLightOfType). The two ends meet only in a list
// that overflows, which is not read.
void append(uint light, uint base) {
    uint slot = atomicAdd(listed, 1u);
    if (slot >= ILLUM_TILE_CAPACITY) return;
    if ((int(texelLight(light).positionType.w) & ILLUM_LIGHT_TYPE_MASK) == ILLUM_LIGHT_POINT) {
        tileLights[base + atomicAdd(listedPoints, 1u)] = light;
    } else {
        tileLights[base + ILLUM_TILE_CAPACITY - 1u - atomicAdd(listedOthers, 1u)] = light;
    }
}

void main() {
    readCameraFrame();
    const uint threads = ILLUM_TILE_SIZE * ILLUM_TILE_SIZE / 16;
    uint local = gl_LocalInvocationIndex;
    uint tile = gl_WorkGroupID.y * frame.tiles.x + gl_WorkGroupID.x;
    if (local < 3u) {
        boxMin[local] = 0xffffffffu;
        boxMax[local] = 0u;
    }
    if (local == 0u) {
        covered = 0u;
        listed = 0u;
        listedPoints = 0u;
        listedOthers = 0u;
    }
    barrier();

    // Each subgroup reduces its points first: a few shared atomics instead of one per pixel.
    const float infinity = uintBitsToFloat(0x7f800000u);
    vec3 low = vec3(infinity), high = vec3(-infinity);
    uint mine = 0u;
    for (uint q = 0u; q < 16u; ++q) {
        uvec2 pixel = gl_WorkGroupID.xy * ILLUM_TILE_SIZE + gl_LocalInvocationID.xy * 4u + uvec2(q & 3u, q >> 2u);
        if (any(greaterThanEqual(pixel, frame.counts.xy))) continue;
        uint id = imageLoad(visibility, ivec2(pixel)).r;
        if (id == 0u || isStroke(id)) continue;  // no surface to light
        vec3 P = recoverSurface(pixel, id, false).P;  // the point shade.comp shades
        low = min(low, P);
        high = max(high, P);
        ++mine;
    }
    low = subgroupMin(low);
    high = subgroupMax(high);
    uint points = subgroupAdd(mine);
    if (subgroupElect() && points > 0u) {
        for (int k = 0; k < 3; ++k) {
            atomicMin(boxMin[k], orderedBits(low[k]));
            atomicMax(boxMax[k], orderedBits(high[k]));
        }
        atomicAdd(covered, points);
    }
    barrier();
    if (covered == 0u) {  // background only: no lights (the same for the whole group)
        if (local == 0u) tileCounts[tile] = uvec4(0u);
        return;
    }
    vec3 lo = vec3(fromOrderedBits(boxMin[0]), fromOrderedBits(boxMin[1]), fromOrderedBits(boxMin[2]));
    vec3 hi = vec3(fromOrderedBits(boxMax[0]), fromOrderedBits(boxMax[1]), fromOrderedBits(boxMax[2]));
    uint base = tile * ILLUM_TILE_CAPACITY;

    for (uint i = local; i < frame.gridDims.w; i += threads) append(globalLights[i], base);

    ivec3 dims = ivec3(frame.gridDims.xyz);
    vec3 cell = frame.gridCell.xyz, origin = frame.gridMin.xyz;
    ivec3 c0 = clamp(ivec3(floor((lo - origin) / cell)), ivec3(0), dims - 1);
    ivec3 c1 = clamp(ivec3(floor((hi - origin) / cell)), ivec3(0), dims - 1);
    // Many cells (a tile that sees far): a cell per invocation. Few cells: the
    // invocations share each cell's lights. The same choice for the whole group.
    ivec3 span = c1 - c0 + 1;
    uint cells = uint(span.x * span.y * span.z);
    bool cellPerInvocation = cells >= threads / 4u;
    for (uint c = cellPerInvocation ? local : 0u; c < cells; c += cellPerInvocation ? threads : 1u) {
        ivec3 at = c0 + ivec3(int(c) % span.x, (int(c) / span.x) % span.y, int(c) / (span.x * span.y));
        uvec2 entry = gridCells[uint(at.x + dims.x * (at.y + dims.y * at.z))];
        for (uint k = cellPerInvocation ? 0u : local; k < entry.y; k += cellPerInvocation ? 1u : threads) {
            uint index = gridLights[entry.x + k];
            Light light = texelLight(index);
            vec3 p = light.positionType.xyz;
            float r = light.attenuationRange.w;
            // A light sits in every cell its sphere's box overlaps: count it
            // only in the first cell it shares with the tile's box.
            ivec3 first = max(clamp(ivec3(floor((p - r - origin) / cell)), ivec3(0), dims - 1), c0);
            if (first != at) continue;
            if (lightReachesBox(light, lo, hi)) append(index, base);
        }
    }
    barrier();
    if (local != 0u) return;
    bool overflows = listed > ILLUM_TILE_CAPACITY;
    tileCounts[tile] = uvec4(overflows ? ILLUM_TILE_OVERFLOW : listed, covered, listedPoints, 0u);
    if (overflows) {
        // Into the list the overflow dispatch shades, which grows to hold the slot.
        uint slot = atomicAdd(overflowDispatch.w, 1u);
        overflowingTiles[slot] = tile;
        atomicMax(overflowDispatch.y, min(slot + 1u, ILLUM_OVERFLOW_ROW));
        atomicMax(overflowDispatch.z, slot / ILLUM_OVERFLOW_ROW + 1u);
    }
}
