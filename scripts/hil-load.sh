#!/usr/bin/env bash
# HIL on a loaded machine (docs/hil.md, "HIL under load").
#
# The HIL loop (controller FMU, proposed law) against the project's hand emulator
# on the loopback UDP bus, the hand on its own timer (not lockstep: a real hand),
# for HAND_S seconds of hand time with every core busy: stress-ng (CPU workers on
# every core plus a memory worker touching VM_BYTES) is started before and stopped
# after each run by this script. Once without and once with `--realtime`
# (SCHED_FIFO at RT_PRIORITY, mlockall). Then the safe stop under the same load:
# the emulated hand stops sending positions mid-run and the time from its last
# position frame to the zero torques (and SET_PERIOD(0)) it receives is measured
# on the emulator's clock, against the watchdog deadline.
#
# The emulator stands in for the hand's hardware clock, so it runs under
# SCHED_FIFO (EMU_RT_PRIORITY, 0 = normal scheduling) in both configurations:
# what changes between the rows is the runner alone.
#
#   scripts/hil-load.sh                   # 600 s of hand time per configuration
#   HAND_S=60 scripts/hil-load.sh         # a quick look
#
# Environment: HAND_S (600), SAFE_STOP_RUNS (3 per configuration), RT_PRIORITY (80),
# EMU_RT_PRIORITY (70), VM_BYTES (512M), GRASP_RUNNER (default target/release/
# grasp-runner, built if missing), FMU_DIR (target/fmu), OUT (target/hil-load).
# Needs stress-ng (Debian: apt-get install stress-ng) and the project's .venv.
set -euo pipefail
cd "$(dirname "$0")/.."
REPO=$PWD
HAND_S=${HAND_S:-600}
SAFE_STOP_RUNS=${SAFE_STOP_RUNS:-3}
RT_PRIORITY=${RT_PRIORITY:-80}
EMU_RT_PRIORITY=${EMU_RT_PRIORITY:-70}
VM_BYTES=${VM_BYTES:-512M}
FMU_DIR=${FMU_DIR:-$REPO/target/fmu}
OUT=${OUT:-$REPO/target/hil-load}
PY=${PYTHON:-$REPO/.venv/bin/python}
PORT=${PORT:-$((30000 + $$ % 2000 * 4))}
command -v stress-ng >/dev/null || { echo "hil-load: needs stress-ng (apt-get install stress-ng)" >&2; exit 1; }
if [[ -z "${GRASP_RUNNER:-}" ]]; then
    cargo build -q --release -p grasp-runner --bin grasp-runner
    GRASP_RUNNER=$REPO/target/release/grasp-runner
fi
mkdir -p "$OUT"
# private copies: a concurrent `cargo xtask fmu` must not swap the FMUs mid-run
cp "$FMU_DIR/BlindGraspController.fmu" "$FMU_DIR/HandObjectPlant.fmu" "$OUT/"
CTRL=$OUT/BlindGraspController.fmu PLANT=$OUT/HandObjectPlant.fmu
MAP=$REPO/examples/hil/paper_sim_joint_map.toml
NCPU=$(nproc)

STRESS_PID= EMU_PID=
cleanup() {
    [[ -n "$STRESS_PID" ]] && kill "$STRESS_PID" 2>/dev/null && wait "$STRESS_PID" 2>/dev/null
    [[ -n "$EMU_PID" ]] && kill "$EMU_PID" 2>/dev/null && wait "$EMU_PID" 2>/dev/null
    STRESS_PID= EMU_PID=
    return 0
}
trap cleanup EXIT

start_stress() {
    stress-ng --cpu "$NCPU" --vm 1 --vm-bytes "$VM_BYTES" --vm-keep --timeout 0 --quiet &
    STRESS_PID=$!
    sleep 2
}

stop_stress() {
    kill "$STRESS_PID" 2>/dev/null || true
    wait "$STRESS_PID" 2>/dev/null || true
    STRESS_PID=
}

# start_emulator NAME EXTRA_ARGS...: starts it and waits for its ready line
start_emulator() {
    local name=$1; shift
    local chrt=()
    [[ "$EMU_RT_PRIORITY" != 0 ]] && chrt=(chrt -f "$EMU_RT_PRIORITY")
    "${chrt[@]}" "$PY" tests/hil/emulator.py --port "$PORT" --model plant-fmu --plant-fmu "$PLANT" \
        --scenario paper-sim --joint-map "$MAP" --freeze-model --exit-after-safe-stop --keep-log 2000 \
        --max-seconds $((HAND_S + 120)) "$@" >"$OUT/$name.emu.jsonl" 2>"$OUT/$name.emu.err" &
    EMU_PID=$!
    for _ in $(seq 600); do
        grep -q '"ready"' "$OUT/$name.emu.jsonl" 2>/dev/null && return 0
        kill -0 "$EMU_PID" 2>/dev/null || { cat "$OUT/$name.emu.err" >&2; exit 1; }
        sleep 0.1
    done
    echo "hil-load: emulator not ready" >&2; exit 1
}

