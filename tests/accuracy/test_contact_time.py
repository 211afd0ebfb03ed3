"""The setup note on the shortest contact time and the warning when the timestep resolves
it with too few steps; printed outside LAMMPS's setup lines and thermo tables."""

from __future__ import annotations

import math
import re

import pytest

from pylmp.compare.engines import run_lammps, run_pylmp
from pylmp.contact_time import HERTZ_DURATION, hertz_time, hooke_time


SCENE = """atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 10 0 10 0 10
create_box 1 box
create_atoms 1 single 2 5 5
create_atoms 1 single 4 5 5
set atom 1 diameter {d1}
set atom 2 diameter {d2}
set group all density 1.0
set atom 2 vx {v}
pair_style {pair}
pair_coeff * *
timestep {dt}
fix 1 all nve/sphere
{more}
thermo_style custom step ke
run 10
run 10
"""
NOTE = re.compile(r"^Contact time estimate: shortest t_c = (\S+) \((.*)\): dt/t_c = (\S+), "
                  r"(\S+) steps per contact$", re.M)


def note_of(text: str):
    found = NOTE.findall(text)
    return found


def deck(**kw) -> str:
    values = dict(d1=1.0, d2=1.0, v=0.0, pair="gran/hooke/history 2000 NULL 50 NULL 0.5 0",
                  dt=0.001, more="")
    values.update(kw)
    return SCENE.format(**values)


def test_hooke_note_once_and_outside_the_tables(tmp_path):
    ours = run_pylmp(deck(), tmp_path / "p")
    ref = run_lammps(deck(), tmp_path / "l")
    notes = note_of(ours.stdout)
    assert len(notes) == 1     # the second run describes the same scene: no repeat
    t_c, what, ratio, steps = notes[0]
    expected, _, _ = hooke_time(2000.0, 50.0, math.pi / 12.0)
    assert float(t_c) == pytest.approx(expected, rel=1e-3)
    assert float(steps) == pytest.approx(expected / 0.001, rel=1e-2)
    assert "pair gran/hooke/history, m_eff 0.2618" in what
    assert "WARNING" not in ours.stdout
    lines = ours.stdout.splitlines()
    assert lines.index(next(l for l in lines if l.startswith("Contact time"))) < \
        lines.index("Setting up Verlet run ...")
    assert ours.thermo() == ref.thermo()


def test_smallest_grains_set_the_time(tmp_path):
    ours = run_pylmp(deck(d1=0.2, d2=1.0), tmp_path)
    m1 = math.pi / 6.0 * 0.2 ** 3
    m2 = math.pi / 6.0
    expected, _, _ = hooke_time(2000.0, 50.0, m1 * m2 / (m1 + m2))
    assert float(note_of(ours.stdout)[0][0]) == pytest.approx(expected, rel=1e-3)


def test_too_few_steps_warn(tmp_path):
    ours = run_pylmp(deck(dt=0.006), tmp_path / "few")
    assert "WARNING: Timestep 0.006 resolves the shortest contact (t_c = 0.03751) with only " \
           "6.25 steps: restitution errors near 22%" in ours.stdout
    ours = run_pylmp(deck(dt=0.03), tmp_path / "unstable")
    assert "WARNING: Timestep 0.03 is too large for the shortest contact" in ours.stdout


def test_hertz_uses_the_impact_speed(tmp_path):
    """Twice the fastest grain's speed, or a fall through the box under gravity."""
    pair = "gran/hertz/history 2000 NULL 50 NULL 0.5 0"
    ours = run_pylmp(deck(pair=pair, v=-3.0), tmp_path / "v")
    t_c, what, _, _ = note_of(ours.stdout)[0]
    expected, _ = hertz_time(2000.0, 0.25, math.pi / 12.0, 6.0)
    assert float(t_c) == pytest.approx(expected, rel=1e-3)
    assert "impact speed <= 6" in what
    fall = run_pylmp(deck(pair=pair, more="fix g all gravity 2.0 vector 0 0 -1"),
                     tmp_path / "g")
    expected, _ = hertz_time(2000.0, 0.25, math.pi / 12.0, math.sqrt(2 * 2.0 * 10.0))
    assert float(note_of(fall.stdout)[0][0]) == pytest.approx(expected, rel=1e-3)
    from scipy.integrate import quad

    integral, _ = quad(lambda u: 1.0 / math.sqrt(1.0 - u ** 2.5), 0.0, 1.0)
    assert HERTZ_DURATION == pytest.approx(2.0 * integral, rel=1e-8)


def test_walls_and_no_contacts(tmp_path):
    """One grain and a wall: m_eff is the grain's mass. No pair style and no wall: no note."""
    one = deck(more="fix w all wall/gran hooke 2000 NULL 50 NULL 0 0 zplane 0 NULL")
    for line in ("create_atoms 1 single 4 5 5\n", "set atom 2 diameter 1.0\n",
                 "set atom 2 vx 0.0\n"):
        one = one.replace(line, "")
    ours = run_pylmp(one, tmp_path / "wall")
    expected, _, _ = hooke_time(2000.0, 50.0, math.pi / 6.0)
    t_c, what, _, _ = note_of(ours.stdout)[0]
    assert float(t_c) == pytest.approx(expected, rel=1e-3)
    assert what.startswith("fix w wall/gran")
    empty = ("atom_style sphere\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
             "fix 1 all nve/sphere\nrun 5\n")
    assert not note_of(run_pylmp(empty, tmp_path / "empty").stdout)
