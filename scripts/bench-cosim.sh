#!/usr/bin/env bash
# The 15 s paper co-simulation through both FMUs against the same loop linked as
# libraries (not part of scripts/test.sh; docs/performance.md, "The co-simulation
# through both FMUs"). Builds what is missing (the release runner, the
# `paper_linked` example, the x86_64-linux FMUs), then runs PAIRS (default 21)
# interleaved pairs, each pair in a random order:
#
#   cosim   GRASP_RUNNER_FMU_CACHE=DIR grasp-runner run --law 2
#           --friction-enforced false --t-end 15 --set joint_limit_tolerance=-1
#           --out none            (the proposed law, bonded: the paper job's run)
#   linked  paper_linked 2 1      (one 15 s run, the same law and contacts)
#
# Two figures per side and pair:
#   whole   the whole process, fork to exit (wall, from this script's clock): the
#           runner's includes the process start, the FMU import from the cache,
#           instantiation, set-up, the loop and the summary; the example's
#           includes its process start and its own set-up;
#   loop    what each prints: the runner's "N ticks in X s wall" (the loop, from
#           the first tick to fmi3Terminate, the summary's rows included) and the
#           example's "X s" of its run (scenario and controller built, then the
#           loop).
# Prints the medians of each and the median of the per-pair ratios cosim/linked.
#
# With CACHES=1 it times nothing: it runs each side once under valgrind's
# cachegrind (a simulation of the caches and the branch predictor; the same
# counts on a busy machine) and prints instructions, L1 misses and mispredicted
# branches of both and their ratios (docs/performance.md, "Why the wall clock's
# ratio stays above the instructions' ratio"). Needs valgrind.
#
#   scripts/bench-cosim.sh                 # 21 pairs
#   PAIRS=41 scripts/bench-cosim.sh
#   CACHES=1 scripts/bench-cosim.sh        # the cache simulation of one run each
#   RUNNER=... LINKED=... FMU_DIR=... scripts/bench-cosim.sh   # other builds
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
TARGET="${CARGO_TARGET_DIR:-$ROOT/target}"
PAIRS="${PAIRS:-21}"
RUNNER="${RUNNER:-$TARGET/release/grasp-runner}"
LINKED="${LINKED:-$TARGET/release/examples/paper_linked}"
FMU_DIR="${FMU_DIR:-$TARGET/fmu}"

if [[ ! -x "$RUNNER" || ! -x "$LINKED" ]]; then
    cargo build --release -p grasp-runner --bin grasp-runner
    cargo build --release -p grasp-examples --example paper_linked
fi
if [[ ! -f "$FMU_DIR/BlindGraspController.fmu" || ! -f "$FMU_DIR/HandObjectPlant.fmu" ]]; then
    cargo xtask fmu --platforms x86_64-linux
fi

CACHE="$(mktemp -d)"
LOG="$(mktemp)"
trap 'rm -rf "$CACHE" "$LOG"' EXIT
COSIM=("$RUNNER" run
    --controller "$FMU_DIR/BlindGraspController.fmu" --plant "$FMU_DIR/HandObjectPlant.fmu"
    --law 2 --friction-enforced false --t-end 15 --set joint_limit_tolerance=-1 --out none)
cosim() { GRASP_RUNNER_FMU_CACHE="$CACHE" "${COSIM[@]}"; }
linked() { "$LINKED" 2 1; }

if [[ ${CACHES:-0} == 1 ]]; then
    command -v valgrind >/dev/null || { echo "CACHES=1 needs valgrind" >&2; exit 1; }
    cosim >/dev/null   # fills the FMU cache (not simulated)
    sim() {
        local side=$1
        shift
        valgrind --tool=cachegrind --cache-sim=yes --branch-sim=yes \
            --cachegrind-out-file=/dev/null "$@" >/dev/null 2>"$LOG.$side" ||
            { echo "$side failed under cachegrind:" >&2; cat "$LOG.$side" >&2; exit 1; }
    }
    GRASP_RUNNER_FMU_CACHE="$CACHE" sim cosim "${COSIM[@]}"
    sim linked "$LINKED" 2 1
    python3 - "$LOG.cosim" "$LOG.linked" <<'PY'
import re, sys
def counts(path):
    text = open(path).read()
    def grab(label):
        pattern = r"\s+".join(map(re.escape, label.split()))
        m = re.search(r"==\d+==\s+" + pattern + r":\s+([\d,]+)", text)
        if not m:
            sys.exit(f"no {label!r} in the cachegrind output {path}")
        return int(m.group(1).replace(",", ""))
    return {"instructions": grab("I refs"), "L1 instruction misses": grab("I1  misses"),
            "L1 data misses (read + write)": grab("D1  misses"),
            "conditional + indirect branches": grab("Branches"),
            "mispredicted branches": grab("Mispredicts")}
c, l = counts(sys.argv[1]), counts(sys.argv[2])
print(f"{'':34s} {'co-simulation':>15s} {'paper_linked':>15s} {'ratio':>7s}")
for k in c:
    print(f"{k:34s} {c[k]:15,d} {l[k]:15,d} {c[k] / l[k]:7.3f}")
PY
    rm -f "$LOG.cosim" "$LOG.linked"
    exit 0
fi

# seconds since the epoch, nanosecond resolution
now() { date +%s.%N; }
# one timed run of $1: "<whole> <loop>" (seconds)
timed() {
    local t0 t1 loop
    t0=$(now)
    "$1" >"$LOG" 2>&1
    t1=$(now)
    if [[ $1 == cosim ]]; then
        loop=$(sed -n 's/^[0-9]* ticks in \([0-9.]*\) s wall.*/\1/p' "$LOG")
    else
        loop=$(sed -n 's/^\([0-9.]*\) s  .*/\1/p' "$LOG" | head -1)
    fi
    [[ -n $loop ]] || { echo "no time in the output of $1:" >&2; cat "$LOG" >&2; exit 1; }
    echo "$(echo "$t1 - $t0" | bc -l) $loop"
}

# warm-up: fills the FMU cache and the page cache (not counted)
cosim >/dev/null
linked >/dev/null

echo "pair  cosim whole/loop (s)   linked whole/loop (s)   ratio whole/loop"
ROWS=()
for ((i = 1; i <= PAIRS; i++)); do
    if ((RANDOM % 2)); then
        c=$(timed cosim); l=$(timed linked)
    else
        l=$(timed linked); c=$(timed cosim)
    fi
    read -r cw cl <<<"$c"
    read -r lw ll <<<"$l"
    ROWS+=("$cw $cl $lw $ll")
    printf '%4d  %.4f / %.4f        %.4f / %.4f         %.3f / %.3f\n' "$i" "$cw" "$cl" "$lw" "$ll" \
        "$(echo "$cw / $lw" | bc -l)" "$(echo "$cl / $ll" | bc -l)"
done

printf '%s\n' "${ROWS[@]}" | python3 -c '
import statistics as s, sys
r = [tuple(map(float, l.split())) for l in sys.stdin if l.strip()]
m = lambda i: s.median(x[i] for x in r)
print(f"\n{len(r)} pairs, medians:")
print(f"  co-simulation through both FMUs (--out none), whole process: {m(0)*1e3:.1f} ms, its loop: {m(1)*1e3:.1f} ms")
print(f"  paper_linked (1 run), whole process:                         {m(2)*1e3:.1f} ms, its run: {m(3)*1e3:.1f} ms")
print(f"  median of the per-pair ratios, whole process: {s.median(x[0]/x[2] for x in r):.3f}x, loop: {s.median(x[1]/x[3] for x in r):.3f}x")
'
