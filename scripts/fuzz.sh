#!/usr/bin/env bash
# Fuzzes one reader (or all) with libFuzzer under ASan + UBSan (manuals/reliability.md).
#   bash scripts/fuzz.sh TARGET SECONDS [-- libFuzzer options]     TARGET: json_graph svg scap pli tpl tnz kra kra_tiles edits hybrid png, or all
# Builds the `fuzz` preset (clang) if needed, seeds the corpus from tests/data/, samples/ and ../shared/data/,
# keeps the grown corpus in build/fuzz/corpus/TARGET/ between runs, and puts any crashing input in
# build/fuzz/artifacts/TARGET/. Prints libFuzzer's final stats; exits non-zero when a crash, leak, timeout
# or out-of-memory was found.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
targets=(json_graph svg scap pli tpl tnz kra kra_tiles edits hybrid png)
[ $# -ge 2 ] || { echo "usage: bash scripts/fuzz.sh TARGET|all SECONDS [-- libFuzzer options]" >&2; exit 2; }
target=$1 seconds=$2
shift 2
[ "${1:-}" = "--" ] && shift
extra=("$@")
if [ "$target" = all ]; then
    status=0
    for t in "${targets[@]}"; do bash "$0" "$t" "$seconds" -- "${extra[@]}" || status=1; done
    exit $status
fi
[[ " ${targets[*]} " == *" $target "* ]] || { echo "fuzz.sh: unknown target '$target' (${targets[*]})" >&2; exit 2; }

# clang and its sanitizer/fuzzer runtime are Debian packages.
missing=()
for p in clang libclang-rt-14-dev; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
    $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
bash "$root/scripts/install-deps.sh" >/dev/null

cd "$root"
[ -f build/fuzz/CMakeCache.txt ] || cmake --preset fuzz >/dev/null
cmake --build build/fuzz --target "fuzz_$target" -- -j2 >/dev/null

corpus=build/fuzz/corpus/$target seeds=build/fuzz/seeds/$target artifacts=build/fuzz/artifacts/$target
mkdir -p "$corpus" "$seeds" "$artifacts"
shared="$root/../shared/data"
find_seeds() { find tests/data samples ${shared:+$( [ -d "$shared" ] && echo "$shared")} -type f \( "$@" \) -size -2M 2>/dev/null; }
case $target in
    json_graph) find_seeds -name '*.json' ! -path '*/edits/*' ;;
    edits)      find_seeds -path '*/edits/*.json' ;;
    svg)        find_seeds -name '*.svg' ;;
    scap)       find_seeds -name '*.scap' ;;
    pli)        find_seeds -name '*.pli' ;;
    tpl)        find_seeds -name '*.tpl' ;;
    tnz)        find_seeds -name '*.tnz' ;;
    kra)        find_seeds -name '*.kra' ;;
    kra_tiles)  find_seeds -name '*.kra' ;;
    hybrid)     find_seeds -name '*.hybrid' ;;
    png)        find_seeds -name "*.png" -size -200k ;;
esac | while read -r f; do
    if [ "$target" = kra_tiles ]; then  # the layer entries inside the documents, behind a shape byte
        python3 - "$f" "$seeds" <<'PY'
import hashlib, sys, zipfile
try:  # the bad documents among the test data (damaged on purpose) give what they can
    with zipfile.ZipFile(sys.argv[1]) as z:
        for n in z.namelist():
            try:
                b = z.read(n)
            except Exception:  # a damaged entry (bad header, deflate error): skip it
                continue
            if b.startswith(b"VERSION 2"):
                data = bytes([0x2a]) + b
                open(f"{sys.argv[2]}/{hashlib.sha1(data).hexdigest()}", "wb").write(data)
except Exception:
    pass
PY
    else
        cp "$f" "$seeds/$(sha1sum "$f" | cut -c1-40)"
    fi
done

dict=()
[ -f "fuzz/dict/$target.dict" ] && dict=(-dict="fuzz/dict/$target.dict")
echo "fuzzing $target for $seconds s (corpus $corpus, $(ls "$seeds" | wc -l) seeds)"
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
log=build/fuzz/$target.log
set +e
"build/fuzz/fuzz/fuzz_$target" "$corpus" "$seeds" "${dict[@]}" -max_total_time="$seconds" -rss_limit_mb=2560 -malloc_limit_mb=2048 \
    -timeout=20 -max_len=262144 -print_final_stats=1 -artifact_prefix="$artifacts/" "${extra[@]}" >"$log" 2>&1
status=$?
set -e
grep -E "^(stat::|#[0-9]+.*DONE)|cov: " "$log" | tail -n 12
if [ $status -ne 0 ]; then
    echo "fuzz.sh: $target found a problem (exit $status); the input is in $artifacts/, the report in $log:" >&2
    grep -m1 -E "ERROR|runtime error|==[0-9]+==" "$log" >&2 || tail -n 5 "$log" >&2
fi
exit $status
