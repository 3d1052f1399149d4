"""blindgrasp_cosim: an fmpy co-simulation master for the BlindGraspController and
HandObjectPlant FMUs (FMI 3.0 Co-Simulation; the controller is clocked).

Quick use, with the FMUs bundled in the wheel (``scripts/wheel.sh``)::

    import blindgrasp_cosim as b
    print(b.run(scenario="paper-sim", law="proposed", t_end=1.0))   # a short summary
    b.fmu_path("controller")                  # BlindGraspController.fmu (FMI 3.0)
    b.fmu_path("plant", fmi_version=2)        # fmi2/HandObjectPlant.fmu
    b.fmu_path("ssp")                         # BlindGraspPaper.ssp

With FMUs of your own (paths)::

    from blindgrasp_cosim import PAPER_CONTROLLER_PARAMETERS, run
    r = run("target/fmu/BlindGraspController.fmu", "target/fmu/HandObjectPlant.fmu",
            scenario="paper-sim", law="proposed", friction_enforced=False, t_end=15.0,
            controller_parameters=PAPER_CONTROLLER_PARAMETERS)
    r["plant.required_friction"]      # β per contact, shape (N+1, n)
    r["controller.task_error"]        # task-frame error, shape (N+1, 6)
    r.to_csv("out/proposed.csv")      # same format as `grasp-runner run --out`

Step by step, with FMU state::

    from blindgrasp_cosim import CoSimulation
    with CoSimulation(ctrl, plant, law=2, friction_enforced=True) as cs:
        cs.advance_to_tick(cs.tick_of(5.0))   # both FMUs in Step Mode at t = 5 s
        s = cs.save_state()
        a = cs.run()                          # to t_end
        cs.restore_state(s)
        b = cs.run()                          # identical to a

A Python plant in place of the plant FMU (the contract: ``PythonPlant``;
``FmuPlant`` wraps the plant FMU as one, e.g. as a reference)::

    from blindgrasp_cosim import FmuPlant, run
    with FmuPlant(plant_fmu, scenario="paper-sim", friction_enforced=False) as p:
        r = run(controller_fmu, plant=p, t_end=1.0)   # the caller closes p

The coupling: integer ticks t_k = t0 + k*T_s (T_s from fmi3GetIntervalDecimal of
``joints_clock`` in Initialization Mode, checked against ``sample_period``);
Gauss–Seidel, controller first; the spec's Event-Mode call sequence at every tick.
``coupling="bus"`` (in ``run`` and ``CoSimulation``): the FMUs exchange CAN frames
through their CAN bus terminals instead (docs/runner.md, "Coupling through the CAN
bus terminals"). See ``python/README.md``.
"""

from .cosim import (COUPLINGS, LAW_NAMES, BusStopped, PAPER_CONTROLLER_PARAMETERS, TABLE_II_CONTROLLER_PARAMETERS, CoSimState, CoSimulation,
                    ScaleMismatchError, law_value, n_steps, published_scales, run,
                    save_restore_rerun)
from .bundled import FmusNotBundledError, bundled_files, fmu_path
from .fmu import Block, Fmu3, FmuError, call_status
from .plant import FmuPlant, PythonPlant
from .results import Results
from .resume import ResumeError

__all__ = ["run", "save_restore_rerun", "PAPER_CONTROLLER_PARAMETERS", "TABLE_II_CONTROLLER_PARAMETERS", "CoSimulation", "CoSimState", "Results", "Fmu3",
           "Block", "FmuError", "call_status", "law_value", "n_steps", "LAW_NAMES", "ScaleMismatchError",
           "published_scales", "ResumeError", "COUPLINGS", "BusStopped", "fmu_path", "bundled_files", "FmusNotBundledError",
           "PythonPlant", "FmuPlant"]
__version__ = "0.1.0"
