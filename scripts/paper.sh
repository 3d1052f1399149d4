#!/usr/bin/env bash
# THE main job (README): builds the FMUs and (later) runs the paper scenario.
# Works from any directory; honours CARGO_TARGET_DIR.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# A relative CARGO_TARGET_DIR is taken from the caller's directory, as cargo does.
if [[ -n "${CARGO_TARGET_DIR:-}" ]]; then
    CARGO_TARGET_DIR="$(mkdir -p "$CARGO_TARGET_DIR" && cd "$CARGO_TARGET_DIR" && pwd)"
    export CARGO_TARGET_DIR
fi
cd "$ROOT"

FMU_DIR="${CARGO_TARGET_DIR:-$ROOT/target}/fmu"
export FMU_DIR

# System libraries the build needs (libclang for bindgen), installed on a
# fresh machine when possible; a clear message otherwise.
bash scripts/setup-deps.sh
# The project's venv: fmpy for the studies, and zig (PyPI ziglang and
# cargo-zigbuild), the linker of the Linux and macOS builds of the FMUs.
bash scripts/venv.sh

echo "==> cargo xtask fmu (every platform this machine can build)"
cargo xtask fmu
bash scripts/wheel.sh  # the pip-installable wheel with the FMUs: <target dir>/wheels/

echo
echo "FMUs in $FMU_DIR:"
for f in "$FMU_DIR"/*.fmu; do
    [[ -e "$f" ]] || { echo "paper.sh: no FMU was written" >&2; exit 1; }
    printf '  %s (%s bytes)\n' "$f" "$(stat -c %s "$f")"
done

# The paper's simulation (Table I, 15 s) through the two FMUs, co-simulated by
# the Rust runner (the `fmi` crate importer): the three laws, with the paper's
# method (friction_enforced = false: bonded contacts) and with real slip (true),
# plus the proposed law with epsilon = 1.5 (the margin study). Prints
# the table and writes CSVs, summary.{txt,csv} and the Fig. 6 / Fig. 7 style
# SVG figures to OUT_DIR (default out/paper).
OUT_DIR="${OUT_DIR:-$ROOT/out/paper}"
echo
echo "==> grasp-runner paper --fmu-dir $FMU_DIR --out $OUT_DIR"
cargo run --release --quiet -p grasp-runner -- paper --fmu-dir "$FMU_DIR" --out "$OUT_DIR" "$@"
echo
echo "results in $OUT_DIR"

# Assumption 6 tested (docs/studies.md, "The recount's criteria"): Fig. 7c with the
# disturbance's onset smooth over five samples (the plant's disturbance_rise_time =
# 15 ms), the proposed law at Table I's epsilon = 0.3 and, bracketing Theorem 2's
# eps0 of this run, at 1.0 and 1.1 N. Bonded contacts. In $OUT_DIR/onset.
echo
echo "==> grasp-runner paper --laws 2 --friction off --plant-set disturbance_rise_time=0.015 --out $OUT_DIR/onset"
cargo run --release --quiet -p grasp-runner -- paper --fmu-dir "$FMU_DIR" --out "$OUT_DIR/onset" \
    --laws 2 --friction off --margin-study 1.0,1.1 --plant-set disturbance_rise_time=0.015

# The experiments of Section IV-B on the real-size hand (scale 1, Table II,
# friction enforced): centroid and proposed on the thermos lid and the glasses
# case, rotation and translation tasks, a range of true mu. Table, CSVs and the
# Fig. 9 style SVGs in $EXP_DIR (default OUT_DIR/../experiments, i.e. out/experiments).
EXP_DIR="${EXP_DIR:-$(dirname "$OUT_DIR")/experiments}"
echo
echo "==> grasp-runner experiments --fmu-dir $FMU_DIR --out $EXP_DIR"
cargo run --release --quiet -p grasp-runner -- experiments --fmu-dir "$FMU_DIR" --out "$EXP_DIR"
echo
echo "experiments in $EXP_DIR"

# ---------------------------------------------------------------------------------
# Studies (docs/studies.md): the small version of each campaign, on a Dask
# LocalCluster of 2 workers (the full campaigns: scripts/campaign.sh STUDY).
# Tables, Parquet results and figures in $OUT_DIR/studies/<study>/ (cleared first:
# the main job recomputes; a campaign's own restart is for scripts/campaign.sh).
# ---------------------------------------------------------------------------------
for study in readings ts-sweep tactile torque tactile-knee-paper tactile-knee-allegro; do
    rm -rf "$OUT_DIR/studies/$study"
    echo
    echo "==> scripts/campaign.sh $study --small --workers 2 --out $OUT_DIR/studies/$study"
    bash "$ROOT/scripts/campaign.sh" "$study" --small --workers 2 --no-progress \
        --fmu-dir "$FMU_DIR" --out "$OUT_DIR/studies/$study"
done
