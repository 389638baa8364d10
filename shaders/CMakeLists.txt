set(ILLUM_SHADER_DIR ${CMAKE_BINARY_DIR}/shaders CACHE INTERNAL "Where the SPIR-V lands")
illum_add_shaders(
  TARGET illum_shaders
  OUTPUT_DIR ${ILLUM_SHADER_DIR}
  SOURCES gbuffer.vert gbuffer.frag light_points.comp shade.comp cull.comp)
