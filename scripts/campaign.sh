#!/usr/bin/env bash
# Runs a campaign of co-simulations on Dask distributed (docs/studies.md):
#   scripts/campaign.sh STUDY [--small] [--workers N|auto] [--out DIR]
#                             [--engine python|rust [--runner PATH]] [--traces] [--retry-failed]
#   scripts/campaign.sh STUDY|--spec FILE --scheduler ADDRESS [--connect-timeout SECONDS]
#   scripts/campaign.sh --spec FILE.toml [...]
#   scripts/campaign.sh --list-parameters | STUDY --print-spec
#   scripts/campaign.sh regenerate [--check [--figures-too]] [--study STUDY]  (tables, figures from docs/studies/data)
#   scripts/campaign.sh publish OUT_DIR [--study STUDY]        (a finished campaign into docs/studies/data)
# STUDY: smoke, throughput, readings, ts-sweep, tactile, tactile-boundary, torque,
# tactile-knee-paper, tactile-knee-allegro, mass-fine, readings-fe, palm-frames,
# object-offset (docs/studies.md (a)-(i)). Writes
# DIR/results.parquet (default out/campaign/<name>), DIR/table.md and the study's
# figure. Restartable: a second call with the same DIR skips the completed runs
# (--retry-failed reruns the failed ones). An option that would have no effect is
# refused. Exit status: 0 done, 2 refused (option, spec, --out), 3 scheduler
# unreachable, 1 not finished (run it again), 130 Ctrl-C, 143 SIGTERM (completed runs kept).
# Needs the FMUs (cargo xtask fmu, or scripts/paper.sh) in $FMU_DIR or target/fmu.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$ROOT/scripts/venv.sh" >/dev/null
export PYTHONPATH="$ROOT/python${PYTHONPATH:+:$PYTHONPATH}"
exec "$ROOT/.venv/bin/python" -m blindgrasp_campaign "$@"
