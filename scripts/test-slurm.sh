#!/usr/bin/env bash
# The batch tests on a real Slurm: installs slurm-wlm and munge if missing, starts a one-node cluster
# (scripts/slurm-cluster.sh), runs test_batch with TOONALGO_REQUIRE_SLURM=1 (so it cannot skip the Slurm
# case), and stops the daemons it started, whatever happens. Run after scripts/test.sh (CI: .ci/run).
# Skips with a message, exit 0, only when the daemons cannot start here (no root, or they do not come up).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh" --with-slurm
cluster="$(mktemp -d /tmp/toonalgo-slurm.XXXXXX)"
trap 'bash "$root/scripts/slurm-cluster.sh" stop "$cluster"' EXIT
if ! bash "$root/scripts/slurm-cluster.sh" start "$cluster" >"$cluster/start.out" 2>&1; then
    echo "SKIP the Slurm batch test: the daemons could not start here:"
    cat "$cluster/start.out"
    tail -n 5 "$cluster/slurmctld.log" "$cluster/slurmd.log" 2>/dev/null || true
    exit 0
fi
export SLURM_CONF="$cluster/slurm.conf"
sinfo
cd "$root"
TOONALGO_REQUIRE_SLURM=1 ctest --preset ci -R '^test_batch$' --timeout 1800
