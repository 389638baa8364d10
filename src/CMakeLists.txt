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

# The man page and bash's completion, made at build time by programs that
# print them from the command line's declarations (src/tools/, cli.h's
# describeCommandLine), so that neither can drift from --help. Installed
# with illum (third_party_cmake/IllumPackage.cmake).
foreach(tool man_page bash_completion)
  add_executable(illum_${tool} tools/${tool}.cpp)
  target_compile_options(illum_${tool} PRIVATE ${ILLUM_WARNINGS})
  target_link_libraries(illum_${tool} PRIVATE illum_app)
endforeach()
set(ILLUM_MAN_PAGE ${CMAKE_BINARY_DIR}/illum.1 CACHE INTERNAL "illum(1), generated")
set(ILLUM_BASH_COMPLETION ${CMAKE_BINARY_DIR}/illum.bash CACHE INTERNAL "bash's completion for illum, generated")
add_custom_command(OUTPUT ${ILLUM_MAN_PAGE}
  COMMAND illum_man_page > ${ILLUM_MAN_PAGE}
  DEPENDS illum_man_page
  COMMENT "illum(1) from the command line's declarations")
add_custom_command(OUTPUT ${ILLUM_BASH_COMPLETION}
  COMMAND illum_bash_completion > ${ILLUM_BASH_COMPLETION}
  DEPENDS illum_bash_completion
  COMMENT "bash completion from the command line's declarations")
add_custom_target(illum_help_files ALL DEPENDS ${ILLUM_MAN_PAGE} ${ILLUM_BASH_COMPLETION})
