# The tests' own code is optimised for debugging, with debug information,
# in an optimised build too: optimised as illum is, it was half of the
# build's time, and a test's time is illum's and the CPU reference's, which
# keep their optimisation (tests/README.md, "CI", has the times). gcc's -Og
# compiles it much sooner than -O2; clang's -Og is -O1, no quicker to
# compile than -O2 under the sanitizers, so clang builds it unoptimised.
function(illum_test_optimisation target)
  target_compile_options(${target} PRIVATE
    $<$<CONFIG:RelWithDebInfo,Release>:$<IF:$<CXX_COMPILER_ID:Clang>,-O0,-Og>>)
endfunction()

add_executable(illum_tests
  bench_test.cpp
  bvh_shader_test.cpp
  bvh_test.cpp
  cli_test.cpp
  driver_quirks_test.cpp
  environment_test.cpp
  explain_test.cpp
  faces_test.cpp
  fault_test.cpp
  gltf_test.cpp
  help_files_test.cpp
  material_test.cpp
  malformed_input_test.cpp
  model_test.cpp
  pipeline_cache_test.cpp
  point_materials_test.cpp
  reference_render.cpp
  scene_schema_test.cpp
  shading_test.cpp
  shadows_test.cpp
  strokes_test.cpp
  timing_test.cpp
  whitted_test.cpp)
