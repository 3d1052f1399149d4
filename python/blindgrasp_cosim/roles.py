"""The arguments and roles both masters' plant kinds check: parameter mappings, which
FMU is the controller and which the plant, the bundled FMU of an argument left out.
(The fmpy master, ``cosim.py``, and the plant FMU as a Python plant, ``plant.py``.)"""

from __future__ import annotations

from typing import Mapping

from . import bundled as _bundled
from .fmu import Fmu3


def _check_mapping(name: str, m) -> Mapping:
    if m is None:
        return {}
    if not isinstance(m, Mapping):
        raise TypeError(f"{name}: expected a dict of name -> value, got {type(m).__name__}")
    for k in m:
        if not isinstance(k, str):
            raise TypeError(f"{name}: parameter names are strings, got {k!r}")
    return m


#: Variables each role needs: a controller FMU and a plant FMU given the wrong
#: way round (or another FMU) are refused before anything runs.
_CONTROLLER_NEEDS = ("joints_clock", "contacts_clock", "law", "sample_period", "q", "tau",
                     "p_fc", "n_g", "contact_valid")
_PLANT_NEEDS = ("scenario", "friction_enforced", "tau", "q", "p_fc", "n_g", "contact_valid")


def _check_role(fmu: Fmu3, arg: str, needs, other: str) -> None:
    missing = [n for n in needs if n not in fmu.vars]
    if missing:
        hint = (f" (it looks like the {other}: were the two FMUs swapped?)"
                if all(n in fmu.vars for n in (_PLANT_NEEDS if other == "plant" else _CONTROLLER_NEEDS))
                else "")
        raise ValueError(f"{arg}: {fmu.path} ({fmu.model_identifier}) has no "
                         f"{', '.join(missing)}{hint}")


def _bundled_fmu(arg: str, name: str):
    """The bundled FMU for an FMU argument left out (None)."""
    try:
        return _bundled.fmu_path(name)
    except _bundled.FmusNotBundledError as e:
        raise _bundled.FmusNotBundledError(f"{arg} not given, so the bundled one is used, but {e}") from None
