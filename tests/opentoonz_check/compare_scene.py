#!/usr/bin/env python3
"""Compares the xsheet OpenToonz loads from a .tnz (ot_load_tnz) with what ToonAlgo reads from it
(`toonalgo info SCENE.tnz --json`): the levels (names, paths), every level column row by row (level
and frame id), and whether OpenToonz found every exposed drawing in its level. Part of
scripts/opentoonz-check.sh.

usage: compare_scene.py NAME OT.json TA.json
Prints a summary line and up to 8 lines naming differences; exit 1 when something differs.
"""
import json
import sys

from compare_points import load, report


def main():
    name, ot_path, ta_path = sys.argv[1:4]
    ot = load(ot_path)
    ta = json.load(open(ta_path))
    if 'error' in ot:
        print(f"{name}: OpenToonz FAILED: {ot['error']}")
        return 1
    problems = []
    if not ot.get('project'):
        problems.append('OpenToonz found no project for the scene (nothing loaded)')
    names = {l['id']: l['name'] for l in ta['levels']}
    ot_levels = {l['name']: l for l in ot['levels']}
    for l in ta['levels']:
        o = ot_levels.get(l['name'])
        if not o:
            problems.append(f"level {l['name']}: not in OpenToonz's level set")
        elif o.get('path') != l['path']:
            problems.append(f"level {l['name']}: path {o.get('path')} vs {l['path']}")
        elif not o.get('exists'):
            problems.append(f"level {l['name']}: OpenToonz decodes its path to {o.get('decoded')}, which does not exist")
    ot_cols = {c['index']: c for c in ot['columns']}
    rows_compared = 0
    for c in ta['columns']:
        rows = []
        for r in c['runs']:
            digits = ''.join(ch for ch in r['frame'] if ch.isdigit())
            suffix = r['frame'][len(digits):]
            for k in range(r['count']):
                while len(rows) < r['row'] + k:
                    rows.append(None)
                # a run's letter is its first row's only (TXshLevelColumn::loadData)
                rows.append([names.get(r['level'], '?'), str(int(digits) + k * r['increment']) + (suffix if k == 0 else '')])
        o = ot_cols.get(c['index'])
        if not o or o.get('type') != 'level':
            problems.append(f"column {c['index']}: OpenToonz has {o.get('type') if o else 'no column'}")
            continue
        if o['rows'] != rows:
            diff = [i for i in range(max(len(rows), len(o['rows'])))
                    if (rows[i] if i < len(rows) else None) != (o['rows'][i] if i < len(o['rows']) else None)]
            problems.append(f"column {c['index']}: rows {diff[:6]} differ: OpenToonz "
                            f"{[o['rows'][i] if i < len(o['rows']) else None for i in diff[:3]]} vs "
                            f"{[rows[i] if i < len(rows) else None for i in diff[:3]]}")
        rows_compared += len(rows)
        for row in o['rows']:
            if row and row[0] in ot_levels and ot_levels[row[0]].get('frames') is not None \
                    and row[1] not in ot_levels[row[0]]['frames']:
                problems.append(f"column {c['index']}: drawing {row[0]} {row[1]} is not in the level OpenToonz loaded")
                break
    if ot.get('frame_count') != max([len(c['rows']) for c in ot['columns'] if c.get('rows') is not None] + [0]):
        problems.append(f"OpenToonz's frame count {ot.get('frame_count')} is not its longest column")
    return report(f"{name}: OpenToonz loads {len(ot['levels'])} levels, {len(ot['columns'])} columns, frame count "
                  f"{ot.get('frame_count')} (project {ot.get('project')!s}); {rows_compared} rows compared with "
                  f"ToonAlgo's reading", problems, 8)


if __name__ == '__main__':
    sys.exit(main())
