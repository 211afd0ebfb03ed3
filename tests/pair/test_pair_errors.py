"""Bad pair_style / pair_coeff input and run-time requirements: pylmp stops with LAMMPS's
message (LAMMPS is run on the same deck to read it)."""

import numpy as np
import pytest
from pair_harness import (
    InProcess,
    Scene,
    error_message,
    lammps_error,
    overlapping_pack,
    pylmp_error,
)

from pylmp.compare.engines import run_lammps
from pylmp.errors import LammpsError

OK = "pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 1"

CASES = {
    "too few args": ["pair_style gran/hooke 1 2 3"],
    "xmu above 1e4": ["pair_style gran/hooke 1 NULL 3 NULL 2e4 1"],
    "negative xmu": ["pair_style gran/hertz/history 1 NULL 3 NULL -0.5 1"],
    "dampflag 2": ["pair_style gran/hooke/history 1 NULL 3 NULL 0.5 2"],
    "dampflag not integer": ["pair_style gran/hooke 1 NULL 3 NULL 0.5 0.5"],
    "negative kn": ["pair_style gran/hooke -1 NULL 3 NULL 0.5 1"],
    "negative kt": ["pair_style gran/hertz/history 1 -1 3 NULL 0.5 1"],
    "negative gamma_t": ["pair_style gran/hooke 1 NULL 3 -2 0.5 1"],
    "kn not a number": ["pair_style gran/hooke x NULL 3 NULL 0.5 1"],
    "NULL kn": ["pair_style gran/hooke NULL NULL 3 NULL 0.5 1"],
    "NULL gamma_n": ["pair_style gran/hooke 1 NULL NULL NULL 0.5 1"],
    "unknown 7th arg": ["pair_style gran/hooke 1 NULL 3 NULL 0.5 1 foo"],
    "8 args": ["pair_style gran/hertz/history 1 NULL 3 NULL 0.5 1 limit_damping 3"],
    "no style name": ["pair_style"],
    "coeff with a coefficient": [OK, "pair_coeff 1 1 1.0"],
    "coeff type out of range": [OK, "pair_coeff 3 3"],
    "coeff one type": [OK, "pair_coeff 1"],
    "coeff without style": ["pair_coeff * *"],
    "coeff bad range": [OK, "pair_coeff a *"],
    "coeffs not set": [OK, "run 0"],
    "only mixed coeff set": [OK, "pair_coeff 1 2", "run 0"],
    "ghost velocities off": ["comm_modify vel no", OK, "pair_coeff * *", "run 0"],
}


@pytest.mark.lammps
@pytest.mark.parametrize("case", sorted(CASES))
def test_error_matches_lammps(case, tmp_path):
    x, rad, lo, hi = overlapping_pack(10, 3, seed=1)
    scene = Scene(x, rad, lo, hi, ntypes=2)
    commands = CASES[case]
    assert pylmp_error(scene, commands) == lammps_error(tmp_path, scene, commands)


def test_reversed_type_pair_is_accepted():
    x, rad, lo, hi = overlapping_pack(10, 3, seed=1)
    scene = Scene(x, rad, lo, hi, ntypes=2)
    with pytest.raises(AssertionError, match="pylmp accepted"):
        pylmp_error(scene, [OK, "pair_coeff 2 1", "pair_coeff 1 1", "pair_coeff 2 2",
                            "run 0"])


@pytest.mark.lammps
def test_atom_style_without_radius_is_refused_as_lammps_does(tmp_path):
    """The default atom style (atomic) has no radius, per-atom mass or omega (pylmp itself
    refuses atomic boxes, so its pair style is checked in-process)."""
    deck = "\n".join(["region b block 0 5 0 5 0 5", "create_box 1 b", "comm_modify vel yes",
                      OK, "pair_coeff * *", "mass 1 1.0", "run 0"]) + "\n"
    theirs = run_lammps(deck, tmp_path / "lammps")
    x, rad, lo, hi = overlapping_pack(10, 3, seed=1)
    lmp = InProcess(Scene(x, rad, lo, hi), np.ones(10), rad)
    lmp.system.atom_style = None
    for line in (OK, "pair_coeff * *"):
        lmp.command(line)
    with pytest.raises(LammpsError) as err:
        lmp.run(0)
    assert err.value.message == error_message(theirs.stdout)
