// Structs and constants shared by the C++ host code and the GLSL shaders.
// Every struct is laid out for std430 (storage buffers) and std140 (the frame
// uniform) alike: only vec4/mat4/uvec4 members, so both layouts agree with
// C++ and the static_asserts in src/gpu/gpu_types.h hold.
#ifndef ILLUM_SHARED_TYPES_H
#define ILLUM_SHARED_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace illum::gpu {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
#endif

// Specialization constant values (shade.comp, light_points.comp).
#define ILLUM_SHADING_FLAT 0
#define ILLUM_SHADING_GOURAUD 1
#define ILLUM_SHADING_PHONG 2
#define ILLUM_SHADING_WHITTED 3
#define ILLUM_SPECULAR_BLINN 0
#define ILLUM_SPECULAR_PHONG 1

#define ILLUM_VIEW_SHADED 0
#define ILLUM_VIEW_NORMALS 1
#define ILLUM_VIEW_POSITIONS 2
#define ILLUM_VIEW_AMBIENT 3
#define ILLUM_VIEW_DIFFUSE 4
#define ILLUM_VIEW_SPECULAR 5

// What the raster pass leaves for the compute passes (ILLUM_CONST_GBUFFER;
// docs/design.md, "Two G-buffers"): the visibility buffer's triangle id
// alone, or also the surface's attributes as the rasteriser interpolated
// them (position and material, normal and facing; for untextured Gouraud,
// its colour and the material: gbuffer.frag's ILLUM_WRITE_COLOURS).
#define ILLUM_GBUFFER_VISIBILITY 0
#define ILLUM_GBUFFER_ATTRIBUTES 1
// The visibility buffer's id where a point or a line is nearest
// (strokes.frag): one of these bits, and the vertex (Scene::points, Scene::lines;
// a segment's first) in the bits below them. A triangle's id is below both.
#define ILLUM_ID_POINT 0x80000000u
#define ILLUM_ID_LINE 0x40000000u
#define ILLUM_ID_VERTEX_MASK 0x3fffffffu

// The one descriptor set of the compute passes: each binding's number, here
// only (bindings.glsl declares them; render_pipelines.cpp makes the layout
// and the writes from the same numbers). ILLUM_BINDING_COUNT is one past the
// largest.
#define ILLUM_BINDING_FRAME 0
#define ILLUM_BINDING_VERTICES 1
#define ILLUM_BINDING_INDICES 2
// Every material, as a uniform texel buffer of RGBA32UI, ILLUM_MATERIAL_TEXELS
// texels a material (material_bindings.glsl, materialAt): lavapipe loads a
// storage buffer component by component (docs/benchmarks.md).
#define ILLUM_BINDING_MATERIALS 3
// Every light, as a uniform texel buffer of RGBA32F, four texels a light
// (bindings.glsl, texelLight): lavapipe loads a storage buffer lane by lane
// and component by component, but fetches texels as vectors.
#define ILLUM_BINDING_LIGHTS 4
#define ILLUM_BINDING_POINT_LIGHTING 5
#define ILLUM_BINDING_VISIBILITY 6
#define ILLUM_BINDING_OUTPUT 7
#define ILLUM_BINDING_TEXELS 8
#define ILLUM_BINDING_TEXTURE_INFOS 9
#define ILLUM_BINDING_GRID_CELLS 10
#define ILLUM_BINDING_GRID_LIGHTS 11
#define ILLUM_BINDING_GLOBAL_LIGHTS 12
#define ILLUM_BINDING_TILE_LIGHTS 13
#define ILLUM_BINDING_TILE_COUNTS 14
#define ILLUM_BINDING_UNIFORM_LIGHTS 15
#define ILLUM_BINDING_PARTIAL_SUMS 16
// The scene's top-level acceleration structure (shadows.glsl): in the set
// only on a device with ray queries.
#define ILLUM_BINDING_SHADOW_SCENE 17
// The attributes G-buffer (surface.glsl): xyz the position, w the material;
// xyz the interpolated vertex normal, w +1 front-facing, -1 seen from behind.
// With Gouraud's colours rasterised, xyz of the first is the colour and the second
// is not written. 1x1 and never read under the visibility layout.
#define ILLUM_BINDING_POSITIONS 18
#define ILLUM_BINDING_NORMALS 19
// The shading pass's 8-bit, sRGB-encoded image for a window (ILLUM_OUTPUT_*
// other than LINEAR); else 1x1 and never written.
#define ILLUM_BINDING_DISPLAY 20
// The tiles whose lists overflowed, and the dispatch that shades them
// (ILLUM_CONST_OVERFLOWING_TILES; bindings.glsl).
#define ILLUM_BINDING_OVERFLOWING_TILES 21
// The scene's BVH for shadow rays traversed in compute (bvh.glsl; the
// *_bvh_shadows SPIR-V), each a uniform texel buffer of RGBA32F: two texels
// a node (src/scene/bvh.h's BvhNode as it is), and three a leaf entry (its
// triangle's corners, the first's w the triangle's index as bits). Written
// on every device: until the BVH is built (or where the rays are ray
// queries), a root that no ray enters (src/gpu/bvh_buffers.h).
#define ILLUM_BINDING_BVH_NODES 22
#define ILLUM_BINDING_BVH_TRIANGLES 23
// What a Whitted frame's shading pass traced (shade.comp, countRays): x the
// reflected and refracted rays, y the shadow rays; zw unused.
#define ILLUM_BINDING_RAY_COUNTS 24
// The environment's prefiltered ladder (environment.glsl), a uniform texel
// buffer of RGBA32F: every level's texels, as Frame::environmentLevels
// places them. One texel, never read, where the scene has no environment.
#define ILLUM_BINDING_ENVIRONMENT 25
#define ILLUM_BINDING_COUNT 26

