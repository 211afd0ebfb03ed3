"""fix lineforce and fix planeforce against LAMMPS (grains falling onto a wall and each other
constrained to lines or planes, per atom), their closed forms, their argument errors."""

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
@pytest.mark.parametrize("constraint", ["lineforce 1 0 -2", "planeforce 0 1 1"])
def test_matches_lammps(constraint, tmp_path, record_property):
    rng = np.random.default_rng(61)
    n = 8
    diameter = rng.uniform(0.8, 1.2, n)
    x = rng.uniform(2.0, 8.0, (n, 3))
    x[:, 2] = diameter / 2 - rng.uniform(0.01, 0.05, n)
    scene = Scene(x, rng.uniform(-1, 1, (n, 3)), rng.uniform(-3, 3, (n, 3)), diameter,
                  rng.uniform(1.0, 3.0, n), dt=0.001)
    scene.groups["held"] = [2, 3, 5, 7]
    commands = ["fix 1 all nve/sphere", "fix 2 all gravity 9.8 vector 0 0 -1",
                "fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 NULL",
                f"fix 4 held {constraint}"]
    ref, _ = lammps_frames(scene, commands, STEPS, tmp_path)
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)


@pytest.mark.parametrize("style, kept", [("lineforce", [0.696, 0.0, 0.928]),
                                         ("planeforce", [2.304, -2.0, -1.728])])
def test_projection(style, kept):
    scene = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    run = in_process(scene, np.ones(1), np.full(1, 0.5))
    run.command(f"fix 1 all {style} 3 0 4")
    fix = run.system.find_fix("1")
    a = run.system.atoms
    a.f[0] = (3.0, -2.0, -0.8)
    fix.post_force()
    assert np.allclose(a.f[0], kept, rtol=0, atol=1e-15)


@pytest.mark.lammps
@pytest.mark.parametrize("commands", [
    ["fix 1 all lineforce"], ["fix 1 all lineforce 1 0"], ["fix 1 all lineforce 0 0 0"],
    ["fix 1 all lineforce x 0 0"], ["fix 1 all planeforce 0 0 0"],
    ["fix 1 all planeforce 1 1 0 3"], ["fix 1 all planeforce 1 0 0", "fix_modify 1 respa 1"],
    ["fix 1 all lineforce 1 0 0", "fix_modify 1 respa 1", "fix_modify 1 energy yes"],
], ids=lambda c: " | ".join(c))
def test_errors(commands, tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)
