# illum_add_shaders(TARGET <name> OUTPUT_DIR <dir> SOURCES <files...>)
# Compiles each GLSL file to SPIR-V in the build tree with glslangValidator.
# Each .spv depends on the files its shader includes (glslang's depfile), so
# editing an included header rebuilds exactly the shaders that use it.
function(illum_add_shaders)
  cmake_parse_arguments(ARG "" "TARGET;OUTPUT_DIR" "SOURCES" ${ARGN})
  set(outputs)
  foreach(source IN LISTS ARG_SOURCES)
    get_filename_component(name ${source} NAME)
    set(spv ${ARG_OUTPUT_DIR}/${name}.spv)
    add_custom_command(
      OUTPUT ${spv}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR}
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -g0
              --depfile ${spv}.d -o ${spv} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
      MAIN_DEPENDENCY ${source}
      DEPFILE ${spv}.d
      COMMENT "GLSL ${name} -> SPIR-V"
      VERBATIM)
    list(APPEND outputs ${spv})
  endforeach()
  add_custom_target(${ARG_TARGET} ALL DEPENDS ${outputs})
endfunction()
