#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer (the debug-asan preset,
# -O1; no benchmarks, no Python module: Krita cannot load an ASan-built module). Any report fails it.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/install-deps.sh >/dev/null
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
start=$(date +%s)
cmake --preset debug-asan >/dev/null
cmake --build --preset debug-asan
built=$(date +%s)
ctest --preset debug-asan -j2 -E "^test_batch$"  # batch only re-runs the commands tested here; its Slurm run is not about memory
echo "sanitizer suite: build $((built - start)) s, tests $(( $(date +%s) - built )) s"
