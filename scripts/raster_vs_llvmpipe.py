#!/usr/bin/env python3
"""The rasterizer against Mesa llvmpipe on the shared bench scenes, in rounds, as a table.

From the repository root (needs ../shared/bench, python3, gcc and the Mesa GL packages of
../shared/bench/README.md):

    python3 scripts/raster_vs_llvmpipe.py [--rounds 6] [--work /tmp/phong-bench]
        [--bound spheres_k32=16.33 --bound dense_k32=9.45]

Each round runs every scene's phong frame and llvmpipe frame back to back, so a host whose load
comes and goes moves both alike; several rounds, and their medians, are the measure:

    phong bench WORK/scenes/X.toml --backend raster --frames 10 --json       (median_ms)
    (cd WORK/gl && LP_NUM_THREADS=2 ./phongbench ../scenes/X.json --mode glsl --frames 5)

Prints each run as it finishes, then a Markdown table: every round's milliseconds, the ratios
(llvmpipe's time over phong's), the median ratio and the frame rates of the medians. `--bound
SCENE=MS` adds the median's multiple of an arithmetic lower bound (for example the 32-light
rows' from ../shared/bench/peak). The bench is laid out in WORK as scripts/bench.sh lays it out.
"""

import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys

SCENES = ["spheres_k1", "spheres_k8", "spheres_k32", "dense_k1", "dense_k8", "dense_k32"]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def lay_out(work):
    """Copies ../shared/bench to `work` and generates its scenes, unless already there."""
    if os.path.isfile(os.path.join(work, "scenes", "dense_k8.toml")) and os.path.isfile(
        os.path.join(work, "scenes", "dense.obj")
    ):
        return
    shared = os.path.join(ROOT, "..", "shared", "bench")
    if not os.path.isdir(shared):
        sys.exit(f"error: {shared} not found (the shared bench sits beside the repository)")
    shutil.rmtree(work, ignore_errors=True)
    shutil.copytree(shared, work)
    for dirpath, dirnames, filenames in os.walk(work):
        for name in dirnames + filenames:
            path = os.path.join(dirpath, name)
            os.chmod(path, os.stat(path).st_mode | 0o200)
    for script in ("scenes/gen_scenes.py", "scenes/to_toml.py"):
        subprocess.run([sys.executable, script], cwd=work, check=True, stdout=subprocess.DEVNULL)


def phong_ms(phong, work, scene, frames):
    """The median frame time of `phong bench` on `scene`, in ms."""
    out = subprocess.run(
        [phong, "bench", os.path.join(work, "scenes", scene + ".toml"), "--backend", "raster",
         "--frames", str(frames), "--json"],
        check=True, capture_output=True, text=True,
    ).stdout
    return float(json.loads(out)["median_ms"])


def llvmpipe_ms(work, scene, frames):
    """The median frame time of the llvmpipe harness (GLSL, two threads) on `scene`, in ms."""
    env = dict(os.environ, LP_NUM_THREADS="2")
    out = subprocess.run(
        ["./phongbench", f"../scenes/{scene}.json", "--mode", "glsl", "--frames", str(frames)],
        cwd=os.path.join(work, "gl"), env=env, check=True, capture_output=True, text=True,
    )
    m = re.search(r"ms_median=([0-9.]+)", out.stdout + out.stderr)
    if not m:
        sys.exit(f"error: no ms_median in phongbench's output for {scene}:\n{out.stdout}{out.stderr}")
    return float(m.group(1))


