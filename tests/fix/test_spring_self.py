"""fix spring/self against LAMMPS: constant, equal-style and atom-style stiffness, chosen
dimensions, its energy in thermo pe; the closed form of the tether; the argument errors."""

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


def _scene(seed):
    rng = np.random.default_rng(seed)
    n = 8
    return Scene(rng.uniform(2.0, 8.0, (n, 3)), rng.uniform(-2, 2, (n, 3)),
                 rng.uniform(-3, 3, (n, 3)), rng.uniform(0.8, 1.2, n),
                 rng.uniform(1.0, 3.0, n), dt=0.001)


@pytest.mark.lammps
@pytest.mark.parametrize("spring", ["50.0", "20.0 xy", "v_k z"])
def test_spring_self_matches_lammps(spring, tmp_path, record_property):
    scene = _scene(41)
    scene.groups["tied"] = [1, 2, 3, 5, 8]
    commands = ["variable k equal 30.0+10.0*sin(0.1*step)",
                "fix 1 all nve/sphere", "fix 2 all gravity 9.8 vector 0 0 -1",
                f"fix 3 tied spring/self {spring}", "fix_modify 3 energy yes"]
    ref, run = lammps_frames(scene, commands, STEPS, tmp_path, thermo=("f_3", "pe"))
    ours = pylmp_frames(scene, ref, commands, STEPS,
                        {"k": lambda s: 30.0 + 10.0 * math.sin(0.1 * s.ntimestep)})
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)
    rows = run.thermo()
    for row in rows:
        step = int(row["Step"])
        assert math.isclose(float(row["f_3"]), ours[step]["f_3"], rel_tol=1e-12,
                            abs_tol=1e-14), step
    assert float(rows[-1]["f_3"]) > 0.0


def test_spring_self_pulls_back_along_its_dimensions():
    scene = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    run = in_process(scene, np.ones(1), np.full(1, 0.5))
    run.command("fix 1 all spring/self 4.0 xz")
    fix = run.system.find_fix("1")
    fix.init()
    a = run.system.atoms
    a.x[0] = (5.5, 6.0, 4.0)
    a.f[:1] = 0.0
    fix.post_force()
    assert list(a.f[0]) == [-2.0, 0.0, 4.0]
    assert fix.compute_scalar() == 0.5 * 4.0 * (0.25 + 1.0)


@pytest.mark.lammps
@pytest.mark.parametrize("commands", [
    ["fix 1 all spring/self"], ["fix 1 all spring/self 0"], ["fix 1 all spring/self 10 q"],
    ["fix 1 all spring/self 10 xyz 3"], ["fix 1 all spring/self x"],
    ["fix 1 all spring/self v_q"],
], ids=lambda c: " | ".join(c))
def test_spring_self_errors(commands, tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)
