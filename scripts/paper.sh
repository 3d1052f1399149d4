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

echo "==> cargo xtask fmu"
cargo xtask fmu

echo
echo "FMUs in $FMU_DIR:"
for f in "$FMU_DIR"/*.fmu; do
    [[ -e "$f" ]] || { echo "paper.sh: no FMU was written" >&2; exit 1; }
    printf '  %s (%s bytes)\n' "$f" "$(stat -c %s "$f")"
done

# ======================================================================
# PAPER SCENARIO: to be extended by the lead (co-simulation of
# BlindGraspController + HandObjectPlant, results and figures).
# The Python environment is ready with:   scripts/venv.sh
# and then e.g.:                          .venv/bin/python -m ... "$FMU_DIR"
# ======================================================================
