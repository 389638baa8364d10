# One library a layer, each linking only the layers below it. A layer's
# headers are on the include path of that layer and of those above it, and
# of no other, so a file that includes upward does not compile:
#
#   main.cpp    the executable: parses the command and runs it   (app, demo)
#   demo        the window, swapchain, panel and frame loop     (app)
#   app         render, bench, explain, devices, the CLI, images (gpu, reference)
#   reference   the CPU reference renderer                       (scene)
#   gpu         Vulkan: context, resources, passes, renderer     (scene)
#   scene       Scene, its files, glTF, built-ins, checks        (model)
#   model       the illumination model, materials, colour        (base)
#   base        errors and name tables
#
# docs/design.md, "Layers", draws it.

# {sType} initialisers leave the rest zero on purpose.
set(ILLUM_WARNINGS -Wall -Wextra -Wno-missing-field-initializers)

function(illum_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 LAYER "" "" "SOURCES;LINKS")
  add_library(${name} STATIC ${LAYER_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${ILLUM_WARNINGS})
  target_link_libraries(${name} PUBLIC ${LAYER_LINKS})
endfunction()

add_library(illum_base INTERFACE)
target_include_directories(illum_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/base)

add_subdirectory(model)
add_subdirectory(scene)
add_subdirectory(gpu)
add_subdirectory(reference)
add_subdirectory(app)
add_subdirectory(demo)

add_executable(illum main.cpp)
target_compile_options(illum PRIVATE ${ILLUM_WARNINGS})
target_link_libraries(illum PRIVATE illum_app illum_demo)
set_target_properties(illum PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
