#!/usr/bin/env bash
# Fetches the development datasets from the npm registry into a cache (never into the repository):
#   @tabler/icons      — 5,543 stroke icons with exact centerlines and junctions (MIT)
#   hanzi-writer-data  — 9,574 glyphs: stroke outlines, medians, radical strokes, order (Arphic PL)
# Usage: scripts/fetch-datasets.sh [CACHE_DIR]   (default: ${XDG_CACHE_HOME:-~/.cache}/toonalgo)
set -euo pipefail
cache="${1:-${XDG_CACHE_HOME:-$HOME/.cache}/toonalgo}"
mkdir -p "$cache"
cd "$cache"
fetch() {  # package, folder
    if [ -d "$2/package" ]; then echo "$2: already in $cache/$2"; return; fi
    command -v npm >/dev/null || { echo "error: npm is needed to fetch $1" >&2; exit 1; }
    tarball=$(npm pack "$1" --silent | tail -n 1)
    mkdir -p "$2.tmp" && tar xzf "$tarball" -C "$2.tmp" && rm -f "$tarball"
    mv "$2.tmp" "$2"
    echo "$2: fetched into $cache/$2"
}
fetch @tabler/icons tabler
fetch hanzi-writer-data hanzi
