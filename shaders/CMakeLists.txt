set(ILLUM_SHADER_DIR ${CMAKE_BINARY_DIR}/shaders CACHE INTERNAL "Where the SPIR-V lands")
illum_add_shaders(
  TARGET illum_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  SOURCES gbuffer.vert gbuffer.frag strokes.vert strokes.frag light_points.comp shade.comp cull.comp)
# The passes that evaluate lights, again with shadow rays (shadows.glsl),
# twice: by ray queries (a device without VK_KHR_ray_query cannot even load
# these), and through the BVH in compute (bvh.glsl), which any device runs.
illum_add_shaders(
  TARGET illum_shadow_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _shadows DEFINES ILLUM_RAY_QUERIES
  SOURCES light_points.comp shade.comp)
illum_add_shaders(
  TARGET illum_bvh_shadow_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _bvh_shadows DEFINES ILLUM_BVH_RAYS
  SOURCES light_points.comp shade.comp)
# Whitted's shading pass, by either ray path, a build of its own
# (ILLUM_WHITTED, whitted.glsl): its ray tree is most of what the driver
# compiles, and in the shadow builds behind a constant it made every
# shadowing Phong pipeline take twice as long to create.
illum_add_shaders(
  TARGET illum_whitted_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _whitted DEFINES ILLUM_RAY_QUERIES ILLUM_WHITTED
  SOURCES shade.comp)
illum_add_shaders(
  TARGET illum_bvh_whitted_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _bvh_whitted DEFINES ILLUM_BVH_RAYS ILLUM_WHITTED
  SOURCES shade.comp)
# Each ray build again for a scene where some material's alpha can let a
# shadow ray through (ILLUM_ALPHA_OCCLUDERS, shadows.glsl): the alpha test is
# inlined into every traversal, and the scenes without it need none.
illum_add_shaders(
  TARGET illum_alpha_shadow_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _shadows_alpha DEFINES ILLUM_RAY_QUERIES ILLUM_ALPHA_OCCLUDERS
  SOURCES light_points.comp shade.comp)
illum_add_shaders(
  TARGET illum_alpha_bvh_shadow_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _bvh_shadows_alpha DEFINES ILLUM_BVH_RAYS ILLUM_ALPHA_OCCLUDERS
  SOURCES light_points.comp shade.comp)
illum_add_shaders(
  TARGET illum_alpha_whitted_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _whitted_alpha DEFINES ILLUM_RAY_QUERIES ILLUM_WHITTED ILLUM_ALPHA_OCCLUDERS
  SOURCES shade.comp)
illum_add_shaders(
  TARGET illum_alpha_bvh_whitted_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _bvh_whitted_alpha DEFINES ILLUM_BVH_RAYS ILLUM_WHITTED ILLUM_ALPHA_OCCLUDERS
  SOURCES shade.comp)
# The raster pass again for the attributes G-buffer (ILLUM_WRITE_ATTRIBUTES):
# it also interpolates and writes the position and the normal.
illum_add_shaders(
  TARGET illum_attribute_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _attributes DEFINES ILLUM_WRITE_ATTRIBUTES
  SOURCES gbuffer.vert gbuffer.frag strokes.vert strokes.frag)
# And for Gouraud's colours under the attributes layout (ILLUM_WRITE_COLOURS):
# it interpolates the vertices' colours instead of the position and normal.
illum_add_shaders(
  TARGET illum_colour_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _colours DEFINES ILLUM_WRITE_COLOURS
  SOURCES gbuffer.vert gbuffer.frag strokes.vert strokes.frag)
