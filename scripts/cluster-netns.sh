#!/usr/bin/env bash
# A campaign on a cluster of separate hosts on this machine, by hand (issue #30; the
# same scenarios as tests/test_cluster_netns.py):
#   sudo scripts/cluster-netns.sh [--fmu-dir DIR] [--no-hide] [--json] [clean|kill|link|restart ...]
# Per scenario (default: all four, each on a fresh cluster): network namespaces on a
# private switch (10.231.1.0/24) for a Dask scheduler, two workers (each in a mount
# namespace where the client's directory and the FMUs' directory are empty tmpfs) and
# the client (python -m blindgrasp_campaign --scheduler ...); a 24-run campaign;
#   clean    nothing goes wrong
#   kill     worker w1's host: every process SIGKILLed once 6 rows are stored
#   link     worker w1's cable unplugged at the switch once 6 rows are stored
#   restart  the client SIGKILLed once 6 rows are stored, then started again
# Prints one line of counts per scenario: rows stored, results.parquet rows, the
# client's `stored` lines, runs stored exactly once, the workers' `done` lines, runs
# executed twice, lost, in flight on the faulted host at the fault. Everything (the
# namespaces, the processes, the temporary directories) is removed afterwards.
# --no-hide: the workers see the client's files (diagnosing the cluster itself).
# Exit 0 every run of every scenario stored once, 1 not, 2 no namespaces here (needs
# root, iproute2, util-linux). Needs the FMUs (cargo xtask fmu) in $FMU_DIR or target/fmu.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$ROOT/scripts/venv.sh" >/dev/null
cd "$ROOT/tests"
exec "$ROOT/.venv/bin/python" -m cluster "$@"
