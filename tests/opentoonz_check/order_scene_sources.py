#!/usr/bin/env python3
"""Lists the sources of OpenToonz's tnzbase, tnzext and toonzlib (as their CMakeLists.txt name them),
those ToonzScene::load is likely to need first: breadth-first over the #include "..." graph from
toonzlib/toonzscene.cpp, each header mapped to the source of the same name; then the rest. Run in an
OpenToonz build folder (toonz/sources/ beneath it); part of scripts/opentoonz-check.sh. Out: one path
per line on stdout, the count reached on stderr.
"""
import os, re, sys, collections
S = 'toonz/sources'
srcs = []
for d in ['tnzbase', 'tnzext', 'toonzlib']:
    txt = open(f'{S}/{d}/CMakeLists.txt').read()
    m = re.search(r'^set\(SOURCES(.*?)^\)', txt, re.S | re.M)
    for l in m.group(1).split():
        if l.endswith(('.cpp', '.c')):
            p = os.path.normpath(f'{S}/{d}/{l}')
            if os.path.exists(p): srcs.append(p)
by_base = collections.defaultdict(list)
for p in srcs: by_base[os.path.splitext(os.path.basename(p))[0].lower()].append(p)
incdirs = [f'{S}/include', f'{S}/include/toonz', f'{S}/toonzlib', f'{S}/tnzbase', f'{S}/tnzext', f'{S}/include/ext']
hdr_cache = {}
def find(h, here):
    for d in [here] + incdirs:
        p = os.path.normpath(os.path.join(d, h))
        if os.path.exists(p): return p
def includes(path, seen):
    if path in seen: return
    seen.add(path)
    try: txt = open(path, errors='ignore').read()
    except OSError: return
    for h in re.findall(r'#\s*include\s*"([^"]+)"', txt):
        p = find(h, os.path.dirname(path))
        if p: includes(p, seen)
order, queue, done = [], collections.deque([f'{S}/toonzlib/toonzscene.cpp']), set()
while queue:
    c = queue.popleft()
    if c in done: continue
    done.add(c); order.append(c)
    seen = set(); includes(c, seen)
    for h in sorted(seen):
        b = os.path.splitext(os.path.basename(h))[0].lower()
        for cand in by_base.get(b, []):
            if cand not in done: queue.append(cand)
rest = [p for p in srcs if p not in done]
print('\n'.join(order + rest))
print(len(order), 'reached of', len(srcs), file=sys.stderr)
