#!/usr/bin/env bash
# Installs what is missing, builds the CI preset (warnings as errors) and runs the whole test suite.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
cd "$root"
cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci -j2
