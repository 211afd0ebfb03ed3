"""read_data and write_data against LAMMPS: pylmp reads what LAMMPS writes and writes what
LAMMPS reads, each double surviving the trip; the printed lines match; the header and section
rules (comments, style hints, image flags, wrapping into periodic boxes, shrink-wrapping)
behave as LAMMPS's."""

import pytest
from setup_harness import assert_same_data, assert_same_output, lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

SOURCE = """atom_style sphere
boundary p p fm
region b block -3 3 -2 2 0 5 units box
create_box 3 b
create_atoms 1 random 40 2024 NULL units box
set atom 1*20 type 2
set atom 30* type 3
set type 2 diameter 0.35
set type 3 diameter 0.8 density 2.75
set atom 5*9 image 2 -1 0
velocity all create 1.3 777 dist gaussian
set group all omega 0.5 -1.5 2.25
write_data {data}
"""
HAND_WRITTEN = """handwritten title line

# a comment line
3 atoms  # trailing comment
2 atom types

0 4 xlo xhi
0 4 ylo yhi
-1 5 zlo zhi

Atoms # sphere

1 1 1.0 1.0 1 1 1
2 2 0.5 2.0 4.0 2 -0.5 # an atom on the upper x face and below z
3 1 0.0 7.5 3 3 3

Velocities

1 1 2 3 4 5 6
# a comment counts as one of the lines
3 0.1 0.2 0.3 0 0 0
"""
TWO_D = """2d data

2 atoms
1 atom types
0 3 xlo xhi
0 3 ylo yhi
-0.5 0.5 zlo zhi

Atoms

7 1 0.5 1.5 1 1 0 1 0 0
3 1 0.5 1.5 2 2 0 0 -1 0
"""


@pytest.fixture(scope="module")
def source(tmp_path_factory):
    """A data file as LAMMPS writes it (random grains, three sizes, image flags, spins)."""
    return lammps_runs({"source": SOURCE}, tmp_path_factory.mktemp("source"))["source"].data


READERS = {
    "read_write": "atom_style sphere\nboundary p p fm\nread_data src.data\nwrite_data {data}\n",
    "read_periodic": "atom_style sphere\nread_data src.data\nwrite_data {data}\n",
    "read_group_extra": "atom_style sphere\nread_data src.data group grains extra/atom/types 2\n"
                        "group big type 3\nset group grains vx 1\nwrite_data {data}\n",
    "read_nocoeff_shrink": "atom_style sphere\nboundary s m p\nread_data src.data nocoeff\n"
                           "write_data {data}\n",
    "hand_written": "atom_style sphere\nread_data hand.data\nwrite_data {data}\n",
    "hand_written_fixed": "atom_style sphere\nboundary p f f\nread_data hand.data\n"
                          "write_data {data}\n",
    "two_d": "atom_style sphere\ndimension 2\nread_data twod.data\nwrite_data {data}\n",
}


@pytest.fixture(scope="module")
def reference(tmp_path_factory, source):
    files = {"src.data": source, "hand.data": HAND_WRITTEN, "twod.data": TWO_D}
    return files, lammps_runs(READERS, tmp_path_factory.mktemp("readers"), files)


@pytest.mark.parametrize("name", READERS)
def test_reads_and_writes_as_lammps(name, reference, tmp_path):
    files, runs = reference
    got = pylmp_run(READERS[name], tmp_path, files)
    assert_same_output(runs[name], got)
    assert_same_data(runs[name], got)


def test_lammps_reads_what_pylmp_writes(source, tmp_path):
    """pylmp writes a scene of its own making; LAMMPS reads that file and writes it again: the
    two files are identical, and reading the file back into pylmp restores every value."""
    made = pylmp_run(SOURCE, tmp_path / "made")
    deck = "atom_style sphere\nboundary p p fm\nread_data mine.data\nwrite_data {data}\n"
    files = {"mine.data": made.data}
    lammps = lammps_runs({"reread": deck}, tmp_path, files)["reread"]
    again = pylmp_run(deck, tmp_path / "again", files)
    assert lammps.error is None
    assert lammps.data == made.data
    assert again.data == made.data
    assert made.data == source   # and pylmp made the same scene as LAMMPS in the first place
