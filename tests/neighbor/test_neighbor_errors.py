"""Bad neighbor / neigh_modify input and the run-init checks of the neighbor settings: pylmp
stops with LAMMPS's message."""

import pytest
from pair_harness import Scene, lammps_error, overlapping_pack, pylmp_error

PAIR = ["pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 1", "pair_coeff * *"]

CASES = {
    "negative skin": ["neighbor -1 bin"],
    "unknown style": ["neighbor 0.3 foo"],
    "one argument": ["neighbor 0.3"],
    "skin not a number": ["neighbor x bin"],
    "every 0": ["neigh_modify every 0"],
    "every not integer": ["neigh_modify every 2.5"],
    "negative delay": ["neigh_modify delay -1"],
    "check not boolean": ["neigh_modify check maybe"],
    "unknown keyword": ["neigh_modify foo"],
    "missing value": ["neigh_modify every"],
    "exclude type short": ["neigh_modify exclude type 1"],
    "exclude unknown group": ["neigh_modify exclude group g1 all"],
    "exclude unknown kind": ["neigh_modify exclude foo"],
    "exclude molecule": ["neigh_modify exclude molecule/intra all"],
    "include without first": ["neigh_modify include all"],
    "include unknown group": ["neigh_modify include nogroup"],
    "page below 10x one": ["neigh_modify page 100"] + PAIR + ["run 0"],
    "delay not multiple of every": ["neigh_modify delay 3 every 2"] + PAIR + ["run 0"],
    "exclusion type out of range": ["neigh_modify exclude type 1 5"] + PAIR + ["run 0"],
    "overflow of one": ["neighbor 2.0 bin", "neigh_modify one 3 page 100"] + PAIR + ["run 0"],
}


@pytest.mark.lammps
@pytest.mark.parametrize("case", sorted(CASES))
def test_error_matches_lammps(case, tmp_path):
    x, rad, lo, hi = overlapping_pack(30, 3, seed=1)
    scene = Scene(x, rad, lo, hi, ntypes=2)
    commands = CASES[case]
    assert pylmp_error(scene, commands) == lammps_error(tmp_path, scene, commands)


@pytest.mark.parametrize("command", ["neigh_modify cluster yes"])
def test_unmodelled_options_say_so(command):
    x, rad, lo, hi = overlapping_pack(5, 3, seed=1)
    assert "not modelled by pylmp" in pylmp_error(Scene(x, rad, lo, hi), [command])
