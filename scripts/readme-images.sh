#!/usr/bin/env bash
# Renders the pictures README.md shows, with illum itself. Run after a build;
# the PNGs are committed only because a README cannot show what is not there.
set -euo pipefail
cd "$(dirname "$0")/.."
./build/illum render builtin:default --shading flat,gouraud,phong --size 420x300 \
  --output docs/images/shading-methods.png