def table(scenes, runs, bounds):
    """The Markdown table of the rounds' runs (`runs[scene] = [(phong, llvmpipe), ...]`)."""
    head = "| scene | phong ms | llvmpipe ms | ratios | median ratio | fps phong / llvmpipe |"
    rule = "|---|---|---|---|---|---|"
    if bounds:
        head += " median over bound |"
        rule += "---|"
    lines = [head, rule]
    for s in scenes:
        p = [a for a, _ in runs[s]]
        g = [b for _, b in runs[s]]
        ratios = [b / a for a, b in runs[s]]
        pm, gm = statistics.median(p), statistics.median(g)
        row = (
            f"| {s} | {' '.join(f'{x:.1f}' for x in p)} | {' '.join(f'{x:.0f}' for x in g)} "
            f"| {' '.join(f'{r:.1f}' for r in ratios)} | **{statistics.median(ratios):.1f}×** "
            f"| {1000 / pm:.1f} / {1000 / gm:.2f} |"
        )
        if bounds:
            row += f" {pm / bounds[s]:.1f}× |" if s in bounds else " |"
        lines.append(row)
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=6, help="rounds of every scene (default 6)")
    ap.add_argument("--work", default="/tmp/phong-bench", help="where the bench is laid out")
    ap.add_argument("--phong", default=os.path.join(ROOT, "target", "release", "phong"),
                    help="the phong binary (default: the release build, built first)")
    ap.add_argument("--frames", type=int, default=10, help="phong's frames a run (default 10)")
    ap.add_argument("--gl-frames", type=int, default=5, help="llvmpipe's frames a run (default 5)")
    ap.add_argument("--scenes", default=",".join(SCENES), help="comma-separated scene names")
    ap.add_argument("--bound", action="append", default=[], metavar="SCENE=MS",
                    help="a lower bound in ms, to print the median's multiple of it")
    a = ap.parse_args()
    if a.rounds < 1 or a.frames < 1 or a.gl_frames < 1:
        sys.exit("error: --rounds, --frames and --gl-frames must be at least 1")
    bounds = {}
    for b in a.bound:
        name, _, ms = b.partition("=")
        try:
            bounds[name] = float(ms)
        except ValueError:
            sys.exit(f"error: --bound {b!r}: expected SCENE=MS, for example dense_k32=9.45")
        if not bounds[name] > 0:
            sys.exit(f"error: --bound {b!r}: the bound must be a positive number of ms")
    scenes = [s for s in a.scenes.split(",") if s]
    if not scenes:
        sys.exit("error: --scenes names no scene")
    for name in bounds:
        if name not in scenes:
            sys.exit(f"error: --bound {name}=…: {name!r} is not one of the scenes run ({', '.join(scenes)})")
    lay_out(a.work)
    for s in scenes:
        for ext in ("toml", "json"):
            path = os.path.join(a.work, "scenes", f"{s}.{ext}")
            if not os.path.isfile(path):
                sys.exit(f"error: scene {s!r}: {path} not found (the bench's scenes: {', '.join(SCENES)})")
    if a.phong == os.path.join(ROOT, "target", "release", "phong"):
        subprocess.run(["cargo", "build", "--release", "--bin", "phong", "--manifest-path",
                        os.path.join(ROOT, "Cargo.toml")], check=True)
    if not os.access(a.phong, os.X_OK):
        sys.exit(f"error: --phong {a.phong}: not an executable file")
    subprocess.run(["make", "-s", "-C", os.path.join(a.work, "gl"), "phongbench"], check=True)
    runs = {s: [] for s in scenes}
    for r in range(1, a.rounds + 1):
        for s in scenes:
            p = phong_ms(a.phong, a.work, s, a.frames)
            g = llvmpipe_ms(a.work, s, a.gl_frames)
            runs[s].append((p, g))
            print(f"round {r}/{a.rounds} {s}: phong {p:.1f} ms, llvmpipe {g:.1f} ms, "
                  f"{g / p:.1f}×", file=sys.stderr, flush=True)
    print(table(scenes, runs, bounds))


if __name__ == "__main__":
    try:
        main()
    except subprocess.CalledProcessError as e:
        detail = (e.stderr or "").strip() if isinstance(e.stderr, str) else ""
        sys.exit(f"error: {' '.join(map(str, e.cmd))} failed ({e.returncode})"
                 + (f":\n{detail}" if detail else ""))
