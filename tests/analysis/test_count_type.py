"""compute count/type against LAMMPS: per-type counts of a group while fix evaporate removes
grains, in thermo and a variable; its ERROR texts; the closed form (the counts add up to the
group's atom count)."""

import pytest
from error_decks import errors_as_lammps
from granular_pack import falling_pack

from pylmp.compare.testing import assert_agrees

SCENE = falling_pack() + "region top block INF INF INF INF 4 8 units box\n"
DECK = SCENE + """compute all all count/type atom
compute few small count/type atom
fix e all evaporate 5 7 top 4821
variable n2 equal c_all[2]
thermo_style custom step atoms c_all[1] c_all[2] c_few[1] c_few[2] v_n2
thermo 5
run 30
"""

pytestmark = pytest.mark.lammps


def test_count_type_matches_lammps(tmp_path):
    assert_agrees(DECK, tmp_path, rtol=0.0)


ERRORS = [f"compute c all count/type {tail}" for tail in (
    "", "atom x", "bogus", "bond", "angle", "dihedral", "improper")] + [
    "compute c all count/type atom\nthermo_style custom step c_c[3]"]
lammps_messages, test_count_type_errors_as_lammps = errors_as_lammps(SCENE, ERRORS, "\nrun 0\n")


def test_counts_add_up(inprocess):
    run = inprocess(SCENE + "compute c small count/type atom\n")
    counts = run.system.computes["c"].compute_vector()
    atoms = run.atoms
    assert counts.sum() == ((atoms.mask[: atoms.n] & run.system.groups.bit("small")) != 0).sum()
    assert counts[0] == 0.0
