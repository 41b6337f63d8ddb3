#!/usr/bin/env bash
# bench/batch_bench.sh — toonalgo batch, local versus Slurm on this machine:
#   200 drawings vectorized (Tabler icons drawn at 6 px per unit, 144×144 px) and a 48-frame shot denoised.
# Usage: bench/batch_bench.sh TOONALGO [REPEATS]   (needs the datasets: scripts/fetch-datasets.sh; and a
#        Slurm that answers, e.g. `eval "$(scripts/slurm-cluster.sh start /tmp/cluster)"`, else local only)
# Prints, per back end and repetition, the wall time of the batch and the summed CPU time of its units
# (getrusage of each command, from the records); then the projection for 10^5 drawings.
set -euo pipefail
toonalgo="$(realpath "$1")"
repeats="${2:-3}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
icons="${XDG_CACHE_HOME:-$HOME/.cache}/toonalgo/tabler/package/icons/outline"
[ -d "$icons" ] || { echo "error: no Tabler icons in $icons (run scripts/fetch-datasets.sh)" >&2; exit 1; }
work="$(mktemp -d /tmp/toonalgo-batch-bench.XXXXXX)"
mkdir -p "$work/svg"
ls "$icons" | grep '\.svg$' | sort | awk 'NR % 25 == 1' | head -n 200 | while read -r f; do cp "$icons/$f" "$work/svg/"; done
# Preparation (not measured): the scans, and the shot's 48 frames inbetweened between two keys.
cat >"$work/prepare.json" <<'EOF'
{"stages": [{"name": "draw", "command": "render", "inputs": "svg/*.svg", "output": "png/{stem}.png", "args": ["--scale", "6"]}]}
EOF
"$toonalgo" batch "$work/prepare.json" --run local >/dev/null
"$toonalgo" inbetween "$here/samples/keys/arm_a.json" "$here/samples/keys/arm_b.json" -o "$work/shots/arm" --frames 48 >/dev/null
echo "drawings: $(ls "$work/png" | wc -l), shot frames: $(ls "$work/shots/arm"/inbetween_*.json | wc -l)"
cat >"$work/plan.json" <<'EOF'
{"stages": [
  {"name": "vec", "command": "vectorize", "inputs": "png/*.png", "output": "vec/{stem}.svg"},
  {"name": "calm", "command": "denoise", "inputs": "shots/*", "each": "folder", "files": "inbetween_*.json", "output": "calm/{stem}"}
]}
EOF
backends="local"
sinfo -h >/dev/null 2>&1 && backends="local slurm"
for backend in $backends; do
    for r in $(seq "$repeats"); do
        rm -rf "$work/vec" "$work/calm" "$work/plan.batch"
        "$toonalgo" batch "$work/plan.json" --run "$backend" >/dev/null
        python3 - "$work/plan.batch/summary.json" "$backend" "$r" <<'EOF'
import json, sys, statistics
s = json.load(open(sys.argv[1]))
st = {x["name"]: x for x in s["stages"]}
vec = [u for u in s["units"] if u["unit"].startswith("vec/")]
cal = [u for u in s["units"] if u["unit"].startswith("calm/")]
print(f"{sys.argv[2]:5s} run {sys.argv[3]}: wall {s['wall_seconds']:.1f} s; done {s['counts']['done']}, failed {s['counts']['failed']}; "
      f"vec: {len(vec)} units, CPU {st['vec']['unit_cpu_seconds']:.1f} s (median {statistics.median(u['cpu_seconds'] for u in vec):.3f} s, "
      f"max {max(u['cpu_seconds'] for u in vec):.3f} s); calm: 48 frames, CPU {st['calm']['unit_cpu_seconds']:.1f} s, wall {cal[0]['seconds']:.1f} s")
EOF
    done
done
cp "$work/plan.batch/summary.html" "$work/summary.html"
echo "last summary: $work/summary.html"
