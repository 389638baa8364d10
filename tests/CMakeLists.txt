add_executable(illum_tests
  bench_test.cpp
  cli_test.cpp
  driver_quirks_test.cpp
  explain_test.cpp
  faces_test.cpp
  fault_test.cpp
  gltf_test.cpp
  material_test.cpp
  malformed_input_test.cpp
  model_test.cpp
  reference_render.cpp
  shading_test.cpp
  shadows_test.cpp
  timing_test.cpp)
target_link_libraries(illum_tests PRIVATE illum_core GTest::gtest_main)
target_compile_options(illum_tests PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
# ../shared (the real glTF models) sits beside the checkout; tests skip without it.
get_filename_component(ILLUM_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)
target_compile_definitions(illum_tests PRIVATE
  ILLUM_SHARED_DIR="${ILLUM_SHARED_DIR}"
  ILLUM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  ILLUM_SHADER_BUILD_DIR="${ILLUM_SHADER_DIR}"
  ILLUM_EXECUTABLE="$<TARGET_FILE:illum>")
add_dependencies(illum_tests illum)

# The window demo's tests run their own Xvfb (tests/xvfb.h), so they have their own main().
add_executable(illum_demo_tests demo_test.cpp x11_window_grab.cpp)
target_link_libraries(illum_demo_tests PRIVATE illum_core GTest::gtest)
target_compile_options(illum_demo_tests PRIVATE -Wall -Wextra)
target_compile_definitions(illum_demo_tests PRIVATE ILLUM_EXECUTABLE="$<TARGET_FILE:illum>"
  ILLUM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  $<$<BOOL:${ILLUM_SANITIZE}>:ILLUM_SANITIZE>)
add_dependencies(illum_demo_tests illum)

include(GoogleTest)
gtest_discover_tests(illum_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 ENVIRONMENT "LP_NUM_THREADS=2")
gtest_discover_tests(illum_demo_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 ENVIRONMENT "LP_NUM_THREADS=2")

if(ILLUM_SANITIZE)
  add_library(illum_keep_modules_loaded SHARED keep_modules_loaded.cpp)
  target_compile_options(illum_keep_modules_loaded PRIVATE -fno-sanitize=all)
  target_link_options(illum_keep_modules_loaded PRIVATE -fno-sanitize=all)
  set_target_properties(illum_keep_modules_loaded PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
