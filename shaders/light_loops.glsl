// The loops over the lights, each summing addLightOfType() (illumination.glsl)
// over the lights one pass reads: all of them from the uniform buffer or the
// texel buffer (bindings.glsl, texelLight), a tile's list, or a light-grid
// cell. Needs bindings.glsl and illumination.glsl before inclusion, the
// constants LIGHT_SOURCE and LIGHT_TYPES declared, and
// GL_KHR_shader_subgroup_ballot, _shuffle and _arithmetic enabled. A loop
// over a type no light has is left out (hasLightsOfType, a constant).
#ifndef ILLUM_LIGHT_LOOPS_GLSL
#define ILLUM_LIGHT_LOOPS_GLSL

// Mesa 22.3's lavapipe runs each iteration of a loop to its end, the one
// whose exit test fails included (a break only masks the invocations off),
// so a loop that tests first, as a for loop does, runs its body once more
// than it iterates: a loop over one light ran it twice. The loops over
// lights test last: BODY with K from its value to END, STEP at a time,
// after an if for an empty range (which runs masked where the driver
// cannot branch, as the for loop's body did).
#define ILLUM_LOOP_UNTIL(K, END, STEP, BODY) \
    if ((K) < (END))                         \
        for (;;) {                           \
            BODY;                            \
            (K) += (STEP);                   \
            if ((K) >= (END)) break;         \
        }

// Mesa 22.3's lavapipe ends an invocation's loops after 65,535 iterations in
// all (it counts every loop's iterations together, without a message), so the
// loops over lights take two lights an iteration (four were slower): with the
// chunks' outer loop that leaves room for about 130,000 lights, and the
// renderer refuses more there (DriverQuirks::maxLights). Mesa 25 and other
// drivers have no such limit; two a time is as fast there as one
// (docs/benchmarks.md). The odd light last, without a loop.
#define ILLUM_LIGHT_LOOP(COUNT, LIGHT, TYPE)                                                      \
    {                                                                                             \
        uint k = 0u;                                                                              \
        uint pairsEnd = (COUNT) & ~1u;                                                            \
        ILLUM_LOOP_UNTIL(k, pairsEnd, 2u, addLightOfType(TYPE, LIGHT(k), P, N, V, ns, chunk);     \
                         addLightOfType(TYPE, LIGHT(k + 1u), P, N, V, ns, chunk))                 \
        if (k < (COUNT)) addLightOfType(TYPE, LIGHT(k), P, N, V, ns, chunk);                      \
    }

#define ILLUM_TEXEL_LIGHT(K) texelLight(start + (K))

// The lights [first, end) of one type from the texel buffer, ILLUM_LIGHT_CHUNK
// at a time, then the chunks' sums (a float sum of 65,536 small terms in one
// run would lose about 1e-3).
void addTexelLights(int type, uint first, uint end, vec3 P, vec3 N, vec3 V, float ns, inout LightSums sums) {
    if (!hasLightsOfType(type) || first >= end) return;
    for (uint start = first;;) {
        LightSums chunk = LightSums(vec3(0.0), vec3(0.0));
        uint n = min(ILLUM_LIGHT_CHUNK, end - start);
        ILLUM_LIGHT_LOOP(n, ILLUM_TEXEL_LIGHT, type)
        sums.diffuse += chunk.diffuse;
        sums.specular += chunk.specular;
        start += ILLUM_LIGHT_CHUNK;  // tested last, as ILLUM_LOOP_UNTIL does
        if (start >= end) break;
    }
}

// The renderer sorts the lights by type: frame.counts2.y point lights, then
// frame.counts2.z spot lights, then the directional ones.
uvec2 lightTypeEnds() { return uvec2(frame.counts2.y, frame.counts2.y + frame.counts2.z); }

// Every light from the texel buffer, a loop per type.
LightSums texelLightSums(vec3 P, vec3 N, vec3 V, float ns) {
    uvec2 ends = lightTypeEnds();
    LightSums sums = LightSums(vec3(0.0), vec3(0.0));
    addTexelLights(ILLUM_LIGHT_POINT, 0u, ends.x, P, N, V, ns, sums);
    addTexelLights(ILLUM_LIGHT_SPOT, ends.x, ends.y, P, N, V, ns, sums);
    addTexelLights(ILLUM_LIGHT_DIRECTIONAL, ends.y, frame.counts.z, P, N, V, ns, sums);
    return sums;
}

