#!/usr/bin/env bash
# The fmpy load/unload test at 10 000 cycles per FMU (FMI 3.0 and 2.0 builds),
# with the figures printed; the test command runs it at 1000 cycles.
#   scripts/load-unload-fmpy.sh           # 10 000 cycles
#   LOAD_CYCLES=300 scripts/load-unload-fmpy.sh
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash scripts/venv.sh >/dev/null
export LOAD_CYCLES="${LOAD_CYCLES:-10000}"
exec .venv/bin/pytest tests/test_load_unload.py -q -s -p no:cacheprovider
