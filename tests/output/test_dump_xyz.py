"""dump xyz against LAMMPS: files byte-identical (element names, sorting by id, time in the
header, a line format, write_dump, a moving scene across two runs), LAMMPS's ERROR texts."""

import pytest
from error_decks import lammps_errors, pylmp_error

pytestmark = pytest.mark.lammps

SCENE = """units lj
atom_style sphere
region box block 0 4 0 3 0 5
create_box 2 box
"""
DECK = SCENE + """create_atoms 1 single 3 1 4.5
create_atoms 2 single 2.123456789 2 2
create_atoms 1 single 1 1 1
velocity all set 0.3 -0.2 0.1
fix 1 all nve/sphere
dump a all xyz 1 a.xyz
dump b all xyz 2 b.xyz
dump_modify b element Cu Ni time yes
dump c all xyz 1 c.xyz
dump_modify c format line "%s %10.4f %10.4f %10.4f" sort off
dump d all xyz 1 d.xyz
dump_modify d element Ar Xe types numeric
dump e all xyz 3 e.*.xyz
run 4
run 3
write_dump all xyz w.xyz modify element Q R
"""
FILES = ["a.xyz", "b.xyz", "c.xyz", "d.xyz", "e.0.xyz", "e.3.xyz", "e.6.xyz", "w.xyz"]


def test_files_as_lammps(lammps, pylmp):
    ref, got = lammps(DECK), pylmp(DECK)
    assert ref.returncode == got.returncode == 0
    for name in FILES:
        assert (got.workdir / name).read_text() == (ref.workdir / name).read_text(), name


ERRORS = [
    "dump a all xyz 1 a.xyz\ndump_modify a element A",
    "dump a all xyz 1 a.xyz\ndump_modify a types foo",
    "dump a all xyz 1 a.xyz\ndump_modify a types",
    "dump a all xyz 1 a.xyz\ndump_modify a types labels",
    "dump a all xyz 1 a.xyz\ndump_modify a element A B C",
    "dump b all xyz 1 a%.xyz", "dump b all xyz 1 a.xyz extra", "dump b all xyz 1 a.bin",
]


@pytest.fixture(scope="module")
def lammps_messages(tmp_path_factory):
    return dict(zip(ERRORS, lammps_errors([SCENE + t + "\n" for t in ERRORS],
                                          tmp_path_factory.mktemp("lammps"))))


@pytest.mark.parametrize("tail", ERRORS)
def test_errors_as_lammps(tail, lammps_messages, tmp_path):
    assert lammps_messages[tail] is not None
    assert pylmp_error(SCENE + tail + "\n", tmp_path) == lammps_messages[tail]
