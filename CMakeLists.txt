cmake_minimum_required(VERSION 3.25)
project(illum VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ILLUM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ILLUM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ILLUM_FUZZ "Build the libFuzzer targets in tests/fuzz/ (needs clang)" OFF)
# Off: link Debian's libtinygltf.so. On: compile the same package's header
# into illum, so that the sanitizers and the fuzzers' coverage see inside it.
option(ILLUM_TINYGLTF_FROM_HEADER "Compile tinygltf from its header instead of linking libtinygltf.so" OFF)

if(ILLUM_SANITIZE)
  # Any finding stops the program: a test or a fuzz run that finds one fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ILLUM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ILLUM_FUZZ needs clang (libFuzzer): configure with the 'sanitize' preset")
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/third_party_cmake)
include(IllumDependencies)
include(IllumShaders)

add_subdirectory(shaders)
add_subdirectory(src)
include(IllumPackage)

if(ILLUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ILLUM_FUZZ)
  # Coverage for the libraries the fuzz targets link (the scene loaders and
  # tinygltf), and only for those: the rest, which the test suite runs, ran
  # slower with it and gives the fuzzers nothing. The targets add libFuzzer's main.
  foreach(library illum_model illum_scene illum_tinygltf)
    get_target_property(type ${library} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  endforeach()
  add_subdirectory(tests/fuzz)
endif()
