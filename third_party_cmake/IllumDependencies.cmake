# Finds the Debian packages illum builds on and gives each one target name.
# Every dependency is a Debian 12 package; README.md lists them and why.

find_package(Vulkan 1.3 REQUIRED)            # libvulkan-dev
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)  # glslang-tools
find_package(glm REQUIRED)                   # libglm-dev
find_package(nlohmann_json 3.10 REQUIRED)    # nlohmann-json3-dev
find_package(TinyGLTF REQUIRED)              # libtinygltf-dev (Debian builds it as a shared library)
find_package(CLI11 2.1 REQUIRED)             # libcli11-dev (header-only)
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
  if(ILLUM_TINYGLTF_FROM_HEADER)
    add_library(illum_tinygltf STATIC ${CMAKE_CURRENT_LIST_DIR}/tinygltf_implementation.cpp)
    target_include_directories(illum_tinygltf PUBLIC ${STB_INCLUDE_DIR})
    target_link_libraries(illum_tinygltf PUBLIC illum::stb nlohmann_json::nlohmann_json)
  else()
    add_library(illum_tinygltf INTERFACE)
    target_link_libraries(illum_tinygltf INTERFACE TinyGLTF::TinyGLTF illum::stb nlohmann_json::nlohmann_json)
  endif()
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

find_package(glfw3 3.3 REQUIRED)             # libglfw3-dev
if(NOT TARGET illum::glfw)
  add_library(illum_glfw INTERFACE)
  target_link_libraries(illum_glfw INTERFACE glfw)
  add_library(illum::glfw ALIAS illum_glfw)
endif()

# Xlib and its MIT-SHM extension (libx11-dev, libxext-dev): the demo shows
# frames through X shared memory where the swapchain would not (src/x11_shm_presenter.h).
find_package(X11 REQUIRED)
if(NOT X11_Xext_FOUND)
  message(FATAL_ERROR "libXext (libxext-dev) not found: the demo's X shared-memory frames need it")
endif()

# Dear ImGui (libimgui-dev): Debian builds the core as a static library and
# ships the platform and renderer backends only as sources, so the GLFW and
# Vulkan backends are compiled here.
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(IMGUI_LIBRARY imgui REQUIRED)
find_path(IMGUI_BACKEND_DIR imgui_impl_vulkan.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH REQUIRED)
if(NOT TARGET illum::imgui)
  add_library(illum_imgui STATIC
    ${IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp
    ${IMGUI_BACKEND_DIR}/imgui_impl_vulkan.cpp)
  target_include_directories(illum_imgui SYSTEM PUBLIC ${IMGUI_INCLUDE_DIR} PRIVATE ${IMGUI_INCLUDE_DIR}/backends)
  target_link_libraries(illum_imgui PUBLIC ${IMGUI_LIBRARY} illum::stb Vulkan::Vulkan glfw)
  add_library(illum::imgui ALIAS illum_imgui)
endif()

if(ILLUM_BUILD_TESTS)
  find_package(GTest REQUIRED)               # libgtest-dev
endif()
