#!/usr/bin/env bash
# Renders the pictures README.md shows, with illum itself. Run after a build;
# the PNGs are committed only because a README cannot show what is not there.
set -euo pipefail
cd "$(dirname "$0")/.."
./build/illum render builtin:default --shading flat,gouraud,phong --size 420x300 \
  --output docs/images/shading-methods.png
# The demo with its panel, in split view, under a private X server.
xvfb-run -a -s "-screen 0 1600x1000x24" ./build/illum demo builtin:default --split --paused \
  --size 1200x520 --frames 3 --screenshot docs/images/demo.png
