#!/usr/bin/env bash
# Renders the pictures README.md shows, with illum itself. Run after a build;
# the PNGs are committed only because a README cannot show what is not there.
set -euo pipefail
cd "$(dirname "$0")/.."
./build/illum render builtin:default --shading flat,gouraud,phong,whitted --size 420x300 \
  --output docs/images/shading-methods.png
# Whitted: the gallery of mirrors and glass, Phong beside it; two facing
# mirrors at depths 0, 1 and 3.
./build/illum render builtin:gallery --shading phong,whitted --size 640x360 --output docs/images/gallery.png
for depth in 0 1 3; do
  ./build/illum render data/facing-mirrors.json --shading whitted --depth "$depth" --size 280x210 \
    --output "docs/images/mirrors-depth-$depth.png"
done
# Environment light: two CC0 models from ../shared, without and with the room.
shared=../shared/gltf
if [ -d "$shared" ]; then
  for environment in none room; do
    ./build/illum render "$shared/MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf" \
      --environment "$environment" --size 320x240 --output "docs/images/spheres-environment-$environment.png"
    ./build/illum render "$shared/WaterBottle/glTF/WaterBottle.gltf" \
      --environment "$environment" --size 320x240 --output "docs/images/bottle-environment-$environment.png"
  done
fi
# The demo with its panel, under a private X server.
xvfb-run -a -s "-screen 0 1600x1000x24" ./build/illum demo builtin:shapes --lights 16 \
  --size 1280x720 --frames 30 --screenshot docs/images/demo.png
# Shadows need ray queries: Debian 12 borrows Mesa 25's lavapipe for them.
rays=()
grep -q bookworm /etc/os-release && rays=(scripts/mesa25.sh)
"${rays[@]}" ./build/illum render builtin:default --size 420x300 --output docs/images/shadows-off.png
"${rays[@]}" ./build/illum render builtin:default --size 420x300 --shadows on --output docs/images/shadows-on.png
# A row's intensity under each method (illum explain): flat's steps, Gouraud's lost highlights.
./build/illum explain builtin:default --size 640x360 --row 150 --plot docs/images/row-profile.svg
# The demo explaining a pixel (Ctrl+click).
xvfb-run -a -s "-screen 0 1600x1000x24" ./build/illum demo builtin:default --paused --size 1280x720 \
  --frames 4 --at 1:explain:700,560 --screenshot docs/images/demo-explain.png > /dev/null
