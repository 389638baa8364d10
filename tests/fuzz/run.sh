#!/usr/bin/env bash
# Fuzzes each loader for a bounded time under AddressSanitizer and
# UndefinedBehaviorSanitizer, in the 'sanitize' preset's build, the four
# targets at once (each prints its own log when it ends):
#   cmake --preset sanitize && cmake --build --preset sanitize
#   tests/fuzz/run.sh [SECONDS per target, default 60]
# Seeds: tests/fuzz/corpus/<target>/, the example scenes in data/, and the
# models in ../shared/gltf when they are there (copied into the build tree,
# never into the repository). Any finding fails the script; libFuzzer leaves
# the input in build-sanitize/fuzz/findings/. Fix it, then add the input to
# tests/fuzz/corpus/<target>/ as a regression file: ctest replays every
# corpus file in the sanitize build.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
build=build-sanitize/fuzz
mkdir -p "$build/findings"

fuzz_target() {
  local target=$1 work="$build/work/$1" max_len=4096
  local seeds=("tests/fuzz/corpus/$target")
  mkdir -p "$work"  # libFuzzer writes the inputs it finds interesting here
  case $target in
    scene_json) seeds+=(data) ;;
    gltf)
      max_len=65536
      if [ -d ../shared/gltf ]; then
        find ../shared/gltf -size -1M \( -name '*.gltf' -o -name '*.glb' \) -exec cp -f {} "$work/" \;
      else
        echo "fuzz: ../shared/gltf not found, fuzzing glTF from the repository's seeds only"
      fi ;;
  esac
  "$build/${target}_fuzzer" "$work" "${seeds[@]}" \
    -dict=tests/fuzz/$target.dict -max_total_time="$seconds" -max_len=$max_len \
    -timeout=30 -rss_limit_mb=4096 -print_funcs=0 -print_final_stats=1 \
    -artifact_prefix="$build/findings/$target-" >"$build/$target.log" 2>&1
}

targets=(scene_json gltf builtin hdr)
pids=()
for target in "${targets[@]}"; do
  echo "fuzz: $target for ${seconds}s"
  fuzz_target "$target" &
  pids+=($!)
done
failed=0
for i in "${!targets[@]}"; do
  status=0
  wait "${pids[$i]}" || status=$?
  echo "fuzz: ${targets[$i]}'s log:"
  grep -v "^#[0-9]" "$build/${targets[$i]}.log" || true
  if [ "$status" -ne 0 ]; then
    echo "fuzz: ${targets[$i]} found a problem; the input is in $build/findings/" >&2
    failed=1
  fi
done
[ "$failed" -eq 0 ] || exit 1
echo "fuzz: no findings"
