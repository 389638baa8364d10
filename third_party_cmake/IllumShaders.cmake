# illum_add_shaders(TARGET <name> OUTPUT_DIR <dir> [VARIANT <suffix> DEFINE <macro>] SOURCES <files...>)
# Compiles each GLSL file to SPIR-V in the build tree with glslangValidator.
# Each .spv depends on the files its shader includes (glslang's depfile), so
# editing an included header rebuilds exactly the shaders that use it. With
# VARIANT, each shader is compiled with -D<macro> for each of DEFINES into <name><suffix>.<stage>.spv
# (shade.comp -> shade_shadows.comp.spv): a second binary from the same source.
function(illum_add_shaders)
  cmake_parse_arguments(ARG "" "TARGET;OUTPUT_DIR;VARIANT" "DEFINES;SOURCES" ${ARGN})
  set(outputs)
  foreach(source IN LISTS ARG_SOURCES)
    get_filename_component(name ${source} NAME)
    set(defines)
    if(ARG_VARIANT)
      get_filename_component(base ${source} NAME_WE)
      get_filename_component(stage ${source} LAST_EXT)
      set(name ${base}${ARG_VARIANT}${stage})
      list(TRANSFORM ARG_DEFINES PREPEND -D OUTPUT_VARIABLE defines)
    endif()
    set(spv ${ARG_OUTPUT_DIR}/${name}.spv)
    add_custom_command(
      OUTPUT ${spv}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR}
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -g0 ${defines}
              --depfile ${spv}.d -o ${spv} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
      MAIN_DEPENDENCY ${source}
      DEPFILE ${spv}.d
      COMMENT "GLSL ${name} -> SPIR-V"
      VERBATIM)
    list(APPEND outputs ${spv})
  endforeach()
  add_custom_target(${ARG_TARGET} ALL DEPENDS ${outputs})
endfunction()
