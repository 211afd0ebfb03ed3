"""fix recenter against LAMMPS: box, fraction, INIT and NULL targets, a shift group, its scalar
and vector; lattice units in a whole deck; its argument errors and warning; the closed form
(the group's centre of mass lands on the target)."""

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

STEPS = 60


def _scene(seed: int, n: int = 8) -> Scene:
    rng = np.random.default_rng(seed)
    diameter = rng.uniform(0.8, 1.2, n)
    x = rng.uniform(3.0, 7.0, (n, 3))
    x[:, 2] = diameter / 2 - rng.uniform(0.01, 0.05, n)
    return Scene(x, rng.uniform(-1, 1, (n, 3)), rng.uniform(-3, 3, (n, 3)), diameter,
                 rng.uniform(1.0, 3.0, n), dt=0.001)


@pytest.mark.lammps
@pytest.mark.parametrize("recenter", [
    "fix 4 low recenter INIT 0.52 NULL units fraction shift all",
    "fix 4 all recenter 5.1 NULL INIT units box shift low",
])
def test_recenter_matches_lammps(recenter, tmp_path):
    scene = _scene(21)
    scene.groups["low"] = [1, 2, 3, 4, 5]
    commands = ["fix 1 all nve/sphere", "fix 2 all gravity 9.8 vector 0 0 -1",
                "fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 NULL",
                recenter]
    ref, run = lammps_frames(scene, commands, STEPS, tmp_path,
                             thermo=("f_4", "f_4[1]", "f_4[2]", "f_4[3]"))
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    assert worst == 0.0, (worst, step, where)
    rows = run.thermo()
    assert len(rows) == STEPS + 1
    for row in rows[1:]:
        step = int(row["Step"])
        for key in ("f_4", "f_4[1]", "f_4[2]", "f_4[3]"):
            assert float(row[key]) == ours[step][key], (step, key)


def test_recenter_puts_the_centre_of_mass_on_the_target():
    scene = _scene(22, n=6)
    run = in_process(scene, np.arange(1.0, 7.0), scene.diameter / 2)
    system = run.system
    run.command("fix 1 all recenter 4.0 NULL 2.5 units box")
    fix = system.find_fix("1")
    a = system.atoms
    before = a.x[:6].copy()
    fix.init()
    fix.initial_integrate()
    m = a.rmass[:6]
    xcm = (a.x[:6] * m[:, None]).sum(axis=0) / m.sum()
    assert math.isclose(xcm[0], 4.0, abs_tol=1e-12) and math.isclose(xcm[2], 2.5, abs_tol=1e-12)
    assert np.array_equal(a.x[:6, 1], before[:, 1])
    assert math.isclose(fix.compute_scalar(), float(np.linalg.norm(fix.shift)), rel_tol=1e-15)


LATTICE_DECK = """units lj
atom_style sphere
boundary p p p
region box block 0 6 0 6 0 6
create_box 1 box
lattice sc 0.6
create_atoms 1 random 20 4821 NULL overlap 0.8
set group all density 1.0
velocity all create 1.0 4928 loop geom
velocity all set 0.5 -0.2 0.1 sum yes
fix 1 all nve/sphere
fix 2 all recenter 2.0 2.0 INIT
thermo_style custom step temp f_2 f_2[1] f_2[2] f_2[3]
thermo_modify format float %.17g
thermo 10
run 40
displace_atoms all move 0.3 0.0 0.2 units box
run 20
"""


def _thermo(text: str) -> list[str]:
    """Every run's thermo block (the second run re-takes INIT at its init)."""
    rows, inside = [], False
    for line in text.splitlines():
        if line.lstrip().startswith("Step"):
            inside = True
        elif line.startswith("Loop time"):
            inside = False
        if inside:
            rows.append(line)
    return rows


@pytest.mark.lammps
def test_recenter_lattice_units_deck(lammps, inprocess):
    ref = lammps(LATTICE_DECK)
    got = inprocess(LATTICE_DECK)
    assert ref.returncode == 0 and got.error is None, got.error
    assert _thermo(got.screen) == _thermo(ref.stdout)


@pytest.mark.lammps
@pytest.mark.parametrize("commands", [
    ["fix 1 all recenter"], ["fix 1 all recenter 1 1"], ["fix 1 all recenter x 1 1"],
    ["fix 1 all recenter init 1 1"], ["fix 1 all recenter 1 1 1 shift foo"],
    ["fix 1 all recenter 1 1 1 units foo"], ["fix 1 all recenter 1 1 1 foo"],
    ["fix 1 all recenter 1 1 1 units box foo"],
], ids=lambda c: " | ".join(c))
def test_recenter_errors(commands, tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)


EMPTY_AND_ORDER = """units lj
atom_style sphere
region b block 0 10 0 10 0 10
create_box 1 b
create_atoms 1 single 1 1 1
create_atoms 1 single 3 3 3
group none empty
{line}
run 0
"""


@pytest.mark.lammps
def test_recenter_empty_group_and_order_warning(lammps, inprocess):
    empty = EMPTY_AND_ORDER.format(line="fix 1 none recenter 1 1 1")
    ref = lammps(empty)
    got = inprocess(empty)
    expected = next(line for line in (ref.stdout + ref.stderr).splitlines() if "ERROR" in line)
    assert got.error == expected.split("ERROR: ")[1].rsplit(" (", 1)[0]
    order = EMPTY_AND_ORDER.format(line="fix 1 all recenter 1 1 1\nfix 2 all nve/sphere")
    warning = "WARNING: Fix recenter should come after all other integration fixes"
    assert warning in lammps(order).stdout
    got = inprocess(order)
    assert got.error is None and warning in got.screen