// The lights [first, end) from the uniform-buffer block that starts at
// light `first` (at most ILLUM_UNIFORM_LIGHTS), a loop per type.
LightSums uniformLightSums(uint first, uint end, vec3 P, vec3 N, vec3 V, float ns) {
    uvec2 ends = lightTypeEnds();
    LightSums sums = LightSums(vec3(0.0), vec3(0.0));
    uint k = first;
    if (hasLightsOfType(ILLUM_LIGHT_POINT)) {
        uint pointsEnd = min(ends.x, end);
        ILLUM_LOOP_UNTIL(k, pointsEnd, 1u, addLightOfType(ILLUM_LIGHT_POINT, uniformLights[k - first], P, N, V, ns, sums))
    }
    if (hasLightsOfType(ILLUM_LIGHT_SPOT)) {
        k = max(k, ends.x);
        uint spotsEnd = min(ends.y, end);
        ILLUM_LOOP_UNTIL(k, spotsEnd, 1u, addLightOfType(ILLUM_LIGHT_SPOT, uniformLights[k - first], P, N, V, ns, sums))
    }
    if (hasLightsOfType(ILLUM_LIGHT_DIRECTIONAL)) {
        k = max(k, ends.y);
        ILLUM_LOOP_UNTIL(k, end, 1u, addLightOfType(ILLUM_LIGHT_DIRECTIONAL, uniformLights[k - first], P, N, V, ns, sums))
    }
    return sums;
}

// One light from another invocation of the subgroup.
Light shuffledLight(Light light, uint invocation) {
    return Light(subgroupShuffle(light.positionType, invocation), subgroupShuffle(light.directionCosCutoff, invocation),
                 subgroupShuffle(light.intensityExponent, invocation),
                 subgroupShuffle(light.attenuationRange, invocation));
}

// The lights a tile's list names at entries start, start + direction, ...
// (count of them), of type `type` (or ILLUM_LIGHT_ANY), that reach the box
// [low, high] of the subgroup's points (lightReachesBox): the others are
// beyond their range at each of them. The invocations of a subgroup read
// the same list (a workgroup lies in one tile), and on lavapipe a light's
// load (the list entry, then the light's texels), lane by lane, costs as
// much as its evaluation: so each active invocation loads one light of a
// chunk, as many as they are, tests it against the box, and all take each
// light that passed in turn from the invocation that loaded it, by
// subgroupShuffle. A list holds lights that reach somewhere in the tile,
// and a subgroup's few neighbouring points are reached by fewer of them
// (docs/benchmarks.md).
void addListedLights(int type, uint start, int direction, uint count, vec3 P, vec3 N, vec3 V, float ns, vec3 low,
                     vec3 high, inout LightSums sums) {
    if (count == 0u) return;
    uvec4 sharing = subgroupBallot(true);
    uint chunkSize = subgroupBallotBitCount(sharing);
    uint rank = subgroupBallotExclusiveBitCount(sharing);
    // The chunks' loop tested last by hand, as ILLUM_LOOP_UNTIL's are.
    for (uint chunk = 0u;;) {
        uint entry = min(chunk + rank, count - 1u);
        Light mine = texelLight(tileLights[uint(int(start) + direction * int(entry))]);
        // The invocations whose lights are still to add (none past the list's end).
        uvec4 left = subgroupBallot(chunk + rank < count && lightReachesBox(mine, low, high));
        uint reaching = subgroupBallotBitCount(left);
        uint k = 0u;
        // Where the driver cannot branch, the body runs once masked off with
        // no bit left: the mask keeps the invocation a valid one.
        ILLUM_LOOP_UNTIL(k, reaching, 1u, uint invocation = subgroupBallotFindLSB(left) & (gl_SubgroupSize - 1u);
                         left[invocation / 32u] &= ~(1u << (invocation % 32u));
                         addLightOfType(type, shuffledLight(mine, invocation), P, N, V, ns, sums))
        chunk += chunkSize;
        if (chunk >= count) break;
    }
}

