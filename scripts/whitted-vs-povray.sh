#!/usr/bin/env bash
# Whitted ray tracing against POV-Ray 3.7 (the anchor in
# ../shared/anchors/povray-whitted) on the same triangles, camera and light
# at 1280x720, one after the other (docs/benchmarks.md, "Whitted"):
# POV-Ray's trace time with shadows only and with reflection R, against
# illum's frame (the GPU's total) for Phong with shadows and for Whitted
# with every material's k_r = R, at the same depth (POV-Ray's
# max_trace_level 5 is depth 4 here).
#
#   scripts/whitted-vs-povray.sh [N] [R]   # N spheres a side (default 8: 73,728 triangles), R (default 0.3)
#
# Needs ./build/illum, ../shared and povray (apt-get install povray). It
# measures the system's driver and, on Debian 12, Mesa 25's lavapipe too
# through scripts/mesa25.sh. Each time is the median of 5 runs. Nothing is written
# to the checkout.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
anchors="$root/../shared/anchors"
n="${1:-8}"
reflection="${2:-0.3}"
die() { echo "whitted-vs-povray.sh: $*" >&2; exit 1; }
[ -d "$anchors/povray-whitted" ] || die "no anchor at $anchors/povray-whitted (../shared beside the checkout)"
[ -x "$root/build/illum" ] || die "no build/illum: build first (README, quick start)"
command -v povray > /dev/null || die "no POV-Ray: apt-get install povray"
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
python3 "$anchors/embree-shadows/gen_scene.py" "$n" > /dev/null
# The same scene with every material reflecting R (the generator's one material).
python3 - "$reflection" << 'EOF'
import json, sys
scene = json.load(open("scene.json"))
for o in scene["objects"]:
    o["material"]["reflect"] = [float(sys.argv[1])] * 3
json.dump(scene, open("reflecting.json", "w"))
EOF

median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

povray_s() {  # R: the median trace time in seconds
  python3 "$anchors/povray-whitted/gen_pov.py" "$n" "$1"
  for _ in 1 2 3 4 5; do
    povray +Iscene.pov +O"$work/pov.png" +W1280 +H720 -D +A0.0 +WT"$LP_NUM_THREADS" 2>&1 |
      sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p'
  done | median
}

illum_s() {  # COMMAND... : the median GPU total of a render, in seconds
  for _ in 1 2 3 4 5; do
    "$@" --size 1280x720 --output "$work/illum.pfm" 2>&1 | grep -o 'GPU ms [a-z]* [0-9.]*' | awk '{ print $4 / 1000 }'
  done | median
}

echo "POV-Ray 3.7, $LP_NUM_THREADS threads: shadows only $(povray_s 0) s; reflection $reflection, max_trace_level 5: $(povray_s "$reflection") s"
# The system's driver, then on Debian 12 Mesa 25's through scripts/mesa25.sh.
runs=("$root/build/illum")
grep -q '^VERSION_ID="12"' /etc/os-release && runs+=("$root/scripts/mesa25.sh $root/build/illum")
for run in "${runs[@]}"; do
  read -r -a illum <<< "$run"
  driver="$("${illum[@]}" devices 2>&1 | grep -o 'driver [^)]*)' | head -1)"
  phong="$(illum_s "${illum[@]}" render scene.json --shading phong)"
  whitted="$(illum_s "${illum[@]}" render reflecting.json --shading whitted --depth 4)"
  echo "illum, $driver: Phong with shadows $phong s; Whitted, k_r $reflection, depth 4: $whitted s"
done
