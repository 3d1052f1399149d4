#!/usr/bin/env bash
# Runs a campaign of co-simulations on Dask distributed (docs/studies.md):
#   scripts/campaign.sh STUDY [--small] [--workers N] [--scheduler ADDRESS] [--out DIR]
#                             [--engine python|rust] [--traces]
#   scripts/campaign.sh --spec FILE.toml [...]
# STUDY: smoke, throughput, readings, ts-sweep, tactile, torque. Writes
# DIR/results.parquet (default out/campaign/<name>), DIR/table.md and the study's
# figure. Restartable: a second call with the same DIR skips the completed runs.
# Needs the FMUs (cargo xtask fmu, or scripts/paper.sh) in $FMU_DIR or target/fmu.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$ROOT/scripts/venv.sh" >/dev/null
export PYTHONPATH="$ROOT/python${PYTHONPATH:+:$PYTHONPATH}"
exec "$ROOT/.venv/bin/python" -m blindgrasp_campaign "$@"
