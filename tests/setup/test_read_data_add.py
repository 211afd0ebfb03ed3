"""read_data add append|merge|N, offset, shift and group against LAMMPS: a second data file
joins the atoms already there (IDs and types offset, positions shifted, the box the union of
both), the written data file and the printed lines are LAMMPS's; bad uses fail with LAMMPS's
ERROR text."""

import pytest
from setup_harness import assert_same_data, assert_same_output, lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

FIRST = """first file

4 atoms
2 atom types

0 4 xlo xhi
0 4 ylo yhi
0 4 zlo zhi

Atoms # sphere

1 1 1.0 1.0 1 1 1 0 0 0
2 2 0.5 2.0 2 2 2 0 0 0
5 1 1.0 1.0 3 3 3 0 1 0
7 2 0.8 1.5 3.9 0.2 1.5 1 0 -1

Velocities

1 1 2 3 4 5 6
2 0 0 0 0 0 0
5 0.5 0 0 0 0 1
7 0 -1 0 0 2 0
"""
SECOND = """second file, smaller and shifted

3 atoms
1 atom types

-1 2 xlo xhi
0 2 ylo yhi
0 6 zlo zhi

Atoms # sphere

1 1 0.6 1.0 0.5 0.5 0.5 0 0 0
2 1 0.4 3.0 -0.5 1.5 5.5 0 1 0
3 1 0.2 2.0 1.5 1.9 0.25 0 0 0

Velocities

1 1 1 1 0 0 0
3 0 0 2 0 0 0
2 -1 0 0 0 0 0
"""
PAIRED = SECOND.replace("1 atom types", "1 atom types").replace(
    "Atoms # sphere", "Pair Coeffs # gran/hooke\n\n1\n\nAtoms # sphere")

BASE = "atom_style sphere\n{boundary}read_data first.data\n"
ADDS = {
    "append": BASE + "read_data second.data add append\nwrite_data {data}\n",
    "merge_offset_shift": BASE + "read_data second.data add merge offset 1 0 0 0 0 "
                                 "shift 4 0.5 -1\nwrite_data {data}\n",
    "value_group": BASE + "read_data second.data add 100 group late shift 0.25 0 0\n"
                          "set group late vz 3\ngroup early subtract all late\n"
                          "set group early omega 1 1 1\nwrite_data {data}\n",
    "append_shrink": BASE.replace("{boundary}", "boundary s f m\n")
                     + "read_data second.data add append offset 1 0 0 0 0 shift 0 0 -2\n"
                       "write_data {data}\n",
    "append_periodic_wrap": BASE + "read_data second.data add append shift 3 3 3\n"
                                   "write_data {data}\n",
    "append_twice": BASE + "read_data second.data add append\n"
                           "read_data second.data add append offset 1 0 0 0 0\n"
                           "write_data {data}\n",
    "pair_coeffs_offset": "atom_style sphere\nread_data first.data\ncomm_modify vel yes\n"
                          "pair_style gran/hooke 2000 NULL 50 NULL 0.5 0\npair_coeff 1 1\n"
                          "read_data paired.data add append offset 1 0 0 0 0\n"
                          "write_data {data}\n",   # type 2's coefficients come from the file
}
ADDS = {name: deck.replace("{boundary}", "") for name, deck in ADDS.items()}

ERRORS = {
    "add_before_box": "atom_style sphere\nread_data first.data add append",
    "offset_without_add": "atom_style sphere\nread_data first.data offset 1 0 0 0 0",
    "shift_without_add": "atom_style sphere\nread_data first.data shift 1 0 0",
    "extra_with_add": BASE + "read_data second.data add merge extra/atom/types 1",
    "add_missing": BASE + "read_data second.data add",
    "add_bad_word": BASE + "read_data second.data add foo",
    "add_too_big": BASE + "read_data second.data add 3000000000",
    "offset_short": BASE + "read_data second.data add merge offset 1 0 0",
    "offset_negative": BASE + "read_data second.data add merge offset -1 0 0 0 0",
    "shift_short": BASE + "read_data second.data add merge shift 1 2",
    "shift_2d_z": "atom_style sphere\ndimension 2\nregion b block 0 4 0 4 -0.5 0.5\n"
                  "create_box 2 b\nread_data second.data add merge shift 0 0 1",
    "add_2d_z_not_straddling": "atom_style sphere\ndimension 2\n"
                               "region b block 0 4 0 4 -0.5 0.5\ncreate_box 2 b\n"
                               "read_data second.data add merge",
    "type_past_ntypes": BASE + "read_data second.data add append offset 2 0 0 0 0",
    "merge_duplicate_ids": BASE + "read_data second.data add merge",
    "velocity_id_offset": BASE + "read_data second.data add 1",
}
ERRORS = {name: deck.replace("{boundary}", "") for name, deck in ERRORS.items()}
FILES = {"first.data": FIRST, "second.data": SECOND, "paired.data": PAIRED}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return lammps_runs({**ADDS, **ERRORS}, tmp_path_factory.mktemp("read_data_add"), FILES)


@pytest.mark.parametrize("name", ADDS)
def test_add_as_lammps(name, reference, tmp_path):
    ref = reference[name]
    assert ref.error is None, ref.error
    got = pylmp_run(ADDS[name], tmp_path, FILES)
    assert_same_output(ref, got)
    assert_same_data(ref, got)


@pytest.mark.parametrize("name", ERRORS)
def test_add_errors_as_lammps(name, reference, tmp_path):
    ref = reference[name]
    got = pylmp_run(ERRORS[name], tmp_path, FILES)
    assert_same_output(ref, got)
