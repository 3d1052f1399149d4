#!/usr/bin/env bash
# Co-simulation soak (docs/runner.md, "Resume in another process"): SIM_S seconds
# of co-simulated time (default one hour, 1.2 million ticks) through both FMUs
# with the Rust runner (the proposed law on the paper hold, `--out none`), and
# the same run split in four processes chained by --save-state/--resume.
#
# 1. The uninterrupted run, its resident memory sampled every SAMPLE_S seconds
#    (/proc/PID/status VmRSS) into $OUT/rss.csv; it saves both FMU states at the
#    last tick t = SIM_S (`--save-state $OUT/whole --at SIM_S`), and a resume from
#    them records that last row ($OUT/whole-last.csv).
# 2. Four processes: 0 -> SIM_S/4 -> SIM_S/2 -> 3 SIM_S/4 -> SIM_S, each resuming
#    from the previous one's states and saving at its end; a resume from the last
#    records the last row ($OUT/split-last.csv).
# 3. The states at t = SIM_S (both FMUs) and the last rows of the two must be
#    bit-identical; the summary states the memory growth over the last half of
#    the uninterrupted run. Exit status 1 if anything differs.
#
#   scripts/soak-cosim.sh                 # one hour of co-simulated time
#   SIM_S=60 scripts/soak-cosim.sh        # a minute
#
# Environment: SIM_S (3600; a multiple of 4 x 0.003 s), SAMPLE_S (1),
# GRASP_RUNNER (default target/release/grasp-runner, built if missing), FMU_DIR
# (target/fmu), OUT (target/soak-cosim).
set -euo pipefail
cd "$(dirname "$0")/.."
REPO=$PWD
SIM_S=${SIM_S:-3600}
SAMPLE_S=${SAMPLE_S:-1}
FMU_DIR=${FMU_DIR:-$REPO/target/fmu}
OUT=${OUT:-$REPO/target/soak-cosim}
if [[ -z "${GRASP_RUNNER:-}" ]]; then
    cargo build -q --release -p grasp-runner --bin grasp-runner
    GRASP_RUNNER=$REPO/target/release/grasp-runner
fi
rm -rf "$OUT"
mkdir -p "$OUT/fmu"
# copies: the FMU hashes in the manifests stay fixed while target/fmu is rebuilt
cp "$FMU_DIR/BlindGraspController.fmu" "$FMU_DIR/HandObjectPlant.fmu" "$OUT/fmu/"
ARGS=(run --fmu-dir "$OUT/fmu" --law 2 --set joint_limit_tolerance=-1 --t-end "$SIM_S")
q() { awk -v s="$SIM_S" -v f="$1" 'BEGIN { printf "%.3f", s * f }'; }

echo "== uninterrupted: $SIM_S s of co-simulated time"
t0=$(date +%s.%N)
"$GRASP_RUNNER" "${ARGS[@]}" --out none --save-state "$OUT/whole" --at "$SIM_S" \
    > "$OUT/whole.log" 2>&1 &
pid=$!
echo "wall_s,rss_kb" > "$OUT/rss.csv"
while kill -0 "$pid" 2>/dev/null; do
    rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2>/dev/null || true)
    [[ -n "$rss" ]] && echo "$(awk -v a="$(date +%s.%N)" -v b="$t0" 'BEGIN { printf "%.2f", a - b }'),$rss" >> "$OUT/rss.csv"
    sleep "$SAMPLE_S"
done
status=0
wait "$pid" || status=$?
wall=$(awk -v a="$(date +%s.%N)" -v b="$t0" 'BEGIN { printf "%.1f", a - b }')
cat "$OUT/whole.log"
if [[ $status != 0 ]]; then
    echo "soak-cosim: the uninterrupted run failed (exit $status)" >&2
    exit 1
fi
"$GRASP_RUNNER" "${ARGS[@]}" --resume "$OUT/whole" --out "$OUT/whole-last.csv" > "$OUT/whole-last.log" 2>&1

echo "== split in four processes"
prev=()
for i in 1 2 3 4; do
    at=$(q "$(awk -v i=$i 'BEGIN { print i / 4 }')")
    [[ $i == 4 ]] && at=$SIM_S
    "$GRASP_RUNNER" "${ARGS[@]}" --out none "${prev[@]}" --save-state "$OUT/split$i" --at "$at" \
        > "$OUT/split$i.log" 2>&1 || { cat "$OUT/split$i.log"; exit 1; }
    grep -h "saved the FMU states" "$OUT/split$i.log"
    prev=(--resume "$OUT/split$i")
done
"$GRASP_RUNNER" "${ARGS[@]}" "${prev[@]}" --out "$OUT/split-last.csv" > "$OUT/split-last.log" 2>&1

echo "== results"
same=1
for f in controller.fmustate plant.fmustate; do
    if cmp -s "$OUT/whole/$f" "$OUT/split4/$f"; then
        echo "state at t = $SIM_S s, $f: bit-identical ($(stat -c %s "$OUT/whole/$f") bytes)"
    else
        echo "state at t = $SIM_S s, $f: DIFFERS"; same=0
    fi
done
if cmp -s "$OUT/whole-last.csv" "$OUT/split-last.csv"; then
    echo "last row (t = $SIM_S s): bit-identical"
else
    echo "last row (t = $SIM_S s): DIFFERS"; same=0
fi
awk -F, -v wall="$wall" -v sim="$SIM_S" 'BEGIN { n = 0 } NR > 1 { t[n] = $1; r[n] = $2; n++ }
    END {
        if (n < 2) { print "memory: too few samples"; exit }
        h = 0; while (h < n - 1 && t[h] < t[n - 1] / 2) h++
        max = 0; for (i = 0; i < n; i++) if (r[i] > max) max = r[i]
        printf "uninterrupted run: %s s co-simulated in %s s wall (%.0fx real time)\n", sim, wall, sim / wall
        printf "memory (VmRSS, %d samples): first %.1f MB, at half time %.1f MB, last %.1f MB, max %.1f MB\n",
            n, r[0] / 1024, r[h] / 1024, r[n - 1] / 1024, max / 1024
        printf "growth over the last half: %+.1f kB\n", r[n - 1] - r[h]
    }' "$OUT/rss.csv"
[[ $same == 1 ]] || { echo "soak-cosim: the split run differs" >&2; exit 1; }
