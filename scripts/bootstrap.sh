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

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "bootstrap: installing ${missing[*]}"
  as_root=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "bootstrap: run as root to install: ${missing[*]}" >&2; exit 1; }
    as_root=(sudo)
  fi
  "${as_root[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake --preset default
cmake --build --preset default
./build/illum render builtin:default --shading phong --output illum.png
