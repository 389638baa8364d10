#!/usr/bin/env bash
# Sets illum up on Debian 12 from nothing: installs the Debian packages that
# are missing, builds with the default CMake preset, and renders the built-in
# default scene to illum.png. Run as root (or with sudo available).
set -euo pipefail
cd "$(dirname "$0")/.."

# What each package is for: README.md, "Dependencies".
packages=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libglfw3-dev libimgui-dev
  libgtest-dev xvfb xauth
)

bash scripts/install-packages.sh "${packages[@]}"

cmake --preset default
cmake --build --preset default
./build/illum render builtin:default --shading phong --output illum.png
