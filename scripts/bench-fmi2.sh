#!/usr/bin/env bash
# Wall times of the 15 s paper scenario with the FMI 2.0 builds (not part of
# scripts/test.sh): Ecos running target/fmu/BlindGraspPaper.ssp with the
# `margin` set, and fmpy (tests/fmi2_pair.py, Gauss-Seidel and Jacobi) with the
# FMI 2.0 pair, beside the clocked FMI 3.0 pair in the project's fmpy master.
# Prints the median of REPEATS runs (default 3) of each. Needs `cargo xtask fmu`.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash scripts/venv.sh >/dev/null
FMU_DIR="${FMU_DIR:-$ROOT/target/fmu}" REPEATS="${REPEATS:-3}" T_END="${T_END:-15}" \
PYTHONPATH="$ROOT/python:$ROOT/tests" .venv/bin/python - <<'PY'
import os, statistics, time
from pathlib import Path
d = Path(os.environ["FMU_DIR"]); n = int(os.environ["REPEATS"]); t_end = float(os.environ["T_END"])
from fmi2_pair import run_pair
from blindgrasp_cosim import run, PAPER_CONTROLLER_PARAMETERS
from ecospy import EcosSimulation

def ecos(h):
    def f():
        sim = EcosSimulation(ssp_path=str(d / "BlindGraspPaper.ssp"), step_size=h)
        sim.init(parameter_set="margin"); sim.step(int(round(t_end / h))); sim.terminate()
    return f

margin = dict(PAPER_CONTROLLER_PARAMETERS, epsilon=1.5)
cases = {
    "Ecos, BlindGraspPaper.ssp (FMI 2.0, Jacobi), margin set, h = T_s": ecos(0.003),
    "Ecos, BlindGraspPaper.ssp (FMI 2.0, Jacobi), margin set, h = T_s/2": ecos(0.0015),
    "fmpy, FMI 2.0 pair, Gauss-Seidel (tests/fmi2_pair.py), margin": lambda: run_pair(
        d / "fmi2/BlindGraspController.fmu", d / "fmi2/HandObjectPlant.fmu", t_end=t_end,
        order="gauss-seidel", controller_parameters=margin),
    "fmpy, FMI 2.0 pair, Jacobi (tests/fmi2_pair.py), margin": lambda: run_pair(
        d / "fmi2/BlindGraspController.fmu", d / "fmi2/HandObjectPlant.fmu", t_end=t_end,
        order="jacobi", controller_parameters=margin),
    "fmpy, FMI 3.0 clocked pair (blindgrasp_cosim.run), margin": lambda: run(
        str(d / "BlindGraspController.fmu"), str(d / "HandObjectPlant.fmu"), t_end=t_end,
        controller_parameters=margin),
}
for name, f in cases.items():
    ts = []
    for _ in range(n):
        t0 = time.perf_counter(); f(); ts.append(time.perf_counter() - t0)
    print(f"{name}: {t_end:g} s simulated, median wall {statistics.median(ts):.2f} s over {n} runs ({', '.join(f'{t:.2f}' for t in ts)})")
PY
