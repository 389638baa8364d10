# The commands: the command line, render, bench, explain, devices and
# --version, and the images they write. The demo's options are declared
# here (demo_command.h); demo/ runs it.
illum_layer(illum_app
  SOURCES bench.cpp cli.cpp cli_support.cpp commands.cpp explain.cpp explain_row.cpp explain_text.cpp
          image_output.cpp version.cpp
  LINKS illum_gpu illum_reference CLI11::CLI11)

# illum_version.h: the version and the commit, remade at every build
# (third_party_cmake/IllumVersion.cmake), into the build tree only.
set(ILLUM_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(illum_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${ILLUM_GENERATED_DIR}/illum_version.h -P ${CMAKE_SOURCE_DIR}/third_party_cmake/IllumVersion.cmake
  BYPRODUCTS ${ILLUM_GENERATED_DIR}/illum_version.h
  COMMENT "illum's version and commit"
  VERBATIM)
add_dependencies(illum_app illum_version)
target_include_directories(illum_app PRIVATE ${ILLUM_GENERATED_DIR})
