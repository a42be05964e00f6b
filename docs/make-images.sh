#!/bin/sh
# Renders every picture of the README into docs/images/ with the release build of phong.
#   sh docs/make-images.sh        (from the repository root; the Cornell box needs ../shared)
set -eu
cd "$(dirname "$0")/.."
cargo build --release --bin phong
phong=target/release/phong
out=docs/images
mkdir -p "$out"
$phong render -o "$out/demo.png" --quiet
if [ -f ../shared/assets/mcguire-cornell-box/CornellBox-Original.obj ]; then
    $phong render ../shared/assets/mcguire-cornell-box/CornellBox-Original.obj \
        -o "$out/cornell.png" --quiet
fi
# Flat, Gouraud and Phong shading of the same mesh, side by side (rasterizer).
for mode in flat gouraud phong; do
    $phong render "examples/scenes/shading-$mode.toml" --backend raster -o "$out/shading-$mode.png" --quiet
done
# A glTF scene: the vehicle of the OpenMaterial validation set, with its own camera.
vehicle=../shared/assets/openmaterial-validation/objects/vehicle_example.gltf
if [ -f "$vehicle" ]; then
    $phong render "$vehicle" --width 640 --height 400 -o "$out/gltf-vehicle.png" --quiet
fi
# The lighting passes of the demo scene (the PNG previews of the EXRs; the EXRs add up).
mkdir -p "$out/passes"
$phong render --width 320 --height 240 -o "$out/passes/demo.png" --quiet \
    --passes ambient,diffuse,specular,emission,reflection,transmission
rm -f "$out"/passes/*.exr
# The `explain` transcript shown in the README.
$phong explain --pixel 400,300 > docs/explain-demo-400-300.txt
echo "wrote $(find "$out" -name '*.png' | wc -l) images under $out"
