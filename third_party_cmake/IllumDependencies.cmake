# Finds the Debian packages illum builds on and gives each one target name.
# Every dependency is a Debian 12 package; README.md lists them and why.

find_package(Vulkan 1.3 REQUIRED)            # libvulkan-dev
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)  # glslang-tools
find_package(glm REQUIRED)                   # libglm-dev
find_package(nlohmann_json 3.10 REQUIRED)    # nlohmann-json3-dev
find_package(TinyGLTF REQUIRED)              # libtinygltf-dev (Debian builds it as a shared library)
find_package(Threads REQUIRED)

# stb (libstb-dev) ships a pkg-config file and a shared library holding
# stb_image and stb_image_write.
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
if(NOT TARGET illum::stb)
  add_library(illum::stb UNKNOWN IMPORTED)
  set_target_properties(illum::stb PROPERTIES
    IMPORTED_LOCATION "${STB_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${STB_INCLUDE_DIR}")
endif()

# tinygltf's header includes <stb_image.h> and <nlohmann/json.hpp>.
if(NOT TARGET illum::tinygltf)
  add_library(illum_tinygltf INTERFACE)
  target_link_libraries(illum_tinygltf INTERFACE TinyGLTF::TinyGLTF illum::stb nlohmann_json::nlohmann_json)
  add_library(illum::tinygltf ALIAS illum_tinygltf)
endif()

if(NOT TARGET illum::glm)
  add_library(illum_glm INTERFACE)
  if(TARGET glm::glm)
    target_link_libraries(illum_glm INTERFACE glm::glm)
  else()
    target_link_libraries(illum_glm INTERFACE glm)
  endif()
  # Vulkan clip space: depth in [0, 1].
  target_compile_definitions(illum_glm INTERFACE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
  add_library(illum::glm ALIAS illum_glm)
endif()

if(ILLUM_BUILD_TESTS)
  find_package(GTest REQUIRED)               # libgtest-dev
endif()
