# illum_core: everything but main(), so the tests link the same code.
add_library(illum_core STATIC
  builtin_meshes.cpp
  bench.cpp
  builtin_scenes.cpp
  camera.cpp
  cli.cpp
  commands.cpp
  demo.cpp
  demo_ui.cpp
  gltf_loader.cpp
  gpu_barriers.cpp
  gpu_resources.cpp
  gpu_types.cpp
  image_output.cpp
  light_animation.cpp
  light_grid.cpp
  model.cpp
  orbit_camera.cpp
  reference_model.cpp
  renderer.cpp
  scene_builder.cpp
  scene_loader.cpp
  shader_modules.cpp
  swapchain.cpp
  vk_check.cpp
  vulkan_context.cpp
  window.cpp)
target_include_directories(illum_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(illum_core PRIVATE ILLUM_DEFAULT_SHADER_DIR="${ILLUM_SHADER_DIR}")
# {sType} initialisers leave the rest zero on purpose.
target_compile_options(illum_core PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
target_link_libraries(illum_core PUBLIC Vulkan::Vulkan illum::glm illum::tinygltf illum::stb nlohmann_json::nlohmann_json
                                         illum::glfw illum::imgui)
add_dependencies(illum_core illum_shaders)

add_executable(illum main.cpp)
target_link_libraries(illum PRIVATE illum_core)
set_target_properties(illum PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