wait_emulator() {
    wait "$EMU_PID" 2>/dev/null || true
    EMU_PID=
}

# run_runner NAME ARGS...: the runner's JSON report goes to $OUT/NAME.json
run_runner() {
    local name=$1; shift
    local rc=0
    "$GRASP_RUNNER" hil --bus "udp:$PORT" --controller "$CTRL" --joint-map "$MAP" --scenario paper-sim \
        --law proposed --set epsilon=1.5 --set joint_limit_tolerance=-1 --reply-timeout-ms 1000 \
        "$@" >"$OUT/$name.json" 2>"$OUT/$name.err" || rc=$?
    echo "$rc" >"$OUT/$name.rc"
}

modes=(plain realtime)
rt_args() { [[ $1 == realtime ]] && echo "--realtime --rt-priority $RT_PRIORITY" || true; }

echo "hil-load: $HAND_S s of hand time per configuration, stress-ng --cpu $NCPU --vm 1 --vm-bytes $VM_BYTES," \
     "emulator SCHED_FIFO $EMU_RT_PRIORITY, runner $GRASP_RUNNER" >&2
for mode in "${modes[@]}"; do
    start_stress
    start_emulator "load-$mode"
    # a loose watchdog (50 periods): a missed period is counted, the run goes on
    # shellcheck disable=SC2046
    run_runner "load-$mode" --duration "$HAND_S" --periods-timeout 50 $(rt_args "$mode")
    stop_stress
    wait_emulator
done

for mode in "${modes[@]}"; do
    for i in $(seq "$SAFE_STOP_RUNS"); do
        start_stress
        # positions stop at cycle 1000 (3 s); the runner's watchdog is 10 periods = 30 ms
        start_emulator "stop-$mode-$i" --stop-feedback-at-cycle 1000 --log "$OUT/stop-$mode-$i.frames.jsonl"
        # shellcheck disable=SC2046
        run_runner "stop-$mode-$i" --periods-timeout 10 $(rt_args "$mode")
        stop_stress
        wait_emulator
    done
done

"$PY" - "$OUT" "$HAND_S" "$SAFE_STOP_RUNS" <<'EOF'
import json, sys
from pathlib import Path
out, hand_s, n_stop = Path(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])

def report(name):
    lines = [l for l in (out / f"{name}.json").read_text().splitlines() if l.startswith("{")]
    return json.loads(lines[-1]) if lines else {}

print(f"| `grasp-runner hil` | hand time | cycles | missed periods | latency p50 | p99 | max | FMU tick p50 | p99 | stop |")
print("|---|---|---|---|---|---|---|---|---|---|")
for mode in ("plain", "realtime"):
    r = report(f"load-{mode}")
    rc = (out / f"load-{mode}.rc").read_text().strip()
    if not r:
        print(f"| {mode} | (no report, exit {rc}: {(out / f'load-{mode}.err').read_text()[-300:]!r}) |")
        continue
    l, t = r["latency_us"], r["tick_us"]
    label = "default" if mode == "plain" else "`--realtime`"
    print(f"| {label} | {r['hand_time_s']:.0f} s | {r['cycles']} | {r['missed_cycles']} | {l['p50']:.0f} µs | "
          f"{l['p99']:.0f} µs | {l['max']:.0f} µs | {t['p50']:.0f} µs | {t['p99']:.0f} µs | {r['stop_reason']} (exit {rc}) |")
print()
print("| safe stop under load | watchdog deadline | silence when tripped (runner) | last position tx -> all-zero torques rx | -> SET_PERIOD(0) rx | stop |")
print("|---|---|---|---|---|---|")
for mode in ("plain", "realtime"):
    for i in range(1, n_stop + 1):
        name = f"stop-{mode}-{i}"
        r = report(name)
        frames = [json.loads(l) for l in (out / f"{name}.frames.jsonl").read_text().splitlines() if l.strip()]
        last_pos = max((f["t"] for f in frames if f["dir"] == "tx" and (f["name"] or "").startswith("POSITION")), default=None)
        zero_t, zeroed, period0 = None, set(), None
        for f in frames:
            if last_pos is None or f["t"] < last_pos or f["dir"] != "rx" or not f["name"]:
                continue
            if f["name"].startswith("SET_TORQUE") and f["signals"] and all(v == 0 for v in f["signals"].values()):
                zeroed.add(f["name"])
                if len(zeroed) == 4 and zero_t is None:
                    zero_t = f["t"]
            if f["name"] == "SET_PERIOD" and f["signals"] and all(v == 0 for v in f["signals"].values()) and period0 is None:
                period0 = f["t"]
        ms = lambda t: "-" if t is None or last_pos is None else f"{(t - last_pos) * 1e3:.1f} ms"
        label = "default" if mode == "plain" else "`--realtime`"
        print(f"| {label} #{i} | {r.get('watchdog_timeout_ms', 0):.0f} ms | {r.get('tripped_after_ms') or 0:.1f} ms | "
              f"{ms(zero_t)} | {ms(period0)} | {r.get('stop_reason')} |")
EOF
