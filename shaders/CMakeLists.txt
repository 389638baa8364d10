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
  VARIANT _shadows DEFINE ILLUM_RAY_QUERIES
  SOURCES light_points.comp shade.comp)
illum_add_shaders(
  TARGET illum_bvh_shadow_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _bvh_shadows DEFINE ILLUM_BVH_RAYS
  SOURCES light_points.comp shade.comp)
# The raster pass again for the attributes G-buffer (ILLUM_WRITE_ATTRIBUTES):
# it also interpolates and writes the position and the normal.
illum_add_shaders(
  TARGET illum_attribute_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _attributes DEFINE ILLUM_WRITE_ATTRIBUTES
  SOURCES gbuffer.vert gbuffer.frag strokes.vert strokes.frag)
# And for Gouraud's colours under the attributes layout (ILLUM_WRITE_COLOURS):
# it interpolates the vertices' colours instead of the position and normal.
illum_add_shaders(
  TARGET illum_colour_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  VARIANT _colours DEFINE ILLUM_WRITE_COLOURS
  SOURCES gbuffer.vert gbuffer.frag strokes.vert strokes.frag)
