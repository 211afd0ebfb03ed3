"""Stability at the extremes, per atom against LAMMPS (scaled error <= 1e-10 in every dump
frame): contact stiffness over eight decades with the timestep scaled to it, no and huge
friction, elastic contacts, overlaps up to 80% of the smaller radius, radii spanning 1:20, SI
units with 100-micron beads, 2d, frozen grains as walls, zero atoms, run 0. All scenes run in
one deck (``clear`` between them), one process per engine."""

from __future__ import annotations

import math

import pytest
from scenes import Block, Pack

from pylmp.compare.testing import compare_deck

pytestmark = pytest.mark.lammps

BLOCKS = {
    **{f"kn{int(math.log10(kn))}": Block(Pack(f"kn{int(math.log10(kn))}", seed=2), kn=kn)
       for kn in (1e2, 1e4, 1e6, 1e8, 1e10)},
    "hertz_kn2": Block(Pack("hertz_kn2", seed=3), pair="gran/hertz/history", kn=1e2),
    "hertz_kn10": Block(Pack("hertz_kn10", seed=3), pair="gran/hertz/history", kn=1e10),
    "xmu0": Block(Pack("xmu0", spin=3.0, seed=4), xmu=0.0),
    "xmu1e4": Block(Pack("xmu1e4", spin=3.0, seed=4), xmu=1e4),
    # no wall: fix wall/gran divides gamma_t by gamma_n (0/0, see tests/extremes/test_guards)
    "elastic_hooke": Block(Pack("elastic_hooke", seed=5), gamman=0.0, wall=False),
    "elastic_hertz": Block(Pack("elastic_hertz", seed=5), pair="gran/hertz/history",
                           gamman=0.0, wall=False),
    "overlap80": Block(Pack("overlap80", n=12, diameters=(0.6, 1.0), overlap=0.8, speed=0.1,
                            box=(5.0, 5.0, 5.0), seed=6), nsteps=120),
    "overlap80_hertz": Block(Pack("overlap80_hertz", n=12, diameters=(0.6, 1.0), overlap=0.8,
                                  speed=0.1, box=(5.0, 5.0, 5.0), seed=6),
                             pair="gran/hertz/history", nsteps=120),
    "radii1to20": Block(Pack("radii1to20", n=40, diameters=(0.1, 0.25, 0.5, 1.0, 2.0),
                             box=(6.0, 6.0, 6.0), overlap=0.05, seed=7), nsteps=300),
    "si_beads": Block(Pack("si_beads", diameters=(1e-4,), density=2500.0, speed=0.01,
                           box=(6e-4, 6e-4, 6e-4), overlap=0.02, seed=8),
                      units="si", kn=1e3, skin=2e-5, gravity=9.81),
    "two_d": Block(Pack("two_d", n=20, dimension=2, box=(8.0, 8.0, 1.0), seed=9),
                   gravity=1.0),
    "frozen_floor": Block(Pack("frozen_floor", n=12, box=(4.0, 4.0, 5.0), frozen_layer=True,
                               seed=10), gravity=1.0, wall=False, nsteps=300),
}

EMPTY = """clear
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 4 0 4 0 4
create_box 1 box
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 4
dump d all custom 5 zero_atoms.dump id x y z vx fx
run 10
undump d
"""
RUN0 = """clear
atom_style sphere
boundary p p f
comm_modify vel yes
read_data kn4.data
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
dump d all custom 1 run_zero.dump id x y z vx fx omegax tqz
dump_modify d format float %.17g sort id
run 0
"""


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    work = tmp_path_factory.mktemp("extremes")
    files = []
    lines = []
    for name, block in BLOCKS.items():
        path = work / f"{name}.data"
        path.write_text(block.pack.data())
        files.append(path)
        lines += block.lines(path.name)
    deck = "\n".join(lines) + "\n" + EMPTY + RUN0
    return compare_deck(deck, work / "runs", files=files)


@pytest.mark.parametrize("name", [*BLOCKS, "zero_atoms", "run_zero"])
def test_scene_agrees_per_atom(report, name):
    frames = report["dumps"][f"{name}.dump"]
    assert frames, "no frames"
    worst = max(f["worst_scaled_error"] for f in frames)
    assert worst <= 1e-10, frames


def test_thermo_agrees(report):
    thermo = report["thermo"]
    assert thermo["rows_missing"] == 0
    assert thermo["rows_compared"] >= 3 * len(BLOCKS)
    assert max(thermo["worst_relative_difference"].values(), default=0.0) <= 1e-10, thermo
