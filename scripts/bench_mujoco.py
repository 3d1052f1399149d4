"""MuJoCo beside the project's plant: 15 s of a three-finger pinch of the paper's box.

The MuJoCo model is the same task at the same size: three fingers of three hinge
joints each (the Allegro index, middle and thumb flexion chains at the 10x scale,
fingertip spheres of radius 0.12 m), a free 0.05 kg box of 2.0 x 0.33 x 0.33 m,
gravity, elliptic friction cones with mu = 0.9 and MuJoCo's no-slip pass, a 2 ms
step, and a joint PD that holds the pinch (stepped from a Python loop, as a
co-simulation master would). The grasp is found by a small inverse-kinematics
solve, so the fingertips start on the box faces.

Prints one line per engine and writes a bar chart (``--figure``). The project's
plant is timed by its own example (``plant/examples/paper_hold.rs``), passed in
as measured medians: ``--plant-bonded-ms``, ``--plant-compliant-trapezoidal-ms``
(the adaptive trapezoidal Rosenbrock-W method, the default), ``--plant-compliant-ms``
(RK4, 24 substeps per period) and ``--plant-compliant-ros2-ms`` (the linearly
implicit ROS2, 1 ms substeps).

Run by ``scripts/bench-mujoco.sh`` (its own venv from requirements-mujoco.txt).
"""

from __future__ import annotations

import argparse
import statistics
import time

import mujoco
import numpy as np

R_TIP = 0.12  # m, the 10x Allegro fingertip radius
LINKS = (0.54, 0.384, 0.267)  # m, 10x proximal, middle, distal (to the tip centre)
BOX_HALF = (1.0, 0.165, 0.165)  # m
BOX_MASS = 0.05  # kg
MU = 0.9
DT = 0.002  # s
T_END = 15.0  # s
# finger bases (x, y, z) in the world: index and middle on the +y side, thumb on -y
BASES = [(0.45, 0.75, -0.6), (-0.45, 0.75, -0.6), (0.0, -0.75, -0.6)]


def tip(base, q, side):
    """Tip centre of a planar chain in the y-z plane: flexion about x."""
    y, z = base[1], base[2]
    a = 0.0
    for L, qi in zip(LINKS, q):
        a += qi
        # side +1 (index, middle) bends toward -y, side -1 (thumb) toward +y
        y -= side * L * np.sin(a)
        z += L * np.cos(a)
    return np.array([base[0], y, z])


def ik(base, side, target, q0=(0.4, 0.4, 0.3)):
    """Joint angles that put the tip centre at ``target`` (Gauss-Newton, with the
    three angles kept equal-ish by a small regulariser)."""
    q = np.array(q0, dtype=float)
    for _ in range(200):
        e = tip(base, q, side)[1:] - target[1:]
        J = np.zeros((2, 3))
        for j in range(3):
            d = np.zeros(3)
            d[j] = 1e-6
            J[:, j] = (tip(base, q + d, side)[1:] - tip(base, q, side)[1:]) / 1e-6
        A = J.T @ J + 1e-3 * np.eye(3)
        q -= np.linalg.solve(A, J.T @ e + 1e-3 * (q - q.mean()))
    return q


def model_xml(q_init):
    fingers = []
    for i, (base, side) in enumerate(zip(BASES, (1, 1, -1))):
        sgn = side  # rotation sign about x so that positive q bends as in tip()
        bodies = ""
        close = ""
        for j, L in enumerate(LINKS):
            bodies += (
                f'<body name="f{i}l{j}" pos="{"0 0 0" if j == 0 else f"0 0 {LINKS[j - 1]}"}">'
                f'<joint name="f{i}j{j}" type="hinge" axis="{sgn} 0 0" damping="0.01"/>'
                f'<geom type="capsule" fromto="0 0 0 0 0 {L * 0.8}" size="0.05" mass="0.1" contype="0" conaffinity="0"/>'
            )
            close += "</body>"
        bodies += f'<geom name="tip{i}" type="sphere" pos="0 0 {LINKS[-1]}" size="{R_TIP}" mass="0.05" friction="{MU} 0.005 0.0001"/>'
        fingers.append(f'<body name="base{i}" pos="{base[0]} {base[1]} {base[2]}">{bodies}{close}</body>')
    return f"""
<mujoco>
  <option timestep="{DT}" cone="elliptic" noslip_iterations="10" gravity="0 0 -9.81"/>
  <worldbody>
    {''.join(fingers)}
    <body name="box" pos="0 0 0.3">
      <freejoint/>
      <geom type="box" size="{BOX_HALF[0]} {BOX_HALF[1]} {BOX_HALF[2]}" mass="{BOX_MASS}" friction="{MU} 0.005 0.0001"/>
    </body>
  </worldbody>
</mujoco>"""


