#!/bin/sh
# Benchmarks phong against its peers on the shared bench scenes, in one session, and prints
# everything to stdout (tee it into a log). From the repository root:
#   sh scripts/bench.sh [WORK_DIR]      (default /tmp/phong-bench; needs ../shared/bench)
# Peers (Debian packages, see ../shared/bench/README.md): povray for POV-Ray 3.7,
# libembree-dev for Embree 3, the Mesa GL packages for llvmpipe. Missing peers are skipped.
# Env: FRAMES (default 5), PEERS="povray embree gl" (which peers to run), RASTER=1 to add raster rows.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-/tmp/phong-bench}
FRAMES=${FRAMES:-5}
PEERS=${PEERS:-"povray embree"}
if [ ! -f "$work/scenes/dense_k8.toml" ] || [ ! -f "$work/scenes/dense.obj" ]; then
    rm -rf "$work"
    cp -r "$root/../shared/bench" "$work"
    chmod -R u+w "$work"
    (cd "$work" && python3 scenes/gen_scenes.py >/dev/null && python3 scenes/to_toml.py >/dev/null)
fi
cargo build --release --bin phong --manifest-path "$root/Cargo.toml"
phong="$root/target/release/phong"
echo "## machine"; nproc; grep -m1 'model name' /proc/cpuinfo || true
echo "## phong trace"
for s in spheres_k8_analytic dense_k8; do
    for sh in on off; do
        "$phong" bench "$work/scenes/$s.toml" --backend trace --shadows "$sh" --frames "$FRAMES" --json
    done
done
echo "## phong trace, Embree's ray set"
for s in spheres_k8 dense_k8; do
    "$phong" bench "$work/scenes/$s.toml" --embree-rays --frames "$FRAMES" --json
done
if [ "${RASTER:-0}" = 1 ]; then
    echo "## phong raster"
    for s in spheres_k1 spheres_k8 spheres_k32 dense_k1 dense_k8 dense_k32; do
        "$phong" bench "$work/scenes/$s.toml" --backend raster --frames "$FRAMES" --json
    done
fi
for p in $PEERS; do
    case $p in
        povray) command -v povray >/dev/null && { echo "## POV-Ray (+WT2)"; WT=2 sh "$work/povray/run.sh" 1; } ;;
        embree) [ -f /usr/include/embree3/rtcore.h ] && { echo "## Embree 3"; SCENES="spheres_k8 dense_k8" THREADS=2 sh "$work/embree/run.sh" 1; } ;;
        gl) echo "## Mesa llvmpipe (GLSL, 2 threads)"; THREADS=2 MODES=glsl sh "$work/gl/bench.sh" 1 "$FRAMES" ;;
    esac
done
