"""The MuJoCo plant: the project's second physics engine for the controller FMU
(BlindGraspController), in place of the plant FMU (HandObjectPlant.fmu).

``MujocoPlant("experiment-sphere")`` builds the scene from the shipped scene data
(``scenes/*.json``, written by ``grasp-runner mujoco-data``) with ``mujoco.MjSpec``;
``MujocoPlant.from_mjcf(...)`` puts the controller on a user's own MuJoCo scene.
A ``MujocoPlant`` is a Python plant for ``blindgrasp_cosim`` (``plant=``).

Modules: ``scene`` (the scene data and its checks), ``model`` (the MjSpec model),
``plant`` (``MujocoPlant``), ``hold`` (a joint-space holding controller for tests and
checks, as plant/src/hold.rs); ``python -m blindgrasp_mujoco SCENE --write-mjcf FILE``
writes the generated model as MJCF.
"""

from .model import DEFAULT_SOLIMP, DEFAULT_SOLREF, ModelNames, build_spec
from .plant import (
    DEFAULT_IMPRATIO,
    DEFAULT_NOSLIP_ITERATIONS,
    DEFAULT_TIMESTEP,
    SLIP_THRESHOLD_M_PER_S,
    MujocoPlant,
    contact_frame,
    required_friction,
)
from .scene import SHIPPED, SceneError, load_scene, validate_scene, with_support_plane

__all__ = [
    "DEFAULT_IMPRATIO",
    "DEFAULT_NOSLIP_ITERATIONS",
    "DEFAULT_SOLIMP",
    "DEFAULT_SOLREF",
    "DEFAULT_TIMESTEP",
    "SHIPPED",
    "SLIP_THRESHOLD_M_PER_S",
    "ModelNames",
    "MujocoPlant",
    "SceneError",
    "build_spec",
    "contact_frame",
    "load_scene",
    "required_friction",
    "validate_scene",
    "with_support_plane",
]
