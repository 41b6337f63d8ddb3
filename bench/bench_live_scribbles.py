"""Live Smart Scribbles speed (issue 20): the docker's update after each new scribble on a sketch of about
20,000 segments, with the sketch's precompute kept (toonalgo.Scribbler). CPU time of the process
(time.process_time), so a busy machine does not inflate it; wall time beside it.

    PYTHONPATH=build/ci/python python3.11 bench/bench_live_scribbles.py [--segments 20000] [--repeats 5]

Per update: the solve alone, and the whole update (scribble diff + solve + the label layers' SVG) as
krita_plugin/pykrita/toonalgo_krita/live_scribbles.py does it; Krita's own layer replacement comes on top
(measured by tests/test_krita_interactive.cpp, see manuals/krita.md)."""
import argparse
import math
import os
import random
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "krita_plugin", "pykrita", "toonalgo_krita"))

import toonalgo  # noqa: E402
import live_scribbles  # noqa: E402

SIZE, DPI = 2048, 300.0


def sketch(segments, rng):
    """Hatching blocks of 100 px strokes in a grid of 16 parts, jittered. Segments are 5 px on a 1200 px
    artboard, so 8.5 px here: about 12 per stroke."""
    g = toonalgo.Graph(SIZE, SIZE)
    strokes = int(round(segments * 5.0 * SIZE / 1200.0 / 100.0))
    parts = 16
    centres = [(256 + 512 * (i % 4), 256 + 512 * (i // 4)) for i in range(parts)]
    for n in range(strokes):
        cx, cy = centres[n % parts]
        a = (n % parts) * 0.4 + rng.uniform(-0.1, 0.1)
        ox, oy = rng.uniform(-150, 150), rng.uniform(-150, 150)
        dx, dy = math.cos(a) * 50, math.sin(a) * 50
        pts = [(cx + ox - dx + 2 * dx * t / 10 + rng.uniform(-1, 1), cy + oy - dy + 2 * dy * t / 10 + rng.uniform(-1, 1)) for t in range(11)]
        g.add_stroke(pts, 2)
    return g


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--segments", type=int, default=20000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    rng = random.Random(1)
    drawing = sketch(args.segments, rng)
    svg = drawing.to_krita_svg(SIZE, SIZE, DPI)
    colours = ["#e6194b", "#3cb44b", "#4363d8", "#f58231"]
    solves, updates, walls = [], [], []
    for r in range(args.repeats):
        c0 = time.process_time()
        live = live_scribbles.LiveSegmentation(svg, SIZE, SIZE, DPI)
        precompute = 1000 * (time.process_time() - c0)
        scribbles = toonalgo.Graph(SIZE, SIZE)
        for k in range(8):  # two scribbles per label, drawn one after the other
            cx, cy = 256 + 512 * (k % 4), 256 + 512 * (k // 4)
            scribbles.add_stroke([(cx - 60, cy - 20), (cx, cy), (cx + 60, cy + 20)], 3, colours[k % 4])
            w0, c0 = time.perf_counter(), time.process_time()
            live.update(scribbles)
            if k >= 1:  # the first update has a single label: no cut at all
                updates.append(1000 * (time.process_time() - c0))
                walls.append(1000 * (time.perf_counter() - w0))
                solves.append(live.last_solve_ms)
        print("run %d: %d segments, precompute %.0f ms CPU" % (r, live.solver.segment_count, precompute), file=sys.stderr)
    print("segments %d; per update after a new scribble (%d updates): solve CPU median %.1f ms (max %.1f); "
          "whole update CPU median %.1f ms (max %.1f); wall median %.1f ms"
          % (live.solver.segment_count, len(solves), statistics.median(solves), max(solves), statistics.median(updates), max(updates),
             statistics.median(walls)))


if __name__ == "__main__":
    main()
