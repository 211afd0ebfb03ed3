"""compute temp/sphere against LAMMPS: dof all and rotate, 3d and 2d, point particles among
the spheres, extra/dof and a fix removing degrees of freedom (its errors are checked in
test_motion_errors.py, its use by thermo_modify temp and velocity in test_motion_decks.py)."""

import numpy as np
import pytest
from motion_harness import Scene, lammps_frames, pylmp_frames

pytestmark = pytest.mark.lammps

STEPS = 20
KEYS = ["c_t"] + [f"c_t[{k}]" for k in range(1, 7)]


def scene(seed, dimension, n=7):
    rng = np.random.default_rng(seed)
    x = rng.uniform(-5.0, 5.0, (n, 3))
    v = rng.uniform(-1, 1, (n, 3))
    omega = rng.uniform(-3, 3, (n, 3))
    diameter = rng.uniform(0.8, 1.2, n)
    diameter[[2, 5]] = 0.0   # point particles: translation only
    lo, hi = (-30, -30, -30), (30, 30, 30)
    if dimension == 2:
        x[:, 2] = v[:, 2] = 0.0
        omega[:, :2] = 0.0
        lo, hi = (-30, -30, -0.5), (30, 30, 0.5)
    s = Scene(x, v, omega, diameter, rng.uniform(1.0, 3.0, n), lo=lo, hi=hi,
              dimension=dimension, boundary="f f p" if dimension == 2 else "f f f", dt=0.01)
    s.groups["some"] = [1, 2, 3, 5]
    s.groups["points"] = [3, 6]
    s.groups["spheres"] = [1, 2, 4, 5, 7]
    return s


@pytest.mark.parametrize("dimension", [3, 2])
@pytest.mark.parametrize("args", ["", "dof rotate", "dof all", "group some", "extra/dof 1",
                                  "freeze"])
def test_temperature_matches_lammps(dimension, args, tmp_path):
    s = scene(dimension * 7 + len(args), dimension)
    group = "some" if args == "group some" else "all"
    compute = f"compute t {group} temp/sphere" + ("" if args in ("group some", "extra/dof 1",
                                                                 "freeze") else " " + args)
    commands = ["fix 1 spheres nve/sphere", "fix 4 points nve", "fix 2 all gravity 1.0 vector 0.3 -1 0", compute]
    if args == "extra/dof 1":
        commands.append("compute_modify t extra/dof 1")
    if args == "freeze":
        commands.append("fix 3 some freeze")
    ref, run = lammps_frames(s, commands, STEPS, tmp_path, thermo=tuple(KEYS))
    ours = pylmp_frames(s, ref, commands, STEPS)
    rows = run.thermo()
    assert len(rows) == STEPS + 1
    for row in rows:
        step = int(row["Step"])
        for key in KEYS:
            assert float(row[key]) == ours[step][key], (step, key, row[key], ours[step][key])
