"""FixNeighHistory::init against LAMMPS: a pair style keeping contact history must be defined
before any fix that migrates atoms in pre_exchange (fix balance, fix deform), for every history
style pylmp has (gran/hooke/history, gran/hertz/history, granular with a history sub-model or
JKR, as hybrid sub-styles); the same decks with the pair style first, or without history, run."""

import pytest
from error_decks import errors_as_lammps, lammps_errors, pylmp_error

pytestmark = pytest.mark.lammps

HEAD = """atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 5 0 5 0 8 units box
create_box 2 box
lattice sc 1.2
region inner block 0 5 0 5 0.7 8 units box
create_atoms 1 region inner
set group all diameter 1.0 density 1.0
fix 1 all nve/sphere
"""
BALANCE = "fix b all balance 0 1.1 shift x 5 1.1\n"
DEFORM = "fix b all deform 1 x final 0 5.5\n"
PAIRS = {
    "hooke_history": "pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 1\npair_coeff * *\n",
    "hertz_history": "pair_style gran/hertz/history 2000 NULL 50 NULL 0.5 1\npair_coeff * *\n",
    "granular_history": "pair_style granular\npair_coeff * * hooke 2000 50 tangential "
                        "linear_history 500 1.0 0.5 damping mass_velocity\n",
    "granular_jkr": "pair_style granular\npair_coeff * * jkr 1e4 50 0.3 5 tangential "
                    "mindlin NULL 1.0 0.5 damping viscoelastic\n",
    "hybrid": "pair_style hybrid gran/hooke 2000 NULL 50 NULL 0.5 1 gran/hooke/history 2000 "
              "NULL 50 NULL 0.5 1\npair_coeff 1 1 gran/hooke\npair_coeff * 2 gran/hooke/history\n",
}
NO_HISTORY = {
    "hooke": "pair_style gran/hooke 2000 NULL 50 NULL 0.5 1\npair_coeff * *\n",
    "granular_nohistory": "pair_style granular\npair_coeff * * hooke 2000 50 tangential "
                          "linear_nohistory 1.0 0.5 damping mass_velocity\n",
}
# a pair style defined again comes after the fixes defined before it
REDEFINED = (PAIRS["hooke_history"] + BALANCE
             + PAIRS["hooke_history"].replace("hooke", "hertz"))
REFUSED = [fix + pair for pair in PAIRS.values() for fix in (BALANCE, DEFORM)] + [REDEFINED]
lammps_messages, test_history_order_errors_as_lammps = errors_as_lammps(HEAD, REFUSED,
                                                                         "run 0\n")


@pytest.mark.parametrize("tail", [pair + BALANCE for pair in PAIRS.values()]
                         + [BALANCE + pair for pair in NO_HISTORY.values()]
                         + [BALANCE + PAIRS["hooke_history"] + "unfix b\n" + BALANCE],
                         ids=[*PAIRS, *NO_HISTORY, "balance_again_after"])
def test_pair_first_runs(tail, tmp_path):
    deck = HEAD + tail + "run 0\n"
    assert lammps_errors([deck], tmp_path / "lammps") == [None]
    assert pylmp_error(deck, tmp_path) is None
