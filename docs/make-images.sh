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
echo "wrote $(ls "$out" | wc -l) images to $out"
