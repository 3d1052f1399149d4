#!/usr/bin/env bash
# The plant beside MuJoCo, measured in one run on this machine (not part of
# scripts/test.sh): the 15 s paper scenario under the holding controller
# (plant/examples/paper_hold.rs, bonded contacts, and compliant contacts with the
# default adaptive trapezoidal Rosenbrock-W method, with RK4 at 24 substeps per period
# and with the linearly implicit ROS2 at 1 ms substeps) and MuJoCo holding
# the same box with three fingers (scripts/bench_mujoco.py). Prints the medians and
# the ratios and writes out/bench/mujoco.png. MuJoCo runs in its own venv,
# .venv-mujoco, from the pinned requirements-mujoco.txt. REPS (default 5).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
REPS="${REPS:-5}"
VENV_DIR=.venv-mujoco REQUIREMENTS=requirements-mujoco.txt VENV_IMPORTS="mujoco, matplotlib" \
    bash scripts/venv.sh
VENV="$ROOT/.venv-mujoco"
cargo build --release --quiet -p hand-object-plant --example paper_hold
median() { sed -n 's/.*over [0-9]* runs: median \([0-9.]*\) ms.*/\1/p'; }
bonded=$(PAPER_HOLD_BONDED=1 PAPER_HOLD_REPS="$REPS" target/release/examples/paper_hold | tee /dev/stderr | median)
trapezoidal=$(PAPER_HOLD_REPS="$REPS" target/release/examples/paper_hold | tee /dev/stderr | median)
compliant=$(PAPER_HOLD_RK4=1 PAPER_HOLD_REPS="$REPS" target/release/examples/paper_hold | tee /dev/stderr | median)
ros2=$(PAPER_HOLD_ROS2=0.001 PAPER_HOLD_REPS="$REPS" target/release/examples/paper_hold | tee /dev/stderr | median)
mkdir -p out/bench
"$VENV/bin/python" scripts/bench_mujoco.py --reps "$REPS" --plant-bonded-ms "$bonded" \
    --plant-compliant-trapezoidal-ms "$trapezoidal" --plant-compliant-ms "$compliant" \
    --plant-compliant-ros2-ms "$ros2" --figure out/bench/mujoco.png
