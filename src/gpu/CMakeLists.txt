# Vulkan: the context and its device, resources and RAII handles, pipelines
# and passes, the renderer, the lights' buffers and grid, acceleration
# structures and the BVH's buffers (the two ray paths), driver quirks and
# the fault injection the tests sweep.
illum_layer(illum_gpu
  SOURCES acceleration_structure.cpp bvh_buffers.cpp device_report.cpp driver_quirks.cpp environment_buffers.cpp fault_injection.cpp gpu_barriers.cpp
          gpu_resources.cpp gpu_types.cpp light_buffers.cpp light_grid.cpp pipeline_cache.cpp render_pipelines.cpp renderer.cpp
          renderer_passes.cpp scene_buffers.cpp shader_modules.cpp vk_check.cpp vulkan_context.cpp
  LINKS illum_scene Vulkan::Vulkan)
target_compile_definitions(illum_gpu PRIVATE ILLUM_DEFAULT_SHADER_DIR="${ILLUM_SHADER_DIR}")
add_dependencies(illum_gpu illum_shaders illum_shadow_shaders illum_bvh_shadow_shaders illum_whitted_shaders illum_bvh_whitted_shaders illum_alpha_shadow_shaders illum_alpha_bvh_shadow_shaders illum_alpha_whitted_shaders illum_alpha_bvh_whitted_shaders illum_attribute_shaders illum_colour_shaders)