def build():
    targets = []
    q_init = []
    for base, side in zip(BASES, (1, 1, -1)):
        # the tip centre one radius off the box face, at the box's height
        y_face = side * (BOX_HALF[1] + R_TIP)
        q = ik(base, side, np.array([base[0], y_face, 0.3]))
        q_init.append(q)
        # the PD target: 1 cm further in, which makes the squeeze
        targets.append(ik(base, side, np.array([base[0], y_face - side * 0.01, 0.3]), q))
    m = mujoco.MjModel.from_xml_string(model_xml(q_init))
    d = mujoco.MjData(m)
    d.qpos[:9] = np.concatenate(q_init)
    mujoco.mj_forward(m, d)
    return m, d, np.concatenate(targets)


def run_once():
    m, d, q_ref = build()
    kp, kd = 20.0, 0.5
    n = int(round(T_END / DT))
    z0 = float(d.qpos[11])
    t0 = time.perf_counter()
    for _ in range(n):
        d.qfrc_applied[:9] = kp * (q_ref - d.qpos[:9]) - kd * d.qvel[:9]
        mujoco.mj_step(m, d)
    wall = time.perf_counter() - t0
    drop = z0 - float(d.qpos[11])
    return wall, drop, int(d.ncon)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--plant-bonded-ms", type=float, default=None)
    ap.add_argument("--plant-compliant-ms", type=float, default=None)
    ap.add_argument("--plant-compliant-ros2-ms", type=float, default=None)
    ap.add_argument("--plant-compliant-trapezoidal-ms", type=float, default=None)
    ap.add_argument("--figure", default=None)
    a = ap.parse_args()
    runs = [run_once() for _ in range(a.reps)]
    walls = [r[0] for r in runs]
    med = statistics.median(walls) * 1e3
    print(f"MuJoCo {mujoco.__version__}: 15 s at {DT * 1e3:g} ms, elliptic cones + no-slip, "
          f"Python loop: median {med:.1f} ms over {a.reps} (min {min(walls) * 1e3:.1f}, "
          f"max {max(walls) * 1e3:.1f}); box dropped {runs[-1][1] * 1e3:.2f} mm, "
          f"{runs[-1][2]} contacts at the end")
    rows = [("MuJoCo (elliptic, no-slip, 2 ms)", med)]
    if a.plant_bonded_ms is not None:
        rows.append(("this plant, bonded (paper's method)", a.plant_bonded_ms))
    if a.plant_compliant_trapezoidal_ms is not None:
        rows.append(("this plant, compliant (slip), trapezoidal (default)",
                     a.plant_compliant_trapezoidal_ms))
    if a.plant_compliant_ms is not None:
        rows.append(("this plant, compliant (slip), RK4", a.plant_compliant_ms))
    if a.plant_compliant_ros2_ms is not None:
        rows.append(("this plant, compliant (slip), ROS2", a.plant_compliant_ros2_ms))
    for name, ms in rows[1:]:
        print(f"{name}: {ms:.1f} ms = {ms / med:.2f} x MuJoCo")
    if a.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 3))
        # one colour per engine setting: MuJoCo grey, then one each for the plant's
        colours = {"MuJoCo": "0.45", "bonded": "C0", "trapezoidal": "C1", "RK4": "C3",
                   "ROS2": "C4"}
        colour = [next((c for k, c in colours.items() if k in name), "C7") for name, _ in rows]
        ax.barh([r[0] for r in rows], [r[1] for r in rows], color=colour)
        for i, (_, ms) in enumerate(rows):
            ax.text(ms, i, f" {ms:.0f} ms", va="center")
        ax.set_xlabel("wall time for 15 s simulated [ms], median, one run")
        ax.set_title("15 s three-finger pinch of the paper's box")
        fig.tight_layout()
        fig.savefig(a.figure, dpi=110)
        print(f"figure: {a.figure}")


if __name__ == "__main__":
    main()