// The specialization constants' ids (shade.comp, light_points.comp, render_pipelines.cpp).
#define ILLUM_CONST_SHADING 0
#define ILLUM_CONST_SPECULAR 1
#define ILLUM_CONST_MATERIAL_INPUTS 2
#define ILLUM_CONST_VIEW 3
#define ILLUM_CONST_CULLING 4
#define ILLUM_CONST_FACE_TESTS 5  // gbuffer.frag
#define ILLUM_CONST_SHADOWS 6     // shade.comp and light_points.comp built with ILLUM_RAY_QUERIES or ILLUM_BVH_RAYS
#define ILLUM_CONST_LIGHT_SOURCE 7  // shade.comp and light_points.comp: ILLUM_LIGHTS_*
#define ILLUM_CONST_GBUFFER 8       // shade.comp and cull.comp (surface.glsl): ILLUM_GBUFFER_*
#define ILLUM_CONST_RASTER_COLOURS 9  // shade.comp: rasterInterpolatesColours (render_settings.h)
#define ILLUM_CONST_OUTPUT 10         // shade.comp: ILLUM_OUTPUT_*
#define ILLUM_CONST_LIGHT_TYPES 11    // shade.comp and light_points.comp: ILLUM_LIGHT_TYPES_*
#define ILLUM_CONST_OVERFLOWING_TILES 12  // shade.comp: the dispatch over the overflowing tiles
// (13 was OPAQUE_OCCLUDERS: the *_alpha builds are those that read alpha, shadows.glsl.)
#define ILLUM_CONST_ENVIRONMENT 14        // shade.comp and light_points.comp: the scene has an environment (environment.glsl)
#define ILLUM_CONST_STROKES 15            // shade.comp and cull.comp (surface.glsl): the scene has points or lines

// The environment's ladder of prefiltered levels (src/model/environment.h,
// kEnvironmentLevels), and the widths of all but the last (the map's own),
// whose heights are half: fixed powers of 2, so that a shader finds a
// level's texels by arithmetic (environment.glsl, levelPlace). In the
// buffer each of those levels has a slot the size of the largest, and the
// last follows them: level k starts at texel k * ILLUM_ENVIRONMENT_SLOT.
#define ILLUM_ENVIRONMENT_LEVELS 8
#define ILLUM_ENVIRONMENT_WIDTH_0 16
#define ILLUM_ENVIRONMENT_WIDTH_1 32
#define ILLUM_ENVIRONMENT_WIDTH_2 32
#define ILLUM_ENVIRONMENT_WIDTH_3 64
#define ILLUM_ENVIRONMENT_WIDTH_4 64
#define ILLUM_ENVIRONMENT_WIDTH_5 128
#define ILLUM_ENVIRONMENT_WIDTH_6 256
#define ILLUM_ENVIRONMENT_SLOT (ILLUM_ENVIRONMENT_WIDTH_6 * ILLUM_ENVIRONMENT_WIDTH_6 / 2)

