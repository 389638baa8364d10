#!/usr/bin/env bash
# Runs a command against Mesa 25's lavapipe on Debian 12, with no change to
# the system: the first call downloads mesa-vulkan-drivers and libdrm2 from
# bookworm-backports (a private apt sources list and cache, no root needed)
# and unpacks them into build/mesa25/ (or $ILLUM_MESA25_DIR); every call then
# runs the command with the Vulkan loader pointed at that lavapipe.
#
#   scripts/mesa25.sh ./build/illum devices
#   scripts/mesa25.sh ctest --preset default
#   eval "$(scripts/mesa25.sh --env)"    # the variables, for this shell
#
# Debian 13's own lavapipe is Mesa 25 already: there the script refuses, and
# says so.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
dir="${ILLUM_MESA25_DIR:-$root/build/mesa25}"
suite=bookworm-backports

die() { echo "mesa25.sh: $*" >&2; exit 1; }

if [ "$#" -eq 0 ] || [ "$1" = "--help" ] || [ "$1" = "-h" ]; then
  sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'
  [ "$#" -eq 0 ] && exit 2 || exit 0
fi

. /etc/os-release
[ "${VERSION_CODENAME:-}" = bookworm ] ||
  die "this is for Debian 12 (bookworm); this system is ${PRETTY_NAME:-unknown}, whose own lavapipe is used as it is"

icd="$dir/lvp_icd.json"
if [ ! -f "$icd" ]; then
  work="$dir.partial"
  rm -rf "$work"
  mkdir -p "$work/lists/partial" "$work/cache/archives/partial" "$work/debs" "$work/root"
  echo "deb [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian $suite main" \
    >"$work/sources.list"
  apt_options=(-o "Dir::Etc::SourceList=$work/sources.list" -o Dir::Etc::SourceParts=/dev/null
               -o "Dir::State::Lists=$work/lists" -o "Dir::Cache=$work/cache" -o Debug::NoLocking=1
               -o APT::Sandbox::User="$(id -un)")
  apt-get "${apt_options[@]}" -q update >&2 || die "could not read the $suite package lists (is deb.debian.org reachable?)"
  (cd "$work/debs" && apt-get "${apt_options[@]}" -q download "mesa-vulkan-drivers/$suite" "libdrm2/$suite" >&2) ||
    die "could not download mesa-vulkan-drivers and libdrm2 from $suite"
  for deb in "$work"/debs/*.deb; do dpkg-deb -x "$deb" "$work/root"; done
  lvp="$(find "$work/root" -name libvulkan_lvp.so | head -n 1)"
  [ -n "$lvp" ] || die "the $suite mesa-vulkan-drivers package has no libvulkan_lvp.so"
  rm -rf "$dir"
  mv "$work" "$dir"
  lvp="${lvp/#$work/$dir}"
  api="$(sed -n 's/.*"api_version": *"\([^"]*\)".*/\1/p' "$dir"/root/usr/share/vulkan/icd.d/lvp_icd*.json 2>/dev/null | head -n 1)"
  printf '{ "file_format_version": "1.0.0", "ICD": { "library_path": "%s", "api_version": "%s" } }\n' \
    "$lvp" "${api:-1.4.0}" >"$dir/lvp_icd.json.tmp"
  mv "$dir/lvp_icd.json.tmp" "$icd"
fi

libdir="$(dirname "$(sed -n 's/.*"library_path": *"\([^"]*\)".*/\1/p' "$icd")")"
# libvulkan_lvp.so needs the newer libdrm2; it sits beside it.
env_vars=(
  "VK_ICD_FILENAMES=$icd"
  "VK_DRIVER_FILES=$icd"
  "LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
)
if [ "$1" = "--env" ]; then
  for v in "${env_vars[@]}"; do printf 'export %q\n' "$v"; done
  exit 0
fi
exec env "${env_vars[@]}" "$@"
