#!/usr/bin/env bash
# HIL soak (docs/hil.md, "Soak"): the controller FMU (proposed law) against the
# project's hand emulator running the plant FMU, in lockstep (the emulated hand
# waits for the torques of a set before it steps the plant and sends the next
# one), for HAND_S seconds of hand time (default one hour). Lockstep is paced by
# the hand's 3 ms timer, so it runs at real time at best: one hour of hand time
# takes at least an hour. WALL_S caps the wall time (SIGTERM to the runner: the
# safe stop, and the report says how far it got).
#
# Every SAMPLE_S seconds the runner's and the emulator's resident memory are
# sampled (/proc/PID/status VmRSS) into $OUT/rss.csv; the summary gives the
# growth over the last half of the run, the missed periods (the runner's
# watchdog estimate) and the emulator's lockstep timeouts.
#
#   scripts/soak-hil.sh                    # one hour of hand time
#   HAND_S=300 scripts/soak-hil.sh         # five minutes
#
# Environment: HAND_S (3600), WALL_S (HAND_S * 2), SAMPLE_S (10), EMU_RT_PRIORITY
# (0: the emulator under SCHED_FIFO at this priority), RUNNER_ARGS (e.g.
# "--realtime"), GRASP_RUNNER
# (default target/release/grasp-runner, built if missing), FMU_DIR (target/fmu),
# OUT (target/soak-hil).
set -euo pipefail
cd "$(dirname "$0")/.."
REPO=$PWD
HAND_S=${HAND_S:-3600}
WALL_S=${WALL_S:-$((HAND_S * 2))}
SAMPLE_S=${SAMPLE_S:-10}
FMU_DIR=${FMU_DIR:-$REPO/target/fmu}
OUT=${OUT:-$REPO/target/soak-hil}
PY=${PYTHON:-$REPO/.venv/bin/python}
PORT=${PORT:-$((34000 + $$ % 2000 * 4))}
EMU_RT_PRIORITY=${EMU_RT_PRIORITY:-0}
RUNNER_ARGS=${RUNNER_ARGS:-}
CHRT=()
[[ "$EMU_RT_PRIORITY" != 0 ]] && CHRT=(chrt -f "$EMU_RT_PRIORITY")
if [[ -z "${GRASP_RUNNER:-}" ]]; then
    cargo build -q --release -p grasp-runner --bin grasp-runner
    GRASP_RUNNER=$REPO/target/release/grasp-runner
fi
mkdir -p "$OUT"
cp "$FMU_DIR/BlindGraspController.fmu" "$FMU_DIR/HandObjectPlant.fmu" "$OUT/"
MAP=$REPO/examples/hil/paper_sim_joint_map.toml

EMU_PID= RUN_PID=
cleanup() {
    [[ -n "$RUN_PID" ]] && kill "$RUN_PID" 2>/dev/null
    [[ -n "$EMU_PID" ]] && kill "$EMU_PID" 2>/dev/null
    wait 2>/dev/null || true
}
trap cleanup EXIT

# the frame log is kept to its last 2000 frames in memory (the safe-stop check)
"${CHRT[@]}" "$PY" tests/hil/emulator.py --port "$PORT" --model plant-fmu --plant-fmu "$OUT/HandObjectPlant.fmu" \
    --scenario paper-sim --joint-map "$MAP" --lockstep --exit-after-safe-stop --keep-log 2000 \
    --max-seconds $((WALL_S + 120)) >"$OUT/emu.jsonl" 2>"$OUT/emu.err" &
EMU_PID=$!
for _ in $(seq 600); do
    grep -q '"ready"' "$OUT/emu.jsonl" 2>/dev/null && break
    kill -0 "$EMU_PID" 2>/dev/null || { cat "$OUT/emu.err" >&2; exit 1; }
    sleep 0.1
done

# --solver-ok any: a soak measures the loop, not the grasp (the report gives the
# stop reason; the law's status codes are in the FMU's outputs)
"$GRASP_RUNNER" hil --bus "udp:$PORT" --controller "$OUT/BlindGraspController.fmu" --joint-map "$MAP" \
    --scenario paper-sim --law proposed --set epsilon=1.5 --set joint_limit_tolerance=-1 \
    --solver-ok any --periods-timeout 50 --reply-timeout-ms 1000 --duration "$HAND_S" $RUNNER_ARGS \
    >"$OUT/report.json" 2>"$OUT/runner.err" &
RUN_PID=$!

rss() { awk '/^VmRSS/ {print $2}' "/proc/$1/status" 2>/dev/null || echo ""; }
echo "wall_s,runner_rss_kb,emulator_rss_kb" >"$OUT/rss.csv"
start=$(date +%s)
while kill -0 "$RUN_PID" 2>/dev/null; do
    now=$(date +%s)
    echo "$((now - start)),$(rss "$RUN_PID"),$(rss "$EMU_PID")" >>"$OUT/rss.csv"
    if (( now - start >= WALL_S )); then
        echo "soak-hil: wall-time cap $WALL_S s reached: SIGTERM to the runner" >&2
        kill -TERM "$RUN_PID"
        break
    fi
    sleep "$SAMPLE_S"
done
rc=0
wait "$RUN_PID" || rc=$?
RUN_PID=
wait "$EMU_PID" || true
EMU_PID=
end=$(date +%s)

"$PY" - "$OUT" "$rc" "$((end - start))" <<'EOF'
import csv, json, sys
from pathlib import Path
out, rc, wall = Path(sys.argv[1]), sys.argv[2], int(sys.argv[3])
lines = [l for l in (out / "report.json").read_text().splitlines() if l.startswith("{")]
r = json.loads(lines[-1]) if lines else {}
emu = next((json.loads(l)["summary"] for l in reversed((out / "emu.jsonl").read_text().splitlines())
            if '"summary"' in l), {})
rows = [row for row in csv.DictReader((out / "rss.csv").open()) if row["runner_rss_kb"]]
def growth(col):
    v = [(int(x["wall_s"]), int(x[col])) for x in rows if x[col]]
    if len(v) < 2:
        return "-"
    mid = next(x for x in v if x[0] >= v[-1][0] / 2)
    return f"{v[0][1] / 1024:.1f} MB at start, {mid[1] / 1024:.1f} MB at {mid[0]} s, {v[-1][1] / 1024:.1f} MB at {v[-1][0]} s: " \
           f"{(v[-1][1] - mid[1]) / 1024:+.2f} MB over the last half"
l = r.get("latency_us", {})
print(f"wall time {wall} s, exit {rc}, runner cycles {r.get('cycles')} / emulator position sets {emu.get('cycles')}")
print(f"stop {r.get('stop_reason')}, cycles {r.get('cycles')}, hand time {r.get('hand_time_s', 0):.1f} s, "
      f"missed periods {r.get('missed_cycles')}, lockstep timeouts {emu.get('lockstep_timeouts')}, "
      f"safe stop complete {r.get('safe_stop_complete')} (observed by the hand: {emu.get('safe_stop_observed')})")
print(f"latency p50 {l.get('p50', 0):.0f} us, p99 {l.get('p99', 0):.0f} us, max {l.get('max', 0):.0f} us")
print(f"runner RSS: {growth('runner_rss_kb')}")
print(f"emulator RSS: {growth('emulator_rss_kb')}")
m = emu.get("model") or {}
print(f"emulator model at the end: {json.dumps(m)[:400]}")
EOF
