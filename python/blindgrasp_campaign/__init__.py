"""blindgrasp_campaign: campaigns of co-simulations of the BlindGraspController and
HandObjectPlant FMUs on Dask distributed (a LocalCluster by default, or a scheduler
address), one Parquet row per run; the studies of docs/studies.md.

    python -m blindgrasp_campaign smoke --workers 2 --out out/campaign/smoke
    scripts/campaign.sh readings --small

Library use::

    from blindgrasp_campaign import validate, run_campaign
    c = validate({"name": "eps", "base": {"t_end": 2.0}, "grid": {"epsilon": [0.3, 1.5]}})
    run_campaign(c, "out/eps", ("target/fmu/BlindGraspController.fmu",
                                "target/fmu/HandObjectPlant.fmu"), workers=2)
"""

from .engine import read_results, run_campaign
from .spec import PARAMS, Campaign, RunSpec, SpecError, describe_parameters, load, validate

__all__ = ["run_campaign", "read_results", "validate", "load", "SpecError", "Campaign",
           "RunSpec", "PARAMS", "describe_parameters"]
