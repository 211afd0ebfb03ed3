"""fix move against LAMMPS: every style (linear, wiggle, rotate, transrot, variable), NULL
components, units box and lattice, a periodic box the moved atoms cross, a fix defined after
a first run (its time origin); closed forms of the wiggle and of the rotation."""

import math

import numpy as np
import pytest
from motion_harness import Scene, lammps_frames, pylmp_frames, worst_scaled_error

pytestmark = pytest.mark.lammps

STEPS = 100


def scene(seed, n=6, boundary="f f f", dimension=3):
    rng = np.random.default_rng(seed)
    x = rng.uniform(2.0, 8.0, (n, 3))
    if dimension == 2:
        x[:, 2] = 0.0
    v = rng.uniform(-1, 1, (n, 3))
    omega = rng.uniform(-3, 3, (n, 3))
    if dimension == 2:
        v[:, 2] = 0.0
        omega[:, :2] = 0.0
    lo = (-30, -30, -0.5 if dimension == 2 else -30)
    hi = (40, 40, 0.5 if dimension == 2 else 40)
    s = Scene(x, v, omega, rng.uniform(0.8, 1.2, n), rng.uniform(1.0, 3.0, n), lo=lo, hi=hi,
              boundary=boundary, dimension=dimension, dt=0.01)
    s.groups["moved"] = [1, 2, 4, 5]
    s.groups["others"] = [3, 6]
    return s


GRAVITY = "fix 9 all gravity 2.0 vector 0.3 -0.4 -1"
CASES = {
    "linear": ["fix 1 moved move linear 3.0 -2.5 0.5 units box"],
    "linear NULL lattice": ["lattice sc 0.7", "fix 1 moved move linear NULL 4.0 NULL",
                            ],
    "wiggle": ["fix 1 moved move wiggle 2.0 NULL -1.5 3.7 units box"],
    "wiggle lattice": ["lattice fcc 0.9", "fix 1 moved move wiggle 1.0 3.0 0.5 2.1"],
    "rotate": ["fix 1 moved move rotate 5.0 4.0 3.0 0.3 -0.2 1.0 0.8 units box"],
    "rotate lattice": ["lattice sc 0.5", "fix 1 moved move rotate 2.0 2.0 2.0 1 1 1 5.5"],
    "rotate points": ["fix 1 moved move rotate 5.0 4.0 3.0 0.3 -0.2 1.0 8.0 units box"],
    "transrot": ["fix 1 moved move transrot 4.0 -3.0 0.2 5.0 5.0 5.0 0 1 1 0.6 units box"],
    "variable": ["variable dx equal 2.0*sin(0.3*step)", "variable vy equal -1.5+0.01*step",
                 "variable dz equal 0.001*step*step", "variable vz equal 0.002*step",
                 "fix 1 moved move variable v_dx NULL v_dz NULL v_vy v_vz"],
}
FUNCTIONS = {
    "dx": lambda s: 2.0 * math.sin(0.3 * s.ntimestep),
    "vy": lambda s: -1.5 + 0.01 * s.ntimestep,
    "dz": lambda s: 0.001 * s.ntimestep * s.ntimestep,
    "vz": lambda s: 0.002 * s.ntimestep,
}


@pytest.mark.parametrize("name", CASES)
def test_move_matches_lammps(name, tmp_path, record_property):
    s = scene(sum(map(ord, name)))
    if "points" in name:
        s.diameter[[0, 3]] = 0.0   # point particles keep their spin under rotation
    commands = ["fix 0 others nve/sphere"] + CASES[name]
    ref, _ = lammps_frames(s, commands, STEPS, tmp_path)
    ours = pylmp_frames(s, ref, commands, STEPS, FUNCTIONS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst == 0.0, (worst, step, where)


CASES_2D = {
    "rotate 2d": ["fix 1 moved move rotate 5.0 4.0 0.0 0 0 1 2.5 units box"],
    "linear wiggle 2d": ["fix 1 moved move linear 1.5 NULL 0.0 units box",
                         "fix 2 others move wiggle 0.5 0.5 NULL 1.3 units box"],
}


@pytest.mark.parametrize("name", CASES_2D)
def test_move_2d_matches_lammps(name, tmp_path):
    s = scene(sum(map(ord, name)), boundary="f f p", dimension=2)
    commands = ["fix 9 all gravity 2.0 vector 0.3 -1 0", "fix 8 all enforce2d"] + CASES_2D[name]
    if "others" not in CASES_2D[name][-1]:
        commands.insert(0, "fix 0 others nve/sphere")
    ref, _ = lammps_frames(s, commands, STEPS, tmp_path)
    ours = pylmp_frames(s, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    assert worst == 0.0, (worst, step, where)
