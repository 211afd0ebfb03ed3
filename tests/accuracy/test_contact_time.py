"""The setup note on the shortest contact time and the warning when the timestep resolves
it with too few steps: printed before LAMMPS's setup lines, so thermo tables stay LAMMPS's.
All scenes run in one deck (``clear`` between them), one process per engine."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from pylmp.compare.engines import run_lammps, run_pylmp
from pylmp.contact_time import HERTZ_DURATION, hertz_time, hooke_time

pytestmark = pytest.mark.lammps

SCENE = """clear
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 10 0 10 0 10
create_box 1 box
create_atoms 1 single 2 5 5
{second}
set atom 1 diameter {d1}
set group all density 1.0
set group all vx {v}
pair_style {pair}
pair_coeff * *
timestep {dt}
fix 1 all nve/sphere
{more}
thermo_style custom step ke
run 10
run 10
"""
HOOKE = "gran/hooke/history 2000 NULL 50 NULL 0.5 0"
HERTZ = "gran/hertz/history 2000 NULL 50 NULL 0.5 0"
SCENES = {
    "hooke": {},
    "small grain": {"d1": 0.2},
    "few steps": {"dt": 0.006},
    "unstable": {"dt": 0.03},
    "hertz moving": {"pair": HERTZ, "v": -3.0},
    "hertz falling": {"pair": HERTZ, "more": "fix g all gravity 2.0 vector 0 0 -1"},
    "wall": {"second": "", "more": "fix w all wall/gran hooke 2000 NULL 50 NULL 0 0 zplane 0 NULL"},
}
EMPTY = ("clear\natom_style sphere\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
         "fix 1 all nve/sphere\nrun 5\n")
NOTE = re.compile(r"^Contact time estimate: shortest t_c = (\S+) \((.*)\): dt/t_c = (\S+), "
                  r"(\S+) steps per contact$")
M = math.pi / 6.0   # diameter 1, density 1


def deck() -> str:
    out = []
    for kw in SCENES.values():
        values = dict(second="create_atoms 1 single 4 5 5", d1=1.0, v=0.0, pair=HOOKE,
                      dt=0.001, more="")
        values.update(kw)
        out.append(SCENE.format(**values))
    return "".join(out) + EMPTY


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    work = tmp_path_factory.mktemp("contact_time")
    text = deck()
    ours = run_pylmp(text, work / "pylmp")
    assert ours.returncode == 0, ours.stdout[-2000:]
    return ours, run_lammps(text, work / "lammps")


def blocks(text: str) -> list[list[str]]:
    """The printed lines of each scene (split at each clear's first setup line)."""
    parts = re.split(r"^Created orthogonal box.*$", text, flags=re.M)[1:]
    return [part.splitlines() for part in parts]


def notes(runs):
    ours, _ = runs
    found = []
    for lines in blocks(ours.stdout):
        found.append([NOTE.match(ln).groups() for ln in lines if NOTE.match(ln)])
    return found


def warnings(runs):
    ours, _ = runs
    return [[ln for ln in lines if ln.startswith("WARNING")] for lines in blocks(ours.stdout)]


def test_once_per_scene_and_outside_the_tables(runs):
    ours, ref = runs
    found = notes(runs)
    assert [len(n) for n in found] == [1] * len(SCENES) + [0]   # not repeated by the 2nd run
    assert ours.thermo() == ref.thermo()
    lines = blocks(ours.stdout)[0]
    assert lines.index(next(ln for ln in lines if ln.startswith("Contact time"))) < \
        lines.index("Setting up Verlet run ...")


def test_hooke_and_smallest_grains(runs):
    found = notes(runs)
    t_c, what, ratio, steps = found[0][0]
    expected, _, _ = hooke_time(2000.0, 50.0, M / 2.0)
    assert float(t_c) == pytest.approx(expected, rel=1e-3)
    assert float(ratio) == pytest.approx(0.001 / expected, rel=1e-2)
    assert float(steps) == pytest.approx(expected / 0.001, rel=1e-2)
    assert what == "pair gran/hooke/history, m_eff 0.2618"
    m1 = M * 0.2 ** 3
    expected, _, _ = hooke_time(2000.0, 50.0, m1 * M / (m1 + M))
    assert float(found[1][0][0]) == pytest.approx(expected, rel=1e-3)


def test_too_few_steps_warn(runs):
    found = warnings(runs)
    assert found[0] == []
    assert found[2][0].startswith(
        "WARNING: Timestep 0.006 resolves the shortest contact (t_c = 0.03751) with only 6.25 "
        "steps: restitution errors near 22% (benchmarks/tradeoff); use dt <= t_c/20 or "
        "run_style pylmp/accurate")
    assert found[3][0].startswith("WARNING: Timestep 0.03 is too large for the shortest contact")


def test_hertz_uses_the_impact_speed(runs):
    """Twice the fastest grain's speed, or a fall through the box under gravity."""
    found = notes(runs)
    t_c, what, _, _ = found[4][0]
    expected, _ = hertz_time(2000.0, 0.25, M / 2.0, 6.0)
    assert float(t_c) == pytest.approx(expected, rel=1e-3)
    assert "impact speed <= 6" in what
    expected, _ = hertz_time(2000.0, 0.25, M / 2.0, math.sqrt(2 * 2.0 * 10.0))
    assert float(found[5][0][0]) == pytest.approx(expected, rel=1e-3)
    # 2 * integral_0^1 du / sqrt(1 - u^(5/2)); u = 1 - w^2 takes out the end singularity
    nodes, weights = np.polynomial.legendre.leggauss(40)
    w = 0.5 * (nodes + 1.0)
    integral = np.sum(0.5 * weights * 2.0 * w / np.sqrt(1.0 - (1.0 - w * w) ** 2.5))
    assert HERTZ_DURATION == pytest.approx(2.0 * integral, rel=1e-10)


def test_wall_contact(runs):
    """One grain and a wall: m_eff is the grain's mass."""
    t_c, what, _, _ = notes(runs)[6][0]
    expected, _, _ = hooke_time(2000.0, 50.0, M)
    assert float(t_c) == pytest.approx(expected, rel=1e-3)
    assert what.startswith("fix w wall/gran")
