"""``python -m blindgrasp_mujoco SCENE [--write-mjcf FILE]``: builds the MuJoCo model of a
shipped scene (or a scene-data file) and prints what it built; ``--write-mjcf`` writes
the generated model as MJCF (to look at it, e.g. in MuJoCo's viewer)."""

from __future__ import annotations

import argparse

from .plant import DEFAULT_TIMESTEP, MujocoPlant
from .scene import SHIPPED


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m blindgrasp_mujoco", description=__doc__.split("\n\n")[0])
    ap.add_argument("scene", help=f"a shipped scene ({', '.join(SHIPPED)}) or a scene-data file")
    ap.add_argument("--timestep", type=float, default=DEFAULT_TIMESTEP)
    ap.add_argument("--write-mjcf", metavar="FILE")
    a = ap.parse_args(argv)
    p = MujocoPlant(a.scene, timestep=a.timestep)
    m = p.model
    print(
        f"{p.scenario}: {m.nbody - 1} bodies, {p.n_joints} actuated joints ({', '.join(p.names.joints)}), "
        f"{p.n_contacts} fingertips, timestep {p.timestep} s, length scale {p.length_scale}, "
        f"mass scale {p.mass_scale}, mu {p.contact_mu}"
    )
    if a.write_mjcf:
        print(f"wrote {p.write_mjcf(a.write_mjcf)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
