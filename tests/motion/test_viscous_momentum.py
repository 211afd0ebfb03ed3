"""fix viscous (gamma, scale per type) and fix momentum (linear flags, angular, rescale, every
N) against LAMMPS per atom; viscous decay against its closed form."""

import math

import numpy as np
import pytest
from motion_harness import Scene, lammps_frames, pylmp_frames, worst_scaled_error

pytestmark = pytest.mark.lammps

STEPS = 100


def scene(seed, n=8, dimension=3, boundary="f f f"):
    rng = np.random.default_rng(seed)
    x = rng.uniform(-5.0, 5.0, (n, 3))
    v = rng.uniform(-1, 1, (n, 3))
    omega = rng.uniform(-3, 3, (n, 3))
    lo, hi = (-30, -30, -30), (30, 30, 30)
    if dimension == 2:
        x[:, 2] = v[:, 2] = 0.0
        omega[:, :2] = 0.0
        lo, hi = (-30, -30, -0.5), (30, 30, 0.5)
    s = Scene(x, v, omega, rng.uniform(0.8, 1.2, n), rng.uniform(1.0, 3.0, n), lo=lo, hi=hi,
              dimension=dimension, boundary=boundary, dt=0.01)
    s.groups["some"] = [1, 2, 3, 5, 8]
    return s


CASES = {
    "viscous": ["fix 1 all nve/sphere", "fix 2 some viscous 0.7",
                "fix 3 all gravity 1.0 vector 0 0 -1"],
    "viscous scale": ["fix 1 all nve/sphere", "fix 2 all viscous 0.3 scale 1 2.5"],
    "momentum linear": ["fix 1 all nve/sphere", "fix 3 some gravity 1.0 vector 0.2 0 -1",
                        "fix 2 all momentum 7 linear 1 0 1"],
    "momentum angular rescale": ["fix 1 all nve/sphere",
                                 "fix 3 some gravity 1.0 vector 0.2 0 -1",
                                 "fix 2 some momentum 3 linear 1 1 1 angular rescale"],
    "momentum angular": ["fix 1 all nve/sphere", "fix 3 some gravity 1.0 vector 0.2 0.5 -1",
                         "fix 2 all momentum 1 angular"],
}


@pytest.mark.parametrize("name", CASES)
def test_matches_lammps(name, tmp_path, record_property):
    s = scene(sum(map(ord, name)))
    ref, _ = lammps_frames(s, CASES[name], STEPS, tmp_path)
    ours = pylmp_frames(s, ref, CASES[name], STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst == 0.0, (worst, step, where)


@pytest.mark.parametrize("dt", [0.01, 0.001])
def test_viscous_decay_approaches_exponential(dt):
    """v(t) = v0 exp(-gamma t / m) for a free particle; velocity Verlet with the drag taken
    at the half-step velocity errs by O(dt) in the exponent."""
    import fix_harness

    gamma, t_end = 0.5, 2.0
    s = Scene([[0.0, 0.0, 0.0]], [[1.0, -2.0, 0.5]], [[0, 0, 0]], 1.0, 1.0,
              lo=(-50, -50, -50), hi=(50, 50, 50), dt=dt)
    mass = np.array([math.pi / 6.0])
    lmp = fix_harness.InProcess(s, mass, np.array([0.5]))
    lmp.command("fix 1 all nve")
    lmp.command(f"fix 2 all viscous {gamma}")
    frames = lmp.run(round(t_end / dt))
    v = frames[max(frames)]["v"][0]
    exact = np.array([1.0, -2.0, 0.5]) * math.exp(-gamma * t_end / mass[0])
    err = np.abs(v - exact).max() / np.abs(exact).max()
    assert err < 2.0 * gamma / mass[0] * dt, err
