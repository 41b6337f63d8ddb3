#!/usr/bin/env bash
# Installs what is missing, builds the release preset and runs `toonalgo demo` on the bundled samples.
# Results: ./toonalgo-demo/index.html (or the folder given as $1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:-toonalgo-demo}")"
bash "$root/scripts/install-deps.sh"
cd "$root"
cmake --preset release -DBUILD_TESTING=OFF >/dev/null
cmake --build --preset release
"$root/build/release/bin/toonalgo" demo -o "$out"