// Where the shading pass writes each pixel (ILLUM_CONST_OUTPUT, RenderSettings::output):
// linear 32-bit floats (the files, the readback); or, for a window whose
// images it is copied into as it is, sRGB-encoded 8-bit channels in the
// window's order.
#define ILLUM_OUTPUT_LINEAR 0
#define ILLUM_OUTPUT_SRGB_RGBA 1
#define ILLUM_OUTPUT_SRGB_BGRA 2

#define ILLUM_LIGHT_POINT 0
#define ILLUM_LIGHT_SPOT 1
#define ILLUM_LIGHT_DIRECTIONAL 2
// Light::positionType.w, as an integer: the type in its low bits, and
// whether the light casts shadows (shadows.glsl).
#define ILLUM_LIGHT_TYPE_MASK 3
#define ILLUM_LIGHT_CASTS_SHADOWS 4
// Which types the frame's lights have (ILLUM_CONST_LIGHT_TYPES): bit
// 1 << ILLUM_LIGHT_* for each. The loops over a type no light has are
// compiled out, since lavapipe pays for a loop's body even where it runs no
// iteration; and with a single type, every light's type is known.
#define ILLUM_LIGHT_TYPES_ALL 7
// A shadow ray starts this fraction of the scene's bounding-box diagonal off
// the surface, along the normal, and ends as far short of a point or spot
// light (shadows.glsl, docs/design.md "Shadows").
#define ILLUM_SHADOW_RAY_OFFSET 1e-4
// The deepest BVH the builder makes (src/scene/bvh.h, kBvhMaxDepth), and so
// the traversal's stack (bvh.glsl).
#define ILLUM_BVH_MAX_DEPTH 48
// A traversal stack entry packs a node's (offset, count) into one uint:
// the count in the low bits (src/scene/bvh.h, kBvhMaxLeafTriangles, is below
// 1 << ILLUM_BVH_COUNT_BITS), the offset above them.
#define ILLUM_BVH_COUNT_BITS 3
// Whitted's deepest ray tree (--depth, render_settings.h's kMaxDepth), and
// so its stack of rays waiting to be traced (whitted.glsl).
#define ILLUM_MAX_DEPTH 16

#define ILLUM_NO_TEXTURE 0xffffffffu

// Material::kd.w: how k_a, k_d, k_s and n_s are given (scene.h, MaterialKind).
#define ILLUM_MATERIAL_COEFFICIENTS 0
#define ILLUM_MATERIAL_METALLIC_ROUGHNESS 1
#define ILLUM_MATERIAL_UNLIT 2
// F0 of glTF's dielectrics (material_mapping.h).
#define ILLUM_DIELECTRIC_F0 0.04
// A material's texture slots: the index of each in Material::textures.
#define ILLUM_SLOT_BASE_COLOR 0
#define ILLUM_SLOT_EMISSION 1
#define ILLUM_SLOT_METALLIC_ROUGHNESS 2
#define ILLUM_SLOT_OCCLUSION 3
#define ILLUM_SLOT_NORMAL 4
#define ILLUM_SLOTS 5
// Material::samplers, per slot: bits 0-1 the u wrap, 2-3 the v wrap
// (ILLUM_WRAP_*), bit 4 nearest when magnified, bit 5 nearest when minified
// (else bilinear), bits 6-7 between mip levels (ILLUM_MIP_*).
#define ILLUM_WRAP_REPEAT 0u
#define ILLUM_WRAP_CLAMP_TO_EDGE 1u
#define ILLUM_WRAP_MIRRORED_REPEAT 2u
#define ILLUM_SAMPLER_MAGNIFY_NEAREST 16u
#define ILLUM_SAMPLER_MINIFY_NEAREST 32u
#define ILLUM_MIP_NONE 0u
#define ILLUM_MIP_NEAREST 1u
#define ILLUM_MIP_LINEAR 2u
#define ILLUM_MIP_SHIFT 6
// The most taps that a mipmapped texture takes along its footprint's longer
// side (shaders/textures.glsl, sampleTexture).
#define ILLUM_ANISOTROPIC_TAPS 16

