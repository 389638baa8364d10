#!/usr/bin/env bash
# Everything CI checks on one Debian release, on this machine as it is: the
# README's two quick-start commands, a small benchmark sweep as a smoke check
# (its files stay in build/bench/), then the whole suite again under
# AddressSanitizer and UndefinedBehaviorSanitizer with the release's own
# clang, and each loader's fuzzer for 60 s. .ci/run runs it on Debian 12 and
# in a fresh Debian 13 chroot. As root (it installs what is missing).
set -euo pipefail
cd "$(dirname "$0")/.."
. /etc/os-release
echo "check: ${PRETTY_NAME:-unknown release}"
bash scripts/bootstrap.sh
ctest --preset default
mkdir -p build/bench
LP_NUM_THREADS=2 ./build/illum bench builtin:city --lights 16,256,1024 --shading gouraud,phong --size 320x180 \
  --frames 3 --warmup 1 --csv build/bench/smoke.csv --json build/bench/smoke.json --plot build/bench/smoke.svg \
  2>/dev/null | tee build/bench/smoke.txt

# The sanitizers and libFuzzer come with clang (README.md, "Dependencies");
# libclang-rt-dev is the runtime of each release's clang (14 on Debian 12, 19 on 13).
bash scripts/install-packages.sh clang libclang-rt-dev
cmake --preset sanitize
cmake --build --preset sanitize
ctest --preset sanitize
tests/fuzz/run.sh 60
