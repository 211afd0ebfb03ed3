"""Whole decks through both command lines (``lmp`` and ``python -m pylmp``): thermo (with the
pair virial in the pressure), per-atom dumps, the "Neighbor list info" blocks and the neighbor
statistics of the run summaries must agree."""

import re

import pytest
from pair_harness import Scene, overlapping_pack, pair_commands

from pylmp.compare.command import render
from pylmp.compare.testing import compare_deck

pytestmark = pytest.mark.lammps

DECKS = {
    "3d periodic hertz, two types, frozen, pair/local, newton off": dict(
        dimension=3, boundary="p p p", newton=False, ntypes=2, style="gran/hertz/history",
        extra=["neighbor 0.1 bin", "neigh_modify every 2 delay 4",
               "compute pl all pair/local p4 dist"]),
    "2d hooke, shrink-wrapped y, nsq, newton on": dict(
        dimension=2, boundary="p m p", newton=True, ntypes=1, style="gran/hooke",
        extra=["neighbor 0.1 nsq", "neigh_modify check no every 5",
               "compute pl all pair/local force"]),
    "3d fixed hooke/history, binsize, lost atoms, newton on": dict(
        dimension=3, boundary="f f f", newton=True, ntypes=1, style="gran/hooke/history",
        extra=["neighbor 0.01 bin", "neigh_modify binsize 0.4"]),
}


@pytest.mark.parametrize("name", sorted(DECKS))
def test_deck_agrees_with_lammps(name, tmp_path):
    spec = DECKS[name]
    periodic = [b == "p" for b in spec["boundary"].split()]
    x, rad, lo, hi = overlapping_pack(100, spec["dimension"], seed=6, periodic=periodic)
    scene = Scene(x, rad, lo, hi, dimension=spec["dimension"], boundary=spec["boundary"],
                  newton=spec["newton"], ntypes=spec["ntypes"], dt=4e-4, frozen=[5, 6])
    data = tmp_path / "scene.data"
    data.write_text(scene.data_file())
    deck = scene.head() + spec["extra"] + pair_commands(
        spec["style"], 1, frozen=True, dimension=spec["dimension"]) + [
        "thermo_style custom step atoms ke press pxx pyy pzz pxy pxz pyz",
        "thermo_modify lost ignore format float %.15g", "thermo 20",
        "dump d all custom 40 s.dump id x y z vx vy vz fx fy fz tqx tqy tqz",
        "dump_modify d format float %.17g sort id",
        "run 80", "run 40"]
    report = compare_deck("\n".join(deck) + "\n", tmp_path, files=[data], rtol=1e-10)
    assert report["agree"], render(report)
    logs = [(tmp_path / engine / "log.lammps").read_text() for engine in ("lammps", "pylmp")]
    assert neighbor_lines(logs[1]) == neighbor_lines(logs[0])


def neighbor_lines(log: str) -> list[str]:
    """The info blocks and the summary lines about ghosts and neighbors."""
    keep = []
    block = False
    for line in log.splitlines():
        if line.startswith("Neighbor list info"):
            block = True
        elif block and not line.startswith("  "):
            block = False
        if block or re.match(r"^(Nghost|Neighs|Total # of neighbors|Ave neighs/atom|"
                             r"Neighbor list builds|Dangerous builds)", line):
            keep.append(line)
    assert keep
    return keep