// Material::normalScale.w, as float: the alpha mode and the sides.
#define ILLUM_ALPHA_MASK 1u
#define ILLUM_ALPHA_BLEND 2u
#define ILLUM_DOUBLE_SIDED 4u

// Tiled light culling: square screen tiles, each with a list of at most
// ILLUM_TILE_CAPACITY light indices; a tile that would need more is marked
// ILLUM_TILE_OVERFLOW and shades with every light (slower, never wrong).
// Those tiles are shaded by a dispatch of their own, sized by the cull pass
// (an indirect dispatch: ILLUM_SHADE_GROUPS_PER_TILE groups across, the
// tiles' slots in the list over y and z, ILLUM_OVERFLOW_ROW a row): a
// fallback loop in the listed tiles' shader would cost every pixel of
// every tile a few light evaluations on lavapipe, which runs a loop's body
// once even where no invocation iterates (docs/benchmarks.md).
#define ILLUM_TILE_SIZE 16
#define ILLUM_TILE_CAPACITY 2048u
#define ILLUM_TILE_OVERFLOW 0xffffffffu
#define ILLUM_OVERFLOW_ROW 256u

// A scene of at most ILLUM_UNIFORM_LIGHTS lights (64 KiB) also has them in a
// uniform buffer, which the light loops read: with few lights its loop is
// cheaper on lavapipe than the texel buffer's (docs/design.md, "Buffers").
// Larger counts are summed ILLUM_LIGHT_CHUNK at a time from the texel buffer,
// except in Phong's plain loop, which reads them from the uniform buffer a
// block at a time.
#define ILLUM_UNIFORM_LIGHTS 1024u
// Phong's plain loop over more lights than that runs as one shading dispatch
// per block of ILLUM_UNIFORM_LIGHTS, each reading its block from the uniform
// buffer (a dynamic offset) and adding to the sums the pass before it left.
// The push constant LightPass (bindings.glsl) says which: x the first light,
// y the end, z these flags.
#define ILLUM_PASS_FIRST 2u
#define ILLUM_PASS_LAST 4u
// Where a pass's plain loop reads its lights, a specialization constant
// (ILLUM_CONST_LIGHT_SOURCE) that the renderer sets by the light count: all
// of them from one uniform block; Phong's blocks, one a dispatch; or the
// texel buffer (ILLUM_BINDING_LIGHTS). One loop in the compiled shader, not
// three beside each other: lavapipe runs every side of a branch it cannot
// prove uniform, and unused loops cost Phong much of its fixed cost
// (docs/benchmarks.md).
#define ILLUM_LIGHTS_UNIFORM 0
#define ILLUM_LIGHTS_BLOCKS 1
#define ILLUM_LIGHTS_TEXELS 2
// light_points.comp: the second Gouraud dispatch, which sums each
// double-sided vertex's lights for its flipped normal (the faces seen from
// behind), into the second half of pointLighting.
#define ILLUM_PASS_BACK_FACES 8u
#define ILLUM_LIGHT_CHUNK 1024u

// Compute workgroup sizes. The shading pass's are a multiple of 4 across and
// of 2 down (over the tiles' lists, shade.comp's pixelInGroup takes 4x2
// pixels at a time).
#define ILLUM_SHADE_GROUP_X 8
#define ILLUM_SHADE_GROUP_Y 8
#define ILLUM_SHADE_GROUPS_PER_TILE ((ILLUM_TILE_SIZE / ILLUM_SHADE_GROUP_X) * (ILLUM_TILE_SIZE / ILLUM_SHADE_GROUP_Y))
#define ILLUM_POINTS_GROUP 64

// One vertex, in world space (the loader applies the object transforms).
struct Vertex {
    vec4 position;  // xyz; w: the fan's footprint in texture coordinates (scene.h, Vertex::texcoordFootprint)
    vec4 normal;    // xyz unit normal; w: material index (as float, exact below 2^24)
    vec4 texcoord;  // xy TEXCOORD_0; zw TEXCOORD_1
    vec4 colour;    // COLOR_0 (1 without): rgb, and w the alpha
    vec4 tangent;   // xyz unit tangent; w: the bitangent's sign (normal maps)
};

