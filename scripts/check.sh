#!/usr/bin/env bash
# Runs the named parts of what CI checks, in order, on this machine as it is
# (as root: parts install what is missing), and appends each part's seconds
# to build/ci-times.txt ("PART SECONDS"). .ci/run runs the Debian 12 parts on
# its machine and the Debian 13 parts in a fresh chroot; tests/README.md,
# "CI", says why each part runs where it does.
#
#   scripts/check.sh PART...
#
#   bootstrap     the README's first quick-start command (packages, build,
#                 render builtin:default)
#   quick         the README's second: ctest --preset default (the quick tier)
#   full          ctest --preset full (both tiers)
#   mesa25-rays   the tests that cast rays, again on Mesa 25's lavapipe, both
#                 ray paths (scripts/mesa25.sh: Debian 12 only; its own has no
#                 ray queries)
#   bench-smoke   a small benchmark sweep; its files stay in build/bench/
#   install       cmake --install to a temporary prefix, the build folder
#                 moved away, and a render from there equal to the build's
#   package       the .deb (scripts/package.sh) installed with apt-get, and
#                 a render from another folder equal to the build's
#   sanitize      clang's AddressSanitizer and UndefinedBehaviorSanitizer
#                 build, and the quick tier and the fuzz corpora under it
#   fuzz          each loader's fuzzer for 60 s, the four at once
#                 (needs the sanitize part's build)
set -euo pipefail
cd "$(dirname "$0")/.."

part_bootstrap() { bash scripts/bootstrap.sh; }
part_quick() { ctest --preset default; }
# The quick tier's samples of the sweeps whose whole sweep the full tier
# runs: each tries a subset of its twin's points, so CI's full part leaves
# them out (the sanitize part runs them). `ctest --preset full` itself runs both.
sampled_twins='^Faults\.(SampledAllocationsOfARenderFailCleanly|SampledAllocationsOfASplitViewRenderWithLightPassesFailCleanly|ALostDeviceAtSampledSubmissionsEndsTheRenderWithoutAHang)$'
sampled_twins+='|^Demo\.(SampledAllocationsFailCleanly|ALostDeviceAtSampledSubmissionsEndsItCleanly|FourHundredFramesWithResizesKeepMemoryFlatAndValidationQuiet)$'
sampled_twins+='|^SharedModels\.SampledModelsLoadAndRenderInAllThreeMethods$'
sampled_twins+='|^MaterialTest\.PerPixelInputsMatchTheReferenceInEveryMethod$'
sampled_twins+='|^Rays/ShadowsTest\.SphereOverAFloorMatchesTheReferenceUnderEachLightInEachMethod/compute( |$)'
sampled_twins+='|^Rays/WhittedTest\.DepthZeroIsPhong/compute( |$)'
part_full() { ctest --preset full -E "$sampled_twins"; }
part_mesa25_rays() {
  # Every test whose name says it casts a shadow ray, both paths (Mesa 22.3
  # has no ray queries, so the full part took the compute path only). The
  # shadow sweep runs sampled for the ray queries (its whole sweep, 36
  # renders, took 100 s with a cold shader cache), and not at all for the
  # compute path, whose whole sweep the full part ran on Mesa 22.3.
  # Whitted's quick tests on the ray queries run here too, plain, rather
  # than under the sanitizers, to keep CI within its 30 minutes: their C++
  # is the compute path's, which the sanitize part runs.
  scripts/mesa25.sh ctest --preset full -R 'Shadow|RayPaths' -E 'UnderEveryLight|UnderEachLightInEachMethod/compute'
  scripts/mesa25.sh ctest --preset default -R "$whitted_queries" -E Shadow  # the first ran the shadowing one
}
# The quick tier's Whitted tests on the ray-query path (mesa25-rays runs them; sanitize leaves them out).
whitted_queries='^Rays/WhittedTest\..*/query( |$)'  # ctest's names go on with " # GetParam() = ..."
# The shadow tests on the ray-query path but one, and the two paths'
# comparison: mesa25-rays runs them plain; under the sanitizers one
# query test builds the acceleration structures, and the rest of their
# C++ is the compute path's tests' (sanitize leaves these out).
split_view='^Demo\.SplitViewShowsTheFourMethodsSideBySide$'
shadow_queries='^Rays/ShadowsTest\.(ShadowsDarken|ALightInside|OccludersBeyond|AlphaMasked|ManyShadowing|SphereOverAFloor)[^/]*/query( |$)|^RayPaths\.'


part_bench_smoke() {
  mkdir -p build/bench
  LP_NUM_THREADS=2 ./build/illum bench builtin:city --lights 16,256,1024 --shading gouraud,phong --size 320x180 \
    --frames 3 --warmup 1 --csv build/bench/smoke.csv --json build/bench/smoke.json --plot build/bench/smoke.svg \
    2>/dev/null | tee build/bench/smoke.txt
}
# The render both install checks compare, byte for byte, with the build tree's.
installed_render_args=(render builtin:default --size 320x180 --shading flat,gouraud,phong,whitted)
part_install() {
  local prefix status=0
  prefix="$(mktemp -d /tmp/illum-prefix.XXXXXX)"
  cmake --install build --prefix "$prefix" >/dev/null
  ./build/illum "${installed_render_args[@]}" --output "$prefix/tree.png" 2>/dev/null
  # Only the installed shaders can be found while the build folder is away.
  mv build build.away
  (cd "$prefix" && ILLUM_SHADER_DIR='' ./bin/illum "${installed_render_args[@]}" --output "$prefix/installed.png") ||
    status=$?
  mv build.away build
  [ "$status" -eq 0 ]
  cmp "$prefix/tree.png" "$prefix/installed.png"
  rm -rf "$prefix"
}
part_package() {
  bash scripts/package.sh
  local as_root=() out
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --reinstall ./build/illum_*.deb
  out="$(mktemp -d /tmp/illum-package.XXXXXX)"
  (cd "$out" && illum --version && illum "${installed_render_args[@]}" --output "$out/installed.png")
  ./build/illum "${installed_render_args[@]}" --output "$out/tree.png" 2>/dev/null
  cmp "$out/tree.png" "$out/installed.png"
  rm -rf "$out"
}
part_sanitize() {
  # The sanitizers and libFuzzer come with clang (README.md, "Dependencies");
  # libclang-rt-dev is the runtime of each release's clang (14 on Debian 12, 19 on 13).
  bash scripts/install-packages.sh clang libclang-rt-dev
  cmake --preset sanitize
  cmake --build --preset sanitize
  # The ray-query tests that mesa25-rays runs plain are left out here:
  # Whitted's quick ones, and all of the shadow tests' but one. So is the
  # demo's split-view test (about 60 s here): under the sanitizers the
  # debug views' test drives the split view too, and the full part runs it.
  ctest --preset sanitize -E "$whitted_queries|$shadow_queries|$split_view"
}
part_fuzz() { tests/fuzz/run.sh 60; }

[ "$#" -gt 0 ] || { awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
for part in "$@"; do
  declare -F "part_${part//-/_}" >/dev/null || { echo "check: unknown part '$part' (scripts/check.sh lists them)" >&2; exit 2; }
done

. /etc/os-release
for part in "$@"; do
  echo "check: ${PRETTY_NAME:-unknown release}: $part"
  start=$SECONDS
  "part_${part//-/_}"
  mkdir -p build
  echo "$part $((SECONDS - start))" >>build/ci-times.txt
done
