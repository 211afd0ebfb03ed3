"""fix freeze and fix enforce2d against LAMMPS, with walls and gravity loading the atoms."""

import math

import numpy as np
import pytest
from fix_harness import Scene, lammps_frames, pylmp_frames, worst_scaled_error

pytestmark = pytest.mark.lammps

STEPS = 100


def test_freeze_zeroes_force_and_torque_and_reports_them(tmp_path, record_property):
    rng = np.random.default_rng(3)
    n = 6
    diameter = rng.uniform(0.8, 1.2, n)
    x = rng.uniform(2.0, 8.0, (n, 3))
    x[:, 2] = diameter / 2 - rng.uniform(0.01, 0.05, n)     # all pressed into the floor
    v = rng.uniform(-1.0, 1.0, (n, 3))
    omega = rng.uniform(-3.0, 3.0, (n, 3))
    scene = Scene(x, v, omega, diameter, rng.uniform(1.0, 3.0, n), dt=0.001)
    scene.groups["frozen"] = [2, 5]
    commands = ["fix 1 all nve/sphere", "fix 2 all gravity 9.8 vector 0 0 -1",
                "fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 NULL",
                "fix 4 frozen freeze"]
    ref, run = lammps_frames(scene, commands, STEPS, tmp_path,
                             thermo=("f_4[1]", "f_4[2]", "f_4[3]"))
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)
    frozen = np.array(scene.groups["frozen"]) - 1
    for s in ours:
        assert np.all(ours[s]["f"][frozen] == 0.0) and np.all(ours[s]["torque"][frozen] == 0.0)
    rows = run.thermo()
    assert len(rows) == STEPS + 1
    for row in rows:
        step = int(row["Step"])
        for k in (1, 2, 3):
            key = f"f_4[{k}]"
            assert math.isclose(float(row[key]), ours[step][key], rel_tol=1e-12,
                                abs_tol=1e-12), (step, key)
    # the reported force is the gravity + wall force the frozen grains felt
    assert ours[STEPS]["f_4[3]"] != 0.0


def test_enforce2d_keeps_a_2d_wall_scene_in_plane(tmp_path, record_property):
    rng = np.random.default_rng(4)
    n = 6
    diameter = rng.uniform(0.8, 1.2, n)
    x = np.zeros((n, 3))
    x[:, 0] = rng.uniform(2.0, 8.0, n)
    x[:, 1] = diameter / 2 - rng.uniform(0.01, 0.05, n)
    # out-of-plane motion that enforce2d removes at setup
    v = rng.uniform(-1.0, 1.0, (n, 3))
    omega = rng.uniform(-3.0, 3.0, (n, 3))
    scene = Scene(x, v, omega, diameter, rng.uniform(1.0, 3.0, n), lo=(0, 0, -0.5),
                  hi=(10, 10, 0.5), dimension=2, boundary="f f p", dt=0.001)
    commands = ["fix 1 all nve/sphere disc", "fix 2 all gravity 9.8 spherical 0.0 150.0",
                "fix 3 all wall/gran hertz/history 200000.0 NULL 50.0 NULL 0.5 1 yplane 0 NULL",
                "fix 4 all enforce2d"]
    ref, _ = lammps_frames(scene, commands, STEPS, tmp_path)
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)
    for s in ours:
        state = ours[s]
        assert np.all(state["v"][:, 2] == 0.0) and np.all(state["f"][:, 2] == 0.0)
        assert np.all(state["omega"][:, :2] == 0.0) and np.all(state["torque"][:, :2] == 0.0)