struct Light {
    vec4 positionType;        // xyz position (point, spot); w: ILLUM_LIGHT_*, plus ILLUM_LIGHT_CASTS_SHADOWS, as float
    vec4 directionCosCutoff;  // xyz unit direction of travel (spot, directional); w: cos(theta_l)
    vec4 intensityExponent;   // rgb I_l; w: spot exponent a_l
    vec4 attenuationRange;    // a0, a1, a2; w: range (0: no window)
};

// k_a, k_d, k_s and n_s are the material's own, or for a metallic-roughness
// material its coefficients at its factors (material_mapping.h): the
// shaders use them as they are unless MATERIAL_INPUTS is on, and flat and
// Gouraud always take this n_s. ILLUM_SLOT_* index textures, texCoords and
// transforms.
struct Material {
    vec4 ka;                 // rgb; w: occlusion strength
    vec4 kd;                 // rgb; w: ILLUM_MATERIAL_* as float
    vec4 ksShininess;        // rgb k_s; w: n_s
    vec4 emission;           // rgb I_e; w: roughness
    vec4 baseColor;          // rgb; w: metallic
    vec4 normalScale;        // x: the normal map's scale; y: alpha; z: alpha cutoff; w: ILLUM_ALPHA_*, ILLUM_DOUBLE_SIDED bits as float
    uvec4 textures[2];       // slot k at [k / 4][k % 4]: texture index or ILLUM_NO_TEXTURE
    uvec4 texCoords[2];      // likewise: the slot's TEXCOORD set, 0 or 1
    uvec4 samplers[2];       // likewise: wrap modes and filters (ILLUM_WRAP_*, ILLUM_SAMPLER_*, ILLUM_MIP_*)
    vec4 transforms[2 * ILLUM_SLOTS];  // slot k: rows 2k and 2k+1, uv' = (dot(row, (u, v, 1)), ...)
    // Whitted's: rgb k_r (metallic-roughness: derived per pixel instead); w the index of refraction.
    vec4 reflectIor;
    // rgb k_t; w: KHR_materials_transmission's factor (metallic-roughness, where k_t = it x the base colour).
    vec4 transmit;
};
// A Material's 16-byte texels, in the order of its members (materialAt).
#define ILLUM_MATERIAL_TEXELS 24

// One mip level of a texture inside the texel buffer: RGBA8 as stored (sRGB
// or linear by the slot that reads it), rows top to bottom. A texture's
// levels are consecutive infos, level 0 first; Material::textures holds the
// index of level 0.
struct TextureInfo {
    uvec4 offsetSize;  // x: first texel, y: width, z: height, w: the texture's level count
};

struct Frame {
    mat4 viewProjection;
    vec4 eye;            // xyz camera position; w: 1 orthographic, 0 perspective
    vec4 forward;        // xyz unit view direction
    vec4 right;          // xyz: camera right, scaled to half the view width at distance 1 (ortho: in world units)
    vec4 up;             // xyz: camera up, scaled likewise
    vec4 ambient;        // rgb I_a
    vec4 background;     // rgb
    vec4 boundsMin;      // xyz: the scene's bounds (the positions debug view)
    vec4 boundsMax;
    uvec4 counts;        // x: width, y: height, z: light count, w: triangle count
    uvec4 counts2;       // x: vertex count; y, z: point and spot lights (the lights are sorted by type); w: Whitted's depth
    // Tiled culling: the world-space grid of lights with a range (cull.comp).
    vec4 gridMin;        // xyz: the grid's lower corner
    vec4 gridCell;       // xyz: one cell's size
    uvec4 gridDims;      // xyz: cells per axis; w: lights without a range (always in every tile)
    uvec4 tiles;         // x, y: tiles across and down
    // Shadow rays: x how far their origin moves off the surface, along the
    // normal; y the length of a directional light's ray (past the scene).
    vec4 shadowRays;
    // The demo's tone (RenderSettings::tone): x scales the sum (2^exposure);
    // y is 1 for the Khronos PBR Neutral map, 0 to clip.
    vec4 tone;
    // The environment (environment.glsl): rgb E's nine coefficients; x 1
    // where the background shows it, y the background's level (a whole
    // one), z the last level's width.
    vec4 irradiance[9];
    vec4 environment;
};

#ifdef __cplusplus
}  // namespace illum::gpu
#endif
#endif
