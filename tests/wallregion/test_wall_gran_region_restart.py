"""Restart files with fix wall/gran/region: grains in a rotating block with hooke/history wall
and pair contacts. The file pylmp writes is byte-identical to LAMMPS's (the region's motion
record and each atom's contact slots: count, then face and shear history per slot), and a run
continued from either engine's file prints the same thermo as LAMMPS's continuation and as the
uninterrupted run."""

import numpy as np
import pytest
from setup_harness import lammps_runs
from shared_harness import run_deck
from wallregion_harness import grains_inside

from pylmp.compare.engines import run_lammps, run_pylmp
from pylmp.styles.pair.gran_common import GranularPair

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


# region styles whose restart records and slot counts (Region::tmax, in the file's largest
# per-atom block) differ: sub-regions of union/intersect, side out, dynamic sub-regions
REGIONS = {
    "sphere": "region W sphere 0 0 4 4.5\n",
    "cylinder_out": ("region c cylinder z 0 0 1 -1 11 side out\n"
                     "region b block -4 4 -4 4 0 9\nregion W intersect 2 b c\n"),
    "funnel": ("region cyl cylinder z 0 0 4 5 10 side in open 1 open 2\n"
               "region cone cone z 0 0 1.5 4 1 5 side in open 1 open 2\n"
               "region W union 2 cyl cone\n"),
    "mixer": ("variable theta equal 30.0*step*dt\n"
              "region cyl cylinder z 0 0 4 0 10 side in\n"
              "region b1 block -3 3 -0.5 0.5 0 2 side out rotate v_theta 0 0 0 0 0 1\n"
              "region b2 block -0.5 0.5 -3 3 0 1.9 side out rotate v_theta 0 0 0 0 0 1\n"
              "region W intersect 3 cyl b1 b2 side in\n"),
}


@pytest.fixture(scope="module")
def region_files(tmp_path_factory):
    root = tmp_path_factory.mktemp("wallregion_restart_styles")
    scene = grains_inside(lambda p, r: np.hypot(p[0], p[1]) < 1.5 and 1.2 < p[2] < 6, 15,
                          seed=8, speed=1.0)
    neighbors = "neighbor 0.3 bin\nneigh_modify delay 0\ncomm_modify vel yes\n"
    decks = {name: ("\n".join(scene.head()) + "\n" + setup + neighbors + PAIR + FIXES
                    + "run 120\nwrite_restart {dir}/end.restart\n")
             for name, setup in REGIONS.items()}
    # without a history model the fix keeps the region's record only (no per-atom blocks)
    decks["sphere_hooke"] = decks["sphere"].replace("wall/gran/region hooke/history",
                                                    "wall/gran/region hooke")
    files = {"scene.data": scene.data_file()}
    ref = lammps_runs(decks, root, files)
    # LAMMPS's batch process numbers the pair history fixes NEIGH_HISTORY_HH0, 1, ... deck by
    # deck (a count per process): so does this one, from 0
    GranularPair.instances = 0
    ours = {name: run_deck(deck.replace("{dir}", str(root / "pylmp" / name)),
                           root / "pylmp" / name, files) for name, deck in decks.items()}
    return ref, ours


@pytest.mark.parametrize("name", [*REGIONS, "sphere_hooke"])
def test_file_is_lammps_bytes_for_region_styles(region_files, name):
    ref, ours = region_files
    assert ref[name].error is None and ours[name].error is None
    theirs = (ref[name].workdir / "end.restart").read_bytes()
    assert (ours[name].workdir / "end.restart").read_bytes() == theirs


def test_region_unlike_the_file_resets_its_motion(written, tmp_path):
    """The continuation defines W as another style: both engines warn and run on."""
    root, _, _ = written
    source = root / "lammps" / "end.restart"
    deck = CONTINUE.replace("region W block -3 3 -3 3 0.5 9 rotate v_theta 0 0 0 0 0 1",
                            "region W sphere 0 0 4 4.5").replace("run 60", "run 20")
    ref = _ok(run_lammps(deck, tmp_path / "lammps", files=[source]))
    got = _ok(run_pylmp(deck, tmp_path / "pylmp", files=[source]))
    warning = ("WARNING: Region properties for region W are inconsistent with restart file, "
               "resetting its motion")
    assert warning in ref.stdout and warning in got.stdout
    assert got.thermo() == ref.thermo()
