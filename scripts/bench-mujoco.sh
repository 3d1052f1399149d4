#!/usr/bin/env bash
# The plant beside MuJoCo, measured in one run on this machine (not part of
# scripts/test.sh): the 15 s paper scenario under the holding controller
# (plant/examples/paper_hold.rs, bonded and compliant contacts) and MuJoCo holding
# the same box with three fingers (scripts/bench_mujoco.py). Prints the medians and
# the ratios and writes out/bench/mujoco.png. MuJoCo runs in its own venv,
# .venv-mujoco, from the pinned requirements-mujoco.txt. REPS (default 5).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
REPS="${REPS:-5}"
VENV="$ROOT/.venv-mujoco"
want="$(sha256sum requirements-mujoco.txt | cut -d' ' -f1)"
if [ ! -x "$VENV/bin/python" ] || [ "$(cat "$VENV/.requirements.sha256" 2>/dev/null)" != "$want" ]; then
    rm -rf "$VENV"
    python3 -m venv "$VENV"
    "$VENV/bin/pip" install -q -r requirements-mujoco.txt
    echo "$want" > "$VENV/.requirements.sha256"
fi
cargo build --release --quiet -p hand-object-plant --example paper_hold
median() { sed -n 's/.*over [0-9]* runs: median \([0-9.]*\) ms.*/\1/p'; }
bonded=$(PAPER_HOLD_BONDED=1 PAPER_HOLD_REPS="$REPS" target/release/examples/paper_hold | tee /dev/stderr | median)
compliant=$(PAPER_HOLD_REPS="$REPS" target/release/examples/paper_hold | tee /dev/stderr | median)
mkdir -p out/bench
"$VENV/bin/python" scripts/bench_mujoco.py --reps "$REPS" --plant-bonded-ms "$bonded" \
    --plant-compliant-ms "$compliant" --figure out/bench/mujoco.png
