"""fix wall/gran/region's bad arguments and run-time checks: pylmp stops with LAMMPS's ERROR
text (LAMMPS runs of the same decks in one batch; the two decks that crash LAMMPS's library
while it tears the half-built fix down run in lmp). A region re-defined between runs warns and
starts its motion over."""

import numpy as np
import pytest
from setup_harness import lammps_runs, pylmp_run
from shared_harness import first_error_line

from pylmp.compare.engines import run_lammps

pytestmark = pytest.mark.lammps

BOX = ("units lj\natom_style sphere\nboundary f f f\nregion box block 0 10 0 10 0 10\n"
       "create_box 1 box\ncreate_atoms 1 single 5 5 0.45\ncreate_atoms 1 single 3 3 5\n"
       "set group all diameter 1.0 density 1.0\nregion R block 0 10 0 10 0 10\n")
W = "fix 1 all wall/gran/region"
HOOKE = "hooke 2000 NULL 50 NULL 0.5 1"
CASES = {
    "no_args": W,
    "model_only": f"{W} hooke",
    "too_few_coeffs": f"{W} hooke 1 1 1 1 0.5 1",
    "bad_model": f"{W} foo 1 1 1 1 0.5 1 region R",
    "negative_kn": f"{W} hooke -1 1 1 1 0.5 1 region R",
    "bad_dampflag": f"{W} hooke 1 1 1 1 0.5 2 region R",
    "no_wall": f"{W} {HOOKE}",
    "region_no_id": f"{W} {HOOKE} region",
    "wiggle": f"{W} {HOOKE} region R wiggle z 1 1",
    "shear": f"{W} {HOOKE} region R shear x 1",
    "wiggle_and_shear": f"{W} {HOOKE} region R wiggle z 1 1 shear x 1",
    "unknown_keyword": f"{W} {HOOKE} region R foo",
    "second_region": f"{W} {HOOKE} region R region R",
    "temperature": f"{W} {HOOKE} region R temperature 1",
    "wall_gran_region_word": f"fix 1 all wall/gran {HOOKE} region R",
    "fix_modify_energy": f"{W} {HOOKE} region R\nfix_modify 1 energy yes",
    "fix_modify_virial": f"{W} {HOOKE} region R\nfix_modify 1 virial yes",
    "region_deleted": f"{W} {HOOKE} region R\nregion R delete\nrun 0",
    "too_many_contacts": ("region T block 4.7 5.3 4.7 5.3 0 10\n"
                          f"{W} {HOOKE} region T\nrun 0"),
    "accepted": f"{W} hooke/history 2000 NULL 50 NULL 0.5 1 limit_damping region R contacts"
                "\nrun 0 post no",
}
# the decks LAMMPS's library does not survive: lmp prints their ERROR line
LMP_CASES = {"missing_region": f"{W} {HOOKE} region Q", "plane_wall": f"{W} {HOOKE} xplane 0 1",
             "granular_without_tangential": f"{W} granular hooke 1000 50 region R",
             "granular_unknown_keyword": f"{W} granular hooke 1000 50 tangential "
                                         "linear_nohistory 1 0.5 foo region R"}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    decks = {name: BOX + text + "\n" for name, text in CASES.items()}
    return lammps_runs(decks, tmp_path_factory.mktemp("wallregion_errors"))


@pytest.mark.parametrize("name", list(CASES))
def test_same_error_as_lammps(name, reference, tmp_path):
    got = pylmp_run(BOX + CASES[name] + "\n", tmp_path)
    assert got.error == reference[name].error


@pytest.mark.parametrize("name", list(LMP_CASES))
def test_same_error_as_lmp(name, tmp_path):
    ref = run_lammps(BOX + LMP_CASES[name] + "\nrun 0\n", tmp_path / "lammps")
    expected = first_error_line(ref.stdout + ref.stderr)
    assert expected is not None
    got = pylmp_run(BOX + LMP_CASES[name] + "\nrun 0\n", tmp_path / "pylmp")
    assert got.error == expected


def test_redefined_region_warns_and_restarts_its_motion(tmp_path):
    """LAMMPS compares region pointers, so whether it warns depends on where the allocator
    puts the new region; pylmp warns at every re-definition, and the new region's motion
    starts from rest (Region::reset_vel)."""
    deck = (BOX + "variable d equal 0.01*step\n"
            f"{W} hooke/history 2000 NULL 50 NULL 0.5 1 region R\nrun 3 post no\n"
            "region R delete\nregion R block 0 10 0 10 0 9 move v_d NULL NULL\n"
            "run 2 post no\nrun 2 post no\n")
    got = pylmp_run(deck, tmp_path)
    assert got.error is None
    warning = ("WARNING: Region properties for region R changed between runs, resetting its "
               "motion")
    assert got.lines.count(warning) == 1
    region = got.lmp.system.regions["R"]
    assert np.allclose(region.prev[:3], [0.07, 0.0, 0.0])


def test_only_group_atoms_the_region_matches_feel_the_wall(tmp_path):
    """Atom 1 (in the group) touches the floor, atom 2 (not in it) too, atom 3 (in it) lies
    outside the region W: LAMMPS's forces on all three, and pylmp's, after run 0."""
    deck = ("units lj\natom_style sphere\nboundary f f f\nregion box block 0 10 0 10 0 10\n"
            "create_box 1 box\ncreate_atoms 1 single 5 5 0.45\ncreate_atoms 1 single 3 3 0.45\n"
            "create_atoms 1 single 8 8 0.45\nset group all diameter 1.0 density 1.0\n"
            "group g id 1 3\nregion W block 0 7 0 7 0 10\n"
            f"fix 1 g wall/gran/region {HOOKE} region W contacts\n"
            "dump d all custom 1 {dir}/f.dump id fx fy fz f_1[1] f_1[2] f_1[3] f_1[4] f_1[5] "
            "f_1[6] f_1[7] f_1[8]\ndump_modify d format float %.17g sort id\nrun 0\n")
    ref = lammps_runs({"group": deck}, tmp_path)["group"]
    got = pylmp_run(deck, tmp_path / "pylmp")
    assert ref.error is None and got.error is None
    theirs = (ref.workdir / "f.dump").read_text().splitlines()
    ours = (got.workdir / "f.dump").read_text().splitlines()
    assert ours[9:] == theirs[9:]
    assert theirs[9].split()[3] != "0" and theirs[10].split()[1:] == ["0"] * 11


def test_no_normal_damping_is_diagnosed(tmp_path):
    """gamma_n = 0: the classic wall's gamma_t/gamma_n is 0/0 (LAMMPS runs on with NaN
    forces); pylmp stops at the first non-finite force and names the fix."""
    deck = (BOX + "fix 0 all nve/sphere\n"
            f"{W} hooke/history 2000 NULL 0 NULL 0.5 1 region R\nrun 20\n")
    got = pylmp_run(deck, tmp_path)
    assert got.error is not None and "fix 1 wall/gran/region has gamma_n = 0" in got.error