target_link_libraries(illum_tests PRIVATE illum_demo GTest::gtest_main)
target_compile_options(illum_tests PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
illum_test_optimisation(illum_tests)
# The CPU reference of whole images, which the tests run for seconds: optimised as illum is.
set_source_files_properties(reference_render.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:RelWithDebInfo,Release>:-O2>")
# ../shared (the real glTF models) sits beside the checkout; tests skip without it.
get_filename_component(ILLUM_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)
target_compile_definitions(illum_tests PRIVATE
  ILLUM_SHARED_DIR="${ILLUM_SHARED_DIR}"
  ILLUM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  ILLUM_SHADER_BUILD_DIR="${ILLUM_SHADER_DIR}"
  ILLUM_EXECUTABLE="$<TARGET_FILE:illum>"
  ILLUM_MAN_PAGE="${ILLUM_MAN_PAGE}"
  ILLUM_BASH_COMPLETION="${ILLUM_BASH_COMPLETION}"
  ILLUM_TEST_SHADER_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders"
  $<$<BOOL:${ILLUM_SANITIZE}>:ILLUM_SANITIZE>)
add_dependencies(illum_tests illum illum_help_files)
# The tests' own shaders (bvh_shader_test.cpp), beside the tests, not with illum's.
illum_add_shaders(
  TARGET illum_test_shaders
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
  SOURCES shaders/trace_rays.comp)
add_dependencies(illum_tests illum_test_shaders)

# The window demo's tests run their own Xvfb (tests/xvfb.h), so they have their own main().
add_executable(illum_demo_tests demo_test.cpp x11_window_grab.cpp)
target_link_libraries(illum_demo_tests PRIVATE illum_demo GTest::gtest)
target_compile_options(illum_demo_tests PRIVATE -Wall -Wextra)
illum_test_optimisation(illum_demo_tests)
target_compile_definitions(illum_demo_tests PRIVATE ILLUM_EXECUTABLE="$<TARGET_FILE:illum>"
  ILLUM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  $<$<BOOL:${ILLUM_SANITIZE}>:ILLUM_SANITIZE>)
add_dependencies(illum_demo_tests illum)

# Two tiers (tests/README.md, "Tiers"), told apart by ctest's labels: `quick`
# (ctest --preset default) and `full` (ctest --preset full runs both). The
# full tier's tests are named here; every other test is quick. Each of the
# full tier's sweeps has a sampled twin in the quick tier.
set(ILLUM_FULL_TIER_TESTS
  Faults.EveryAllocationOfARenderCanFailCleanly
  Faults.EveryAllocationOfASplitViewRenderWithLightPassesCanFailCleanly
  Faults.ALostDeviceAtAnySubmissionEndsTheRenderWithoutAHang
  SharedModels.EveryModelLoadsAndRendersInAllThreeMethods
  Rays/ShadowsTest.SphereOverAFloorMatchesTheReferenceUnderEveryLight/*
  # Whitted: depth 0 against Phong on every scene (the quick tier: one
  # scene), and under tiled culling (each of its pipelines compiles for
  # seconds).
  Rays/WhittedTest.DepthZeroIsPhongOnEveryScene/*
  Rays/WhittedTest.AMirrorSphereMatchesTheReferenceUnderTiledCulling/*
  # bench's G-buffer layouts (18 s: it compiles every pipeline); the quick
  # tier's bench test runs a sweep of its own.
  Bench.MeasuresEachGBufferLayout
  # The textured planes in every method, term, view and layout (48 renders;
  # the quick tier: 12).
  MaterialTest.PerPixelInputsMatchTheReferenceInEveryMethodTermViewAndLayout
  # 2^20 triangles built and checked; the quick tier's BVH tests check the
  # same on smaller meshes.
  Bvh.AMillionTrianglesBuildWithinTheDepthAndHitAsABruteForceLoopDoes)
set(ILLUM_FULL_TIER_DEMO_TESTS
  Demo.EveryAllocationCanFailCleanly
  Demo.ALostDeviceAtAnySubmissionEndsItCleanly
  Demo.TwoThousandFramesWithResizesKeepMemoryFlatAndValidationQuiet
  # Each starts the demo for one more scenario; the quick tier's demo tests
  # show every method and term against the headless render, the split view,
  # what the window shows on both ways of presenting, resizes, the panel and
  # every debug view.
  Demo.ScreenshotMatchesTheHeadlessRender
  Demo.SharedMemoryAndTheSwapchainShowTheSameFrames
  Demo.AnimatedLightsMatchRenderAtTheSameTime
  Demo.ResizeGivesACorrectFrameAfterIt
  Demo.SplitViewWidensASceneCameraRatherThanCropping
  Demo.CtrlClickExplainsThePixelAsIllumExplainDoes
  Demo.ScaleShadesAFractionOfTheViewAndUpscalesIt
  Demo.DockedPanelLeavesTheViewUncovered
  Demo.CullingKeyChangesNoPixel
  Demo.TargetMsAdjustsTheScale)

include(GoogleTest)
# Registers the tests of `target` that `filter` (gtest's) selects, in tier
# `label`. ctest starts the tests of higher `cost` first: on a clean clone it
# knows no test's time yet, and a long one left for last runs alone.
function(illum_discover target filter label cost)
  gtest_discover_tests(${target} TEST_FILTER "${filter}"
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600 ENVIRONMENT "LP_NUM_THREADS=2" LABELS ${label} COST ${cost})
endfunction()
list(JOIN ILLUM_FULL_TIER_TESTS ":" full)
list(JOIN ILLUM_FULL_TIER_DEMO_TESTS ":" full_demo)
# Each compiles pipelines with rays: about 3 s apiece on Mesa 25 (the
# ray-query path skips on Mesa 22.3).
set(shadows "Rays/ShadowsTest.*:RayPaths.*")
illum_discover(illum_tests "${full}" full 20)
illum_discover(illum_tests "${shadows}-${full}" quick 50)
illum_discover(illum_tests "-${full}:${shadows}" quick 1)
illum_discover(illum_demo_tests "${full_demo}" full 20)
illum_discover(illum_demo_tests "-${full_demo}" quick 10)

if(ILLUM_SANITIZE)
  add_library(illum_keep_modules_loaded SHARED keep_modules_loaded.cpp)
  target_compile_options(illum_keep_modules_loaded PRIVATE -fno-sanitize=all)
  target_link_options(illum_keep_modules_loaded PRIVATE -fno-sanitize=all)
  set_target_properties(illum_keep_modules_loaded PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
