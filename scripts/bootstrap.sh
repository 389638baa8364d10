#!/usr/bin/env bash
# Sets illum up on Debian 12 or 13 from nothing: installs the Debian packages
# that are missing, builds with the default CMake preset, and renders the
# built-in default scene to illum.png. Run as root (or with sudo available).
# With --packages-only it installs the packages and stops.
set -euo pipefail
packages_only=false
case "${1:-}" in
  "") ;;
  --packages-only) packages_only=true ;;
  *) echo "usage: $0 [--packages-only]" >&2; exit 2 ;;
esac
cd "$(dirname "$0")/.."

. /etc/os-release
case "${ID:-}:${VERSION_CODENAME:-}" in
  debian:bookworm | debian:trixie) ;;
  *) echo "bootstrap: illum is built and tested on Debian 12 and 13; trying ${PRETTY_NAME:-this system} with the same packages" >&2 ;;
esac

# What each package is for: README.md, "Dependencies". Debian 12 and 13 name
# them alike; the versions differ (tinygltf 2.7 / 2.9, Dear ImGui 1.86 / 1.90,
# Mesa 22.3 / 25.0), and src/scene/tinygltf_compat.h and
# src/demo/imgui_vulkan_compat.h are the only code that knows it.
packages=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libcli11-dev
  libglfw3-dev libx11-dev libxext-dev libimgui-dev
  libgtest-dev xvfb xauth python3-jsonschema
)

bash scripts/install-packages.sh "${packages[@]}"
$packages_only && exit 0

cmake --preset default
cmake --build --preset default
./build/illum render builtin:default --shading phong --output illum.png