// The same sum over the lights tile `tile`'s list names (cull.comp), whose
// tileCounts are `counts`: the others are beyond their range here, where
// their window makes them exactly 0. Lights from the texel buffer only: the
// culled path's shader stays small (a uniform-buffer loop beside it made the
// list loop slower on lavapipe; docs/benchmarks.md). Not for an overflowing
// tile (a dispatch of its own takes every light: shared_types.h). The point
// lights with their type known, from the list's front, then the rest from
// its back. The active invocations of the subgroup call it together, in
// the same tile (addListedLights).
LightSums lightSumsInTile(vec3 P, vec3 N, vec3 V, float ns, uint tile, uvec4 counts) {
    uint base = tile * ILLUM_TILE_CAPACITY;
    LightSums sums = LightSums(vec3(0.0), vec3(0.0));
    vec3 low = subgroupMin(P), high = subgroupMax(P);
    if (hasLightsOfType(ILLUM_LIGHT_POINT))
        addListedLights(ILLUM_LIGHT_POINT, base, 1, counts.z, P, N, V, ns, low, high, sums);
    if ((LIGHT_TYPES & ~(1 << ILLUM_LIGHT_POINT)) != 0)
        addListedLights(ILLUM_LIGHT_ANY, base + ILLUM_TILE_CAPACITY - 1u, -1, counts.x - counts.z, P, N, V, ns, low,
                        high, sums);
    return sums;
}

// Where P's cell of the world-space light grid lists its lights in
// gridLights: (first, count), or (0, 0) outside the grid. A light is listed
// in every cell its range sphere's box touches, so a light within range of P
// is in P's cell; the rest are beyond their range, where the window makes
// them exactly 0.
uvec2 lightGridCell(vec3 P) {
    ivec3 dims = ivec3(frame.gridDims.xyz);
    vec3 g = (P - frame.gridMin.xyz) / frame.gridCell.xyz;  // in cells
    // Within rounding of the grid (light_grid.cpp widens cells by 1e-3 for the same reason).
    bool inGrid = all(greaterThanEqual(g, vec3(-1e-3))) && all(lessThanEqual(g, vec3(dims) + 1e-3));
    ivec3 at = clamp(ivec3(floor(g)), ivec3(0), dims - 1);
    return inGrid ? gridCells[uint(at.x + dims.x * (at.y + dims.y * at.z))] : uvec2(0u);
}

// The sum over the lights without a range and those a light-grid cell
// lists (`entry`, lightGridCell's), in one run.
#define ILLUM_GLOBAL_LIGHT(K) texelLight(globalLights[K])
#define ILLUM_CELL_LIGHT(K) texelLight(gridLights[entry.x + (K)])
LightSums cellLightSums(uvec2 entry, vec3 P, vec3 N, vec3 V, float ns) {
    LightSums chunk = LightSums(vec3(0.0), vec3(0.0));
    ILLUM_LIGHT_LOOP(frame.gridDims.w, ILLUM_GLOBAL_LIGHT, ILLUM_LIGHT_ANY)
    ILLUM_LIGHT_LOOP(entry.y, ILLUM_CELL_LIGHT, ILLUM_LIGHT_ANY)
    return chunk;
}

// The sum at one point P (a face's, a vertex's, a secondary ray's hit) over
// every light: from the uniform buffer when they fit one block, else from
// the texel buffer (LIGHT_SOURCE says which, shared_types.h). Under
// `cellCulling` (a constant), over the lights that can reach P instead: its
// light-grid cell's; a cell with more than ILLUM_LIGHT_CHUNK lights in all
// takes the chunked sum over every light, as an overflowing tile does.
// Each loop has one call site: a driver inlines every call before it drops
// the branches a constant leaves out, so each site costs compile time (and
// with shadows each holds a whole BVH traversal).
LightSums lightSumsAt(vec3 P, vec3 N, vec3 V, float ns, bool cellCulling) {
    uvec2 entry = cellCulling ? lightGridCell(P) : uvec2(0u);
    bool everyLightFromTexels =
        cellCulling ? frame.gridDims.w + entry.y > ILLUM_LIGHT_CHUNK : LIGHT_SOURCE == ILLUM_LIGHTS_TEXELS;
    if (everyLightFromTexels) return texelLightSums(P, N, V, ns);
    if (cellCulling) return cellLightSums(entry, P, N, V, ns);
    return uniformLightSums(0u, frame.counts.z, P, N, V, ns);
}

#endif
