#!/usr/bin/env bash
# valgrind's leak check over load-instantiate-initialise-terminate-free-unload
# cycles of every FMU library (FMI 3.0 and 2.0 builds), through the dlopen/dlclose
# tests of the FMU crates (`tests/load_unload.rs`) with a few cycles. Prints each
# library's HEAP SUMMARY / LEAK SUMMARY and fails if any block is definitely or
# indirectly lost, or valgrind reports an error (an invalid read or free).
#   scripts/valgrind-load.sh            # 3 cycles each
#   CYCLES=10 scripts/valgrind-load.sh
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
command -v valgrind >/dev/null || { echo "valgrind-load.sh: valgrind not found (apt-get install valgrind)" >&2; exit 1; }
CYCLES="${CYCLES:-3}"
pkgs=(clocked-gain-fmu blind-grasp-controller-fmu hand-object-plant-fmu blind-grasp-controller-fmi2 hand-object-plant-fmi2)
cargo build "${pkgs[@]/#/-p}" >/dev/null
fail=0
for p in "${pkgs[@]}"; do
    exe="$(cargo test -p "$p" --test load_unload --no-run --message-format=json 2>/dev/null \
        | python3 -c 'import json,sys
for l in sys.stdin:
    m=json.loads(l)
    if m.get("reason")=="compiler-artifact" and m.get("executable") and m["target"]["name"]=="load_unload": print(m["executable"])')"
    log="$(mktemp)"
    LOAD_CYCLES="$CYCLES" LOAD_WARMUP=0 valgrind --leak-check=full --show-leak-kinds=definite,indirect \
        --errors-for-leak-kinds=definite,indirect --keep-debuginfo=yes --error-exitcode=99 \
        "$exe" --test-threads=1 >"$log" 2>&1 || fail=1
    echo "== $p ($CYCLES cycles)"
    grep -E "in use at exit|definitely lost|indirectly lost|possibly lost|still reachable|ERROR SUMMARY" "$log" | sed 's/^==[0-9]*== */   /'
    rm -f "$log"
done
exit "$fail"
