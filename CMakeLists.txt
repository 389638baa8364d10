cmake_minimum_required(VERSION 3.25)
project(illum VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ILLUM_BUILD_TESTS "Build the GoogleTest suite" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/third_party_cmake)
include(IllumDependencies)
include(IllumShaders)

add_subdirectory(shaders)
add_subdirectory(src)

if(ILLUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
