"""compute count/type and compute slice against LAMMPS: per-type counts of a group while fix
evaporate removes grains, strided slices of the pressure tensor and of compute reduce, the
slice array as LAMMPS fills it, all in thermo at full precision; their ERROR texts; closed
forms (the counts add up to the group's size; a slice is every Nskip-th element)."""

import numpy as np
import pytest
from error_decks import errors_as_lammps
from granular_pack import falling_pack

from pylmp.compare.testing import assert_agrees

SCENE = falling_pack() + "region top block INF INF INF INF 4 8 units box\nvariable a equal 1\n"
DECK = SCENE + """compute all all count/type atom
compute few small count/type atom
fix e all evaporate 5 7 top 4821
variable n2 equal c_all[2]
compute s all slice 1 5 2 c_thermo_press
compute a all slice 2 6 2 c_thermo_press c_thermo_temp
compute r all reduce sum vx vy vz
compute one all slice 1 3 1 c_r
thermo_style custom step atoms c_all[1] c_all[2] c_few[1] c_few[2] v_n2 c_s[1] c_s[2] &
  c_a[1][1] c_a[1][2] c_a[2][1] c_a[2][2] c_one[1] c_one[2]
thermo_modify format float %.17g norm yes
thermo 5
run 30
"""

pytestmark = pytest.mark.lammps


def test_count_type_and_slice_match_lammps(tmp_path):
    assert_agrees(DECK, tmp_path, rtol=0.0)


ERRORS = [f"compute c all count/type {tail}" for tail in (
    "", "atom x", "bogus", "bond", "angle", "dihedral", "improper")] + [
    "compute c all count/type atom\nthermo_style custom step c_c[3]"] + [
    f"compute c all slice {tail}" for tail in (
        "", "1 3 1", "0 3 1 c_thermo_press", "3 1 1 c_thermo_press", "1 3 0 c_thermo_press",
        "1 7 1 c_thermo_press", "1 3 1 c_foo", "1 3 1 x", "1 3 1 c_thermo_press[1]",
        "1 3 1 f_1", "1 3 1 v_a", "1 3 1 v_nope", "1 3 1 c_thermo_press c_thermo_temp[*]",
        "1 3 1 c_thermo_pe", "1 3 1 f_nope")]
lammps_messages, test_errors_as_lammps = errors_as_lammps(SCENE, ERRORS, "\nrun 0\n")


def test_counts_add_up_and_slices_stride(inprocess):
    run = inprocess(SCENE + "compute c small count/type atom\n"
                    "compute s all slice 1 6 2 c_thermo_press\nrun 0\n")
    system, atoms = run.system, run.atoms
    counts = system.computes["c"].compute_vector()
    assert counts.sum() == ((atoms.mask[: atoms.n] & system.groups.bit("small")) != 0).sum()
    assert counts[0] == 0.0
    pressure = np.asarray(system.computes["thermo_press"].compute_vector())
    assert np.array_equal(system.computes["s"].compute_vector(), pressure[[0, 2]])
