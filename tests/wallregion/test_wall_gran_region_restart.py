"""Restart files with fix wall/gran/region: grains in a rotating block with hooke/history wall
and pair contacts. The file pylmp writes is byte-identical to LAMMPS's (the region's motion
record and each atom's contact slots: count, then face and shear history per slot), and a run
continued from either engine's file prints the same thermo as LAMMPS's continuation and as the
uninterrupted run."""

import pytest
from wallregion_harness import grains_inside

from pylmp.compare.engines import run_lammps, run_pylmp

pytestmark = pytest.mark.lammps

SETUP = """variable theta equal 8.0*step*dt
region W block -3 3 -3 3 0.5 9 rotate v_theta 0 0 0 0 0 1
neighbor 0.3 bin
neigh_modify delay 0
comm_modify vel yes
"""
FIXES = """fix 1 all nve/sphere
fix 2 all gravity 8.0 vector 0 0 -1
fix w all wall/gran/region hooke/history 2000.0 NULL 50.0 NULL 0.4 1 region W
thermo_style custom step ke pe
thermo_modify format float %20.15g
thermo 10
"""
PAIR = "pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.4 1\npair_coeff * *\n"
CONTINUE = "read_restart end.restart\n" + SETUP + FIXES + "run 60\n"


def _ok(run):
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    return run


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    root = tmp_path_factory.mktemp("wallregion_restart")
    scene = grains_inside(lambda p, r: abs(p[0]) < 2.0 - r and abs(p[1]) < 2.0 - r
                          and 0.5 + r < p[2] < 5, 25, seed=5)
    deck = ("\n".join(scene.head()) + "\n" + SETUP + PAIR + FIXES
            + "run 150\nwrite_restart end.restart\nrun 60\n")
    data = root / "scene.data"
    data.write_text(scene.data_file())
    return (root, _ok(run_lammps(deck, root / "lammps", files=[data])),
            _ok(run_pylmp(deck, root / "pylmp", files=[data])))


def test_file_is_lammps_bytes(written):
    root, _, _ = written
    theirs = (root / "lammps" / "end.restart").read_bytes()
    assert (root / "pylmp" / "end.restart").read_bytes() == theirs
    # the per-atom blocks hold contact slots: some grain touches the walls when written
    assert b"wall/gran/region" in theirs


@pytest.mark.parametrize("writer", ["lammps", "pylmp"])
def test_continuation(written, writer):
    root, lammps_run, pylmp_run = written
    source = root / writer / "end.restart"
    ref = _ok(run_lammps(CONTINUE, root / f"ref_{writer}", files=[source]))
    got = _ok(run_pylmp(CONTINUE, root / f"got_{writer}", files=[source]))
    assert got.thermo() == ref.thermo()
    assert ref.thermo() == lammps_run.thermo()[-7:]
    for text in ("Resetting global fix info from restart file:\n"
                 "  fix style: wall/gran/region, fix ID: w",
                 "Resetting peratom fix info from restart file:\n"
                 "  fix style: wall/gran/region, fix ID: w"):
        assert text in ref.stdout and text in got.stdout
