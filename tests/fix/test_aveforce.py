"""fix aveforce against LAMMPS: constants, NULL, an equal-style variable, a region; its vector;
its argument errors; and the closed form (every chosen component equal to the mean plus the
added value)."""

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


def _scene(seed: int, n: int = 8) -> Scene:
    rng = np.random.default_rng(seed)
    diameter = rng.uniform(0.8, 1.2, n)
    x = rng.uniform(2.0, 8.0, (n, 3))
    x[:, 2] = diameter / 2 - rng.uniform(0.01, 0.05, n)
    return Scene(x, rng.uniform(-1, 1, (n, 3)), rng.uniform(-3, 3, (n, 3)), diameter,
                 rng.uniform(1.0, 3.0, n), dt=0.001)


@pytest.mark.lammps
def test_aveforce_matches_lammps(tmp_path, record_property):
    scene = _scene(11)
    scene.groups["plate"] = [1, 2, 3, 4, 5]
    commands = ["variable fz equal -0.3+0.1*sin(0.1*step)",
                "region left block 0 6 INF INF INF INF units box",
                "fix 1 all nve/sphere", "fix 2 all gravity 9.8 vector 0 0 -1",
                "fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 NULL",
                "fix 4 plate aveforce 0.2 NULL v_fz region left"]
    ref, run = lammps_frames(scene, commands, STEPS, tmp_path,
                             thermo=("f_4[1]", "f_4[2]", "f_4[3]"))
    ours = pylmp_frames(scene, ref, commands, STEPS,
                        {"fz": lambda s: -0.3 + 0.1 * math.sin(0.1 * s.ntimestep)})
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)
    rows = run.thermo()
    assert len(rows) == STEPS + 1
    for row in rows:
        step = int(row["Step"])
        for k in (1, 2, 3):
            key = f"f_4[{k}]"
            assert math.isclose(float(row[key]), ours[step][key], rel_tol=1e-12,
                                abs_tol=1e-12), (step, key)


def test_aveforce_sets_the_mean_plus_the_value():
    scene = _scene(12, n=6)
    run = in_process(scene, np.ones(scene.n), scene.diameter / 2)
    system = run.system
    f = np.random.default_rng(13).uniform(-2, 2, (6, 3))
    system.atoms.f[:6] = f
    run.command("fix 1 all aveforce 0.5 NULL -1.0")
    fix = system.find_fix("1")
    fix.init()
    fix.post_force()
    got = system.atoms.f[:6]
    mean = f.sum(axis=0) / 6
    assert np.allclose(got[:, 0], mean[0] + 0.5, rtol=0, atol=1e-15)
    assert np.array_equal(got[:, 1], f[:, 1])
    assert np.allclose(got[:, 2], mean[2] - 1.0, rtol=0, atol=1e-15)
    assert np.allclose(fix.foriginal[:3], f.sum(axis=0), rtol=1e-15)
    assert fix.foriginal[3] == 6


@pytest.mark.lammps
@pytest.mark.parametrize("commands", [
    ["fix 1 all aveforce"], ["fix 1 all aveforce 0 0"], ["fix 1 all aveforce x 0 0"],
    ["fix 1 all aveforce 0 0 0 region"], ["fix 1 all aveforce 0 0 0 region r"],
    ["fix 1 all aveforce 0 0 0 foo"], ["fix 1 all aveforce v_a 0 0"],
], ids=lambda c: " | ".join(c))
def test_aveforce_errors(commands, tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)


@pytest.mark.lammps
def test_aveforce_refuses_an_atom_style_variable(tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    commands = ["fix 1 all aveforce v_a 0 0"]
    expected = lammps_error(tmp_path, s, ["variable a atom x"] + commands)
    assert pylmp_error(s, commands, other_styles=("a",)) == expected
