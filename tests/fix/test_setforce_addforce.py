"""fix setforce and fix addforce against LAMMPS: constants, NULL, equal-style variables, every,
a region; their vectors and energies; their argument errors."""

import math

import numpy as np
import pytest
from fix_harness import (
    Scene,
    lammps_error,
    lammps_frames,
    pylmp_error,
    pylmp_frames,
    worst_scaled_error,
)

STEPS = 100


@pytest.mark.lammps
def test_setforce_matches_lammps(tmp_path, record_property):
    rng = np.random.default_rng(9)
    n = 8
    diameter = rng.uniform(0.8, 1.2, n)
    x = rng.uniform(2.0, 8.0, (n, 3))
    x[:, 2] = diameter / 2 - rng.uniform(0.01, 0.05, n)
    scene = Scene(x, rng.uniform(-1, 1, (n, 3)), rng.uniform(-3, 3, (n, 3)), diameter,
                  rng.uniform(1.0, 3.0, n), dt=0.001)
    scene.groups["driven"] = [1, 2, 3, 4, 5]
    commands = ["variable fx equal 0.5*sin(0.1*step)",
                "region left block 0 5 INF INF INF INF units box",
                "fix 1 all nve/sphere", "fix 2 all gravity 9.8 vector 0 0 -1",
                "fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 NULL",
                "fix 4 driven setforce v_fx NULL 0.0 region left"]
    ref, run = lammps_frames(scene, commands, STEPS, tmp_path,
                             thermo=("f_4[1]", "f_4[2]", "f_4[3]"))
    ours = pylmp_frames(scene, ref, commands, STEPS,
                        {"fx": lambda s: 0.5 * math.sin(0.1 * s.ntimestep)})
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


@pytest.mark.lammps
@pytest.mark.parametrize("commands", [
    ["fix 1 all setforce"], ["fix 1 all setforce 0 0"], ["fix 1 all setforce x 0 0"],
    ["fix 1 all setforce 0 0 0 region"], ["fix 1 all setforce 0 0 0 region r"],
    ["fix 1 all setforce 0 0 0 foo"], ["fix 1 all setforce v_a 0 0"],
    ["fix 1 all setforce NULL NULL NULL", "fix_modify 1 energy yes"],
], ids=lambda c: " | ".join(c))
def test_setforce_errors(commands, tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)


@pytest.mark.lammps
def test_addforce_matches_lammps(tmp_path, record_property):
    rng = np.random.default_rng(10)
    n = 8
    scene = Scene(rng.uniform(2.0, 8.0, (n, 3)), rng.uniform(-1, 1, (n, 3)),
                  rng.uniform(-3, 3, (n, 3)), rng.uniform(0.8, 1.2, n),
                  rng.uniform(1.0, 3.0, n), dt=0.001)
    scene.groups["pushed"] = [1, 3, 5, 7]
    commands = ["variable fz equal -0.2*cos(0.05*step)",
                "region right block 5 INF INF INF INF INF units box",
                "fix 1 all nve/sphere",
                "fix 2 all addforce 0.3 -0.1 0.2",
                "fix_modify 2 energy yes",
                "fix 3 pushed addforce 0.5 0.0 v_fz every 3 region right"]
    ref, run = lammps_frames(scene, commands, STEPS, tmp_path,
                             thermo=("pe", "f_2", "f_3", "f_3[1]", "f_3[2]", "f_3[3]"))
    ours = pylmp_frames(scene, ref, commands, STEPS,
                        {"fz": lambda s: -0.2 * math.cos(0.05 * s.ntimestep)})
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)
    rows = run.thermo()
    assert len(rows) == STEPS + 1
    for row in rows:
        step = int(row["Step"])
        for key in ("f_2", "f_3", "f_3[1]", "f_3[2]", "f_3[3]"):
            assert math.isclose(float(row[key]), ours[step][key], rel_tol=1e-12,
                                abs_tol=1e-12), (step, key)


@pytest.mark.lammps
@pytest.mark.parametrize("commands", [
    ["fix 1 all addforce"], ["fix 1 all addforce 1 1"], ["fix 1 all addforce x 1 1"],
    ["fix 1 all addforce NULL 1 1"], ["fix 1 all addforce 1 1 1 every"],
    ["fix 1 all addforce 1 1 1 every 0"], ["fix 1 all addforce 1 1 1 every x"],
    ["fix 1 all addforce 1 1 1 region"], ["fix 1 all addforce 1 1 1 region r"],
    ["fix 1 all addforce 1 1 1 energy"], ["fix 1 all addforce 1 1 1 energy 3"],
    ["fix 1 all addforce 1 1 1 foo"], ["fix 1 all addforce v_a 1 1"],
    ["fix 1 all addforce 1 1 1 energy v_e"],
], ids=lambda c: " | ".join(c))
def test_addforce_errors(commands, tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)


@pytest.mark.lammps
def test_addforce_energy_needs_an_atom_style_variable(tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    commands = ["fix 1 all addforce 1 1 1 energy v_e"]
    expected = lammps_error(tmp_path, s, ["variable e equal 1.0"] + commands)
    assert pylmp_error(s, commands, {"e": lambda system: 1.0}) == expected


def test_fix_virial_is_not_modelled():
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    message = pylmp_error(s, ["fix 1 all addforce 1 1 1", "fix_modify 1 virial yes"])
    assert "exists in LAMMPS but is not modelled by pylmp" in message
