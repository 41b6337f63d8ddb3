#!/usr/bin/env python3
"""Independent count of frames (IMAGE tags) and strokes (THICK_QUADRATIC_CHAIN/LOOP tags) in every .pli
under library/, written to counts.json. A scanner of tag headers only (../shared/docs/opentoonz-pli.md §2,
§3); it shares no code with the C++ reader it checks."""
import glob, json, os, struct

def counts(path):
    b = open(path, 'rb').read()
    be = b[:4] == b'MILP'
    e = '>' if be else '<'
    pos = 6
    major, minor = b[4], b[5]
    if (major, minor) >= (5, 8):
        n = struct.unpack_from(e + 'H', b, pos)[0]
        pos += 2 + n
    pos += 4 + 2
    if (major, minor) < (5, 7):
        pos += 1
    if (major, minor) >= (6, 5):
        pos += 1
    pos += 2
    frames = strokes = 0
    while pos < len(b):
        first = b[pos]; pos += 1
        if first != 0xFF:
            t, lc = first & 0x3F, first >> 6
        else:
            v = struct.unpack_from(e + 'H', b, pos)[0]; pos += 2
            t, lc = v & 0x3FFF, v >> 14
        n = 0
        if lc == 1: n = b[pos]; pos += 1
        elif lc == 2: n = struct.unpack_from(e + 'H', b, pos)[0]; pos += 2
        elif lc == 3: n = struct.unpack_from(e + 'I', b, pos)[0]; pos += 4
        if t == 0: break
        if t == 16: frames += 1
        if t in (10, 23): strokes += 1
        pos += n
    return {"version": f"{major}.{minor}", "frames": frames, "strokes": strokes}

here = os.path.dirname(os.path.abspath(__file__))
result = {os.path.relpath(p, here): counts(p) for p in sorted(glob.glob(os.path.join(here, 'library', '**', '*.pli'), recursive=True))}
with open(os.path.join(here, 'counts.json'), 'w') as f:
    json.dump(result, f, indent=1, sort_keys=True)
print(len(result), "levels,", sum(v["frames"] for v in result.values()), "frames,", sum(v["strokes"] for v in result.values()), "strokes")
