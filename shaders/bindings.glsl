// The one descriptor set that both compute passes use
// (src/gpu/render_pipelines.cpp writes every binding, also those a pass does not
// read).
#ifndef ILLUM_BINDINGS_GLSL
#define ILLUM_BINDINGS_GLSL

#include "material_bindings.glsl"
layout(std140, set = 0, binding = ILLUM_BINDING_FRAME) uniform FrameBlock { Frame frame; };
layout(std430, set = 0, binding = ILLUM_BINDING_VERTICES) readonly buffer Vertices { Vertex vertices[]; };
layout(std430, set = 0, binding = ILLUM_BINDING_INDICES) readonly buffer Indices { uint indices[]; };
layout(set = 0, binding = ILLUM_BINDING_LIGHTS) uniform samplerBuffer lightTexels;
// Per-vertex (Gouraud) or per-face (flat) light sums: [2i] diffuse, [2i+1] specular,
// or where no material varies per pixel [2i] the colour; Gouraud's flipped
// normals after the vertex count's (light_points.comp).
layout(std430, set = 0, binding = ILLUM_BINDING_POINT_LIGHTING) buffer PointLighting { vec4 pointLighting[]; };
layout(set = 0, binding = ILLUM_BINDING_VISIBILITY, r32ui) uniform readonly uimage2D visibility;
layout(set = 0, binding = ILLUM_BINDING_OUTPUT, rgba32f) uniform writeonly image2D outputImage;
layout(set = 0, binding = ILLUM_BINDING_DISPLAY, rgba8) uniform writeonly image2D displayImage;
layout(set = 0, binding = ILLUM_BINDING_POSITIONS, rgba32f) uniform readonly image2D positions;
layout(set = 0, binding = ILLUM_BINDING_NORMALS, rgba32f) uniform readonly image2D normals;
// Tiled culling. The light grid: per cell (x + dims.x * (y + dims.y * z)) the
// first index into gridLights and the count; lights without a range apart.
layout(std430, set = 0, binding = ILLUM_BINDING_GRID_CELLS) readonly buffer GridCells { uvec2 gridCells[]; };
layout(std430, set = 0, binding = ILLUM_BINDING_GRID_LIGHTS) readonly buffer GridLights { uint gridLights[]; };
layout(std430, set = 0, binding = ILLUM_BINDING_GLOBAL_LIGHTS) readonly buffer GlobalLights { uint globalLights[]; };
// Per tile: ILLUM_TILE_CAPACITY light indices (point lights from the front,
// the others from the back), and (count or ILLUM_TILE_OVERFLOW, covered
// pixels, point lights, unused).
layout(std430, set = 0, binding = ILLUM_BINDING_TILE_LIGHTS) buffer TileLights { uint tileLights[]; };
layout(std430, set = 0, binding = ILLUM_BINDING_TILE_COUNTS) buffer TileCounts { uvec4 tileCounts[]; };
// The overflowing tiles (shared_types.h): xyz the indirect dispatch that
// shades them, w how many; then the tiles in the order the cull pass found them.
layout(std430, set = 0, binding = ILLUM_BINDING_OVERFLOWING_TILES) buffer OverflowingTiles {
    uvec4 overflowDispatch;
    uint overflowingTiles[];
};
// A copy of binding 4's lights, seen ILLUM_UNIFORM_LIGHTS at a time: the block
// at this dispatch's dynamic offset (shared_types.h, ILLUM_PASS_*).
layout(std140, set = 0, binding = ILLUM_BINDING_UNIFORM_LIGHTS) uniform UniformLights { Light uniformLights[ILLUM_UNIFORM_LIGHTS]; };
// Per pixel (y * width + x): [2i] diffuse, [2i+1] specular sums of the passes so far.
layout(std430, set = 0, binding = ILLUM_BINDING_PARTIAL_SUMS) buffer PartialSums { vec4 partialSums[]; };
layout(push_constant) uniform LightPassBlock { uvec4 lightPass; };
// Whitted's rays, counted (shared_types.h, ILLUM_BINDING_RAY_COUNTS).
layout(std430, set = 0, binding = ILLUM_BINDING_RAY_COUNTS) buffer RayCounts { uvec4 rayCounts; };
// The environment's prefiltered ladder (shared_types.h, ILLUM_BINDING_ENVIRONMENT; environment.glsl).
layout(set = 0, binding = ILLUM_BINDING_ENVIRONMENT) uniform samplerBuffer environmentTexels;

// Light `index` of binding 4 (shared_types.h, ILLUM_BINDING_LIGHTS).
Light texelLight(uint index) {
    int at = 4 * int(index);
    return Light(texelFetch(lightTexels, at), texelFetch(lightTexels, at + 1), texelFetch(lightTexels, at + 2),
                 texelFetch(lightTexels, at + 3));
}

// Whether `light` can reach some point of the box [low, high]: a light with
// a range whose sphere misses the box is beyond its range at every point of
// it, where the model's window makes its contribution exactly 0. The cull
// pass tests a tile's box so, and the tiled loop its subgroup's points.
bool lightReachesBox(Light light, vec3 low, vec3 high) {
    float range = light.attenuationRange.w;
    bool directional = (int(light.positionType.w) & ILLUM_LIGHT_TYPE_MASK) == ILLUM_LIGHT_DIRECTIONAL;
    if (range <= 0.0 || directional) return true;
    vec3 p = light.positionType.xyz;
    vec3 gap = max(max(low - p, p - high), vec3(0.0));
    return dot(gap, gap) < range * range;
}

#endif
