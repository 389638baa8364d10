# illum_scene: turning files and names into a Scene (no Vulkan), for the
# renderer and for the fuzz targets (tests/fuzz/).
add_library(illum_scene STATIC
  builtin_meshes.cpp
  builtin_scenes.cpp
  gltf_loader.cpp
  input_file.cpp
  json_depth.cpp
  material_mapping.cpp
  model.cpp
  scene_builder.cpp
  scene_checks.cpp
  scene_loader.cpp)
target_include_directories(illum_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(illum_scene PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
target_link_libraries(illum_scene PUBLIC illum::glm illum::tinygltf illum::stb nlohmann_json::nlohmann_json)

# illum_core: everything but main(), so the tests link the same code.
add_library(illum_core STATIC
  acceleration_structure.cpp
  bench.cpp
  camera.cpp
  cli.cpp
  cli_support.cpp
  commands.cpp
  demo.cpp
  demo_ui.cpp
  driver_quirks.cpp
  explain.cpp
  explain_row.cpp
  explain_text.cpp
  fault_injection.cpp
  gpu_barriers.cpp
  gpu_resources.cpp
  gpu_types.cpp
  image_output.cpp
  light_animation.cpp
  light_buffers.cpp
  light_grid.cpp
  mipmaps.cpp
  orbit_camera.cpp
  reference_model.cpp
  reference_pixel.cpp
  reference_textures.cpp
  render_pipelines.cpp
  renderer.cpp
  renderer_passes.cpp
  shader_modules.cpp
  swapchain.cpp
  vk_check.cpp
  vulkan_context.cpp
  window.cpp
  x11_shm_presenter.cpp)
target_include_directories(illum_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(illum_core PRIVATE ILLUM_DEFAULT_SHADER_DIR="${ILLUM_SHADER_DIR}")
# {sType} initialisers leave the rest zero on purpose.
target_compile_options(illum_core PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
target_link_libraries(illum_core PUBLIC illum_scene Vulkan::Vulkan illum::glfw illum::imgui CLI11::CLI11 X11::X11 X11::Xext)
add_dependencies(illum_core illum_shaders illum_shadow_shaders illum_attribute_shaders illum_colour_shaders)

add_executable(illum main.cpp)
target_link_libraries(illum PRIVATE illum_core)
set_target_properties(illum PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
