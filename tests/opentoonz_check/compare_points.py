#!/usr/bin/env python3
"""Compares two stroke-by-stroke dumps of .pli levels (ot_load_pli --points, ta_dump_pli): per level,
frames and strokes matched by order, each stroke's style, control-point count and the largest
difference of its control points (x, y in stage units; thickness also relative to the stroke's
largest), each frame's filled regions (their fill styles), and the colour of every style used. Part of scripts/opentoonz-check.sh.

usage: compare_points.py NAME A.json B.json [--coords EPS] [--thick REL]
  A, B: one JSON line each (the last line starting with '{' counts; programs print other lines).
  EPS: the largest coordinate difference that counts as equal (stage units); REL: the largest
  thickness difference, as a fraction of the stroke's largest thickness.
Prints one summary line (and up to 5 lines naming differences); exit 1 when something differs.
"""
import json
import sys


def load(path):
    lines = [l for l in open(path, encoding='utf-8', errors='replace') if l.startswith('{')]
    if not lines:
        return {'error': 'no output'}
    return json.loads(lines[-1])


def main():
    args = sys.argv[1:]
    eps, rel = 1e-9, 1e-9
    if '--coords' in args:
        i = args.index('--coords'); eps = float(args[i + 1]); del args[i:i + 2]
    if '--thick' in args:
        i = args.index('--thick'); rel = float(args[i + 1]); del args[i:i + 2]
    name, a, b = args[0], load(args[1]), load(args[2])
    for side, d in (('A', a), ('B', b)):
        if 'error' in d:
            print(f"{name}: {side} FAILED: {d['error']}")
            return 1
    problems = []
    worst_xy = worst_t = 0.0
    strokes = points = fills = 0
    used_styles = set()
    fa = {f['id']: f for f in a['frames']}
    fb = {f['id']: f for f in b['frames']}
    if sorted(fa) != sorted(fb):
        problems.append(f"frame ids differ: {sorted(fa)} vs {sorted(fb)}")
    for fid in sorted(set(fa) & set(fb), key=lambda s: (len(s), s)):
        if fa[fid].get('fills') != fb[fid].get('fills'):
            problems.append(f"frame {fid}: filled regions' styles {fa[fid].get('fills')} vs {fb[fid].get('fills')}")
        used_styles.update(fa[fid].get('fills', []))
        fills += len(fa[fid].get('fills', []))
        sa, sb = fa[fid]['strokes'], fb[fid]['strokes']
        if len(sa) != len(sb):
            problems.append(f"frame {fid}: {len(sa)} vs {len(sb)} strokes")
        for k, (x, y) in enumerate(zip(sa, sb)):
            strokes += 1
            used_styles.add(x['style'])
            if x['style'] != y['style']:
                problems.append(f"frame {fid} stroke {k}: style {x['style']} vs {y['style']}")
            if len(x['cp']) != len(y['cp']):
                problems.append(f"frame {fid} stroke {k}: {len(x['cp'])} vs {len(y['cp'])} control points")
                continue
            tmax = max([p[2] for p in x['cp']] + [p[2] for p in y['cp']] + [1e-12])
            for p, q in zip(x['cp'], y['cp']):
                points += 1
                dxy = max(abs(p[0] - q[0]), abs(p[1] - q[1]))
                dt = abs(p[2] - q[2]) / tmax
                worst_xy, worst_t = max(worst_xy, dxy), max(worst_t, dt)
                if dxy > eps or dt > rel:
                    problems.append(f"frame {fid} stroke {k}: control point {p} vs {q}")
    ca, cb = a.get('style_colors', {}), b.get('style_colors', {})
    colours = 0
    for s in sorted(used_styles):
        s = str(s)
        if s == '0':
            continue
        colours += 1
        if ca.get(s) != cb.get(s):
            problems.append(f"style {s}: colour {ca.get(s)} vs {cb.get(s)}")
    return report(f"{name}: {len(fa)} frames, {strokes} strokes, {points} control points, {fills} filled regions, {colours} colours; "
                  f"largest difference {worst_xy:.3g} units, thickness {worst_t:.3g} of the stroke's largest", problems, 5)


def report(summary, problems, shown):
    """Prints the summary, SAME or the number of differences, and the first `shown` of them; 1 if any."""
    print(f"{summary}: {'SAME' if not problems else str(len(problems)) + ' differences'}")
    for p in problems[:shown]:
        print('    ' + p)
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
