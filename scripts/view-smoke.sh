#!/usr/bin/env bash
# Smoke test of `phong view` (README: the viewer): under a virtual X display (Xvfb) with Mesa's
# software drivers (lavapipe for Vulkan/wgpu, llvmpipe for OpenGL), open the viewer on the demo
# scene twice, the second time with the key light (light 2) moved, let each run save a
# screenshot after its first complete frame and exit, then check with python3 that both PNGs
# exist, have the scene's size (800x600), and differ visibly (mean absolute difference above
# 1/255), and that the window screenshot holds more than one colour.
set -euo pipefail
cd "$(dirname "$0")/.."

# The demo scene's resolution; the moved key light (up left in front -> low right behind).
WIDTH=800
HEIGHT=600
MOVED_LIGHT="2:position=3.5,0.6,-2.5"
# Seconds one scripted run may take (software rendering on 2 cores, window start included).
RUN_TIMEOUT=300

echo "== viewer smoke test (scripts/view-smoke.sh)"
cargo build --bin phong
bin="${CARGO_TARGET_DIR:-target}/debug/phong"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

# Software rendering only: there is no GPU on CI, and the result must not depend on one.
export LIBGL_ALWAYS_SOFTWARE=1
# A private runtime folder (Mesa and winit want one; CI runs as root without a session).
export XDG_RUNTIME_DIR="$out/runtime"
mkdir -p -m 700 "$XDG_RUNTIME_DIR"
view() {
    timeout "$RUN_TIMEOUT" xvfb-run -a -s "-screen 0 1400x900x24" "$bin" view "$@"
}

echo "== phong view: demo scene"
view --screenshot "$out/default.png" --window-screenshot "$out/window.png"
echo "== phong view: demo scene, light moved ($MOVED_LIGHT)"
view --screenshot "$out/moved.png" --set-light "$MOVED_LIGHT"

python3 - "$out" "$WIDTH" "$HEIGHT" <<'PY'
import struct, sys, zlib

out, want_w, want_h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])

def read_png(path):
    """(width, height, rows of RGB bytes) of an 8-bit RGB or RGBA, non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and color in (2, 6) and interlace == 0, (path, depth, color)
            bpp = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        ftype, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if ftype == 1: line[i] = (line[i] + a) & 255
            elif ftype == 2: line[i] = (line[i] + b) & 255
            elif ftype == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line) if bpp == 3 else bytes(v for j, v in enumerate(line) if j % 4 != 3))
        prev = line
    return w, h, rows

images = {}
for name in ("default", "moved"):
    w, h, rows = read_png(f"{out}/{name}.png")
    print(f"{name}.png: {w}x{h}")
    assert (w, h) == (want_w, want_h), f"{name}.png is {w}x{h}, expected {want_w}x{want_h}"
    images[name] = b"".join(rows)
a, b = images["default"], images["moved"]
mad = sum(abs(x - y) for x, y in zip(a, b)) / len(a)
print(f"mean absolute difference: {mad:.3f} / 255")
assert mad > 1.0, "moving the light did not visibly change the picture"
w, h, rows = read_png(f"{out}/window.png")
colours = len(set(rows[h // 2][i:i + 3] for i in range(0, 3 * w, 3)))
print(f"window.png: {w}x{h}, {colours} colours on its middle row")
assert w > 0 and h > 0 and colours > 1, "the window screenshot is blank"
print("view smoke ok")
PY
