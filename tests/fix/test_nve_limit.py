"""fix nve/limit against LAMMPS: an overlapping pack blown apart with its moves capped (per
atom, and the count of capped speeds); the closed form of the cap; the argument errors."""

import math

import numpy as np
import pytest
from fix_harness import (
    Scene,
    in_process,
    lammps_error,
    lammps_frames,
    pylmp_error,
    pylmp_frames,
    worst_scaled_error,
)

STEPS = 100


@pytest.mark.lammps
def test_nve_limit_matches_lammps(tmp_path, record_property):
    rng = np.random.default_rng(31)
    n = 10
    scene = Scene(rng.uniform(3.0, 7.0, (n, 3)), rng.uniform(-30, 30, (n, 3)),
                  rng.uniform(-3, 3, (n, 3)), rng.uniform(0.8, 1.2, n),
                  rng.uniform(1.0, 3.0, n), dt=0.001)
    commands = ["fix 1 all nve/limit 0.01", "fix 2 all gravity 400.0 vector 0 0 -1",
                "fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 NULL"]
    ref, run = lammps_frames(scene, commands, STEPS, tmp_path, thermo=("f_1",))
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)
    rows = run.thermo()
    assert [float(r["f_1"]) for r in rows] == [ours[int(r["Step"])]["f_1"] for r in rows]
    assert float(rows[-1]["f_1"]) > 100   # the cap did act


def test_nve_limit_caps_the_move():
    scene = Scene([[5.0, 5.0, 5.0]], [[30.0, 40.0, 0.0]], [[0, 0, 0]], 1.0, 1.0)
    run = in_process(scene, np.ones(1), np.full(1, 0.5))
    run.system.dt = 0.01
    run.command("fix 1 all nve/limit 0.1")
    fix = run.system.find_fix("1")
    fix.init()
    a = run.system.atoms
    a.f[:1] = 0.0
    fix.initial_integrate()
    speed = math.hypot(a.v[0, 0], a.v[0, 1])
    assert math.isclose(speed, 10.0, rel_tol=1e-15)
    assert math.isclose(math.dist(a.x[0], (5.0, 5.0, 5.0)), 0.1, rel_tol=1e-14)
    assert fix.compute_scalar() == 1.0


@pytest.mark.lammps
@pytest.mark.parametrize("commands", [
    ["fix 1 all nve/limit"], ["fix 1 all nve/limit 0.1 2"], ["fix 1 all nve/limit x"],
], ids=lambda c: " | ".join(c))
def test_nve_limit_errors(commands, tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)
