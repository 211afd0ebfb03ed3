"""fix spring against LAMMPS: tether (with a NULL dimension) and couple of two groups that
share an atom, per atom with the energy and force vector in thermo; the closed form of a
tether; the argument errors."""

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
@pytest.mark.parametrize("spring", ["tether 20.0 5.0 NULL 4.0 0.5",
                                    "couple right 15.0 1.0 0.0 NULL 0.2"])
def test_spring_matches_lammps(spring, tmp_path, record_property):
    rng = np.random.default_rng(71)
    n = 8
    scene = Scene(rng.uniform(2.0, 8.0, (n, 3)), rng.uniform(-1, 1, (n, 3)),
                  rng.uniform(-3, 3, (n, 3)), rng.uniform(0.8, 1.2, n),
                  rng.uniform(1.0, 3.0, n), dt=0.001)
    scene.groups["left"] = [1, 2, 3, 4]
    scene.groups["right"] = [4, 5, 6, 7, 8]
    commands = ["fix 1 all nve/sphere", f"fix 4 left spring {spring}",
                "fix_modify 4 energy yes"]
    thermo = ("f_4", "f_4[1]", "f_4[2]", "f_4[3]", "f_4[4]")
    ref, run = lammps_frames(scene, commands, STEPS, tmp_path, thermo=thermo)
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)
    for row in run.thermo():
        step = int(row["Step"])
        for key in thermo:
            assert math.isclose(float(row[key]), ours[step][key], rel_tol=1e-10,
                                abs_tol=1e-12), (step, key)


def test_tether_pulls_the_center_of_mass():
    scene = Scene([[4.0, 5.0, 5.0], [6.0, 5.0, 5.0]], [[0, 0, 0]] * 2, [[0, 0, 0]] * 2,
                  1.0, 1.0)
    run = in_process(scene, np.array([1.0, 3.0]), np.full(2, 0.5))
    run.command("fix 1 all spring tether 2.0 5.0 5.0 5.0 0.0")
    fix = run.system.find_fix("1")
    fix.init()
    a = run.system.atoms
    a.f[:2] = 0.0
    fix.post_force()
    # xcm = 5.5: the spring force -2 * 0.5 = -1 along x, shared by mass (1/4 and 3/4)
    assert np.allclose(a.f[:2, 0], [-0.25, -0.75], rtol=1e-15)
    assert fix.compute_scalar() == 0.25
    assert fix.compute_vector(3) == 1.0


@pytest.mark.lammps
@pytest.mark.parametrize("commands", [
    ["fix 1 all spring tether 1 0 0 0"], ["fix 1 all spring tether 1 0 0 0 -1"],
    ["fix 1 all spring tether x 0 0 0 1"], ["fix 1 all spring couple nog 1 0 0 0 1"],
    ["fix 1 all spring couple all 1 0 0 0 1"], ["fix 1 all spring bad 1 0 0 0 1"],
    ["fix 1 all spring tether 1 0 0 0 1 2"], ["fix 1 all spring couple g2 1 0 0 0"],
    ["fix 1 all spring tether 1 q 0 0 1"],
], ids=lambda c: " | ".join(c))
def test_spring_errors(commands, tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    s.groups["g2"] = [1]
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)
