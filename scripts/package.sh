#!/usr/bin/env bash
# Builds illum (the default preset, as bootstrap.sh does) and makes its
# Debian package with CPack: build/illum_VERSION_ARCH.deb. Its Depends come
# from dpkg-shlibdeps (dpkg-dev, and CPack's check of the binaries needs
# file), which this installs where they are missing.
# `apt-get install ./build/illum_*.deb` installs it (docs/install.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-packages.sh dpkg-dev file
[ -f build/build.ninja ] || cmake --preset default
cmake --build build --target illum
(cd build && cpack -G DEB)
ls build/illum_*.deb
