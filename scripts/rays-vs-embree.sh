#!/usr/bin/env bash
# Shadow rays a second on the CPU: Embree's (the anchor in
# ../shared/anchors/embree-shadows, built here with Debian's libembree-dev)
# against illum's compute path and, where the driver has them, its ray
# queries, on the same scene, camera, light and rays, one after the other
# (docs/benchmarks.md, "Rays").
#
#   scripts/rays-vs-embree.sh [N]     # N: the generator's spheres a side (default 8: 73,728 triangles)
#
# Needs ./build/illum, ../shared, and libembree-dev (apt-get install
# libembree-dev). On Debian 12 it measures Mesa 22.3's lavapipe, and Mesa
# 25's too through scripts/mesa25.sh. illum's rays take the shading pass's
# time with shadows less its time without (the median over 7 pairs of
# renders, one without and one with) over the number of rays Embree counts:
# the same rays, one per covered pixel whose normal faces the light. Nothing
# is written to the checkout.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
anchor="$root/../shared/anchors/embree-shadows"
n="${1:-8}"
die() { echo "rays-vs-embree.sh: $*" >&2; exit 1; }
[ -d "$anchor" ] || die "no anchor at $anchor (../shared beside the checkout)"
[ -x "$root/build/illum" ] || die "no build/illum: build first (README, quick start)"
[ -f /usr/include/embree3/rtcore.h ] || die "no Embree: apt-get install libembree-dev"
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
python3 "$anchor/gen_scene.py" "$n" > /dev/null
g++ -O2 -std=c++17 "$anchor/embree_shadows.cpp" -o embree_shadows -lembree3 -lpthread

# The shading pass's GPU ms in one render of the scene, by the command in
# the array `illum`, with the flags given.
shade_ms() {
  "${illum[@]}" render scene.json --shading phong --size 1280x720 "$@" --output "$work/out.pfm" 2>&1 |
    grep -o 'shade [0-9.]*' | cut -d' ' -f2
}

out="$(./embree_shadows "$n" "$LP_NUM_THREADS")"
echo "$out"
rays="$(echo "$out" | grep -o 'shadow rays [0-9]*' | grep -o '[0-9]*$')"
[ -n "$rays" ] || die "could not read the ray count from Embree's output"

measure() {  # LABEL RAYS-FLAG COMMAND...
  local label="$1" path="$2"
  shift 2
  illum=("$@")
  local off on
  if ! "${illum[@]}" render scene.json --size 8x8 --shadows on --rays "$path" --output "$work/probe.pfm" > /dev/null 2>&1; then
    echo "$label: --rays $path is not available here"
    return 0
  fi
  # Renders without and with shadows in turn, 7 pairs: each pair's
  # difference is taken while the machine runs at one speed, and the
  # medians of the differences and of each side are printed.
  local pairs=""
  for _ in 1 2 3 4 5 6 7; do
    off="$(shade_ms --shadows off)"
    on="$(shade_ms --shadows on --rays "$path")"
    pairs+="$off $on"$'\n'
  done
  printf '%s' "$pairs" | awk -v l="$label" -v rays="$rays" '
    function median(a, n,   i, j, t) {
      for (i = 2; i <= n; i++) for (j = i; j > 1 && a[j - 1] > a[j]; j--) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t }
      return a[int((n + 1) / 2)]
    }
    { off[NR] = $1; on[NR] = $2; diff[NR] = $2 - $1 }
    END {
      d = median(diff, NR)
      printf "%s: shading %.1f ms without shadows, %.1f with (medians of 7 pairs): %.2f million rays a second\n",
             l, median(off, NR), median(on, NR), rays / (d / 1000) / 1e6 }'
}

driver="$("$root/build/illum" devices | grep -o 'Mesa [0-9.]*' | head -1)"
measure "illum compute, $driver" compute "$root/build/illum"
measure "illum query, $driver" query "$root/build/illum"
if grep -q bookworm /etc/os-release; then
  measure "illum compute, Mesa 25" compute "$root/scripts/mesa25.sh" "$root/build/illum"
  measure "illum query, Mesa 25" query "$root/scripts/mesa25.sh" "$root/build/illum"
fi
