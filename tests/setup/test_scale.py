"""The bulk (compiled or vectorised) paths of the setup commands against LAMMPS on a bed of
a few thousand grains: velocity create in every loop mode and distribution on groups, set
type/fraction, displace_atoms random with periodic wrapping, create_atoms random with and
without overlap, write_data, dumps, and read_data of a large plain table (then written back).
Every output byte-identical."""

import pytest
from setup_harness import assert_same_data, assert_same_output, lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

BED = """atom_style sphere
boundary p p fm
lattice sc 1.0
region box block 0 16 0 16 0 17
create_box 2 box
region fill block 0 16 0 16 0.5 17
create_atoms 1 region fill
set type 1 type/fraction 2 0.3 12345
set type 1 diameter 0.9 density 1.0
set type 2 diameter 0.8 density 2.0
region base block INF INF INF INF INF 2.5
group base region base
group active subtract all base
group odd id 1:4096:2
"""
DECKS = {
    "velocity_loops": BED + "velocity active create 0.1 87287 loop geom\n"
                            "velocity odd create 0.3 5 loop all dist gaussian sum yes\n"
                            "velocity base create 0.2 77 loop local\n"
                            "velocity odd create 0.2 78 loop local dist gaussian sum yes\n"
                            "velocity active create 0.1 79 loop all mom no\n"
                            "velocity all create 0.1 80 loop geom dist gaussian rot yes sum yes\n"
                            "write_data {data}\n",
    "displace_outputs": BED + "velocity all create 0.1 87287 loop geom\n"
                              "displace_atoms active random 0.3 0.3 0.01 777 units box\n"
                              "displace_atoms all move 0.5 -0.75 0\n"
                              "write_dump all atom {dir}/a.atom\n"
                              "write_dump all custom {dir}/a.custom id type x y z vx vy vz "
                              "radius\nwrite_data {data}\n",
    "random_atoms": "atom_style sphere\nregion b block 0 30 0 30 0 30 units box\n"
                    "create_box 1 b\nregion s sphere 15 15 15 12 units box\n"
                    "create_atoms 1 random 3000 4821 s\n"
                    "create_atoms 1 random 800 4822 NULL overlap 2.0 maxtry 5\n"
                    "write_data {data}\n",
}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return lammps_runs(DECKS, tmp_path_factory.mktemp("scale"))


@pytest.mark.parametrize("name", DECKS)
def test_bulk_paths_match_lammps(name, reference, tmp_path):
    got = pylmp_run(DECKS[name], tmp_path)
    assert_same_output(reference[name], got)
    assert_same_data(reference[name], got)
    for dump in ("a.atom", "a.custom"):
        ref_file = reference[name].workdir / dump
        if ref_file.exists():
            assert (tmp_path / dump).read_text() == ref_file.read_text(), dump


def test_large_table_read_back(reference, tmp_path):
    """LAMMPS's data file of the displaced bed (image flags, velocities) read by pylmp's bulk
    reader and written again: the same file."""
    source = reference["displace_outputs"].data
    deck = "atom_style sphere\nboundary p p fm\nread_data in.data\nwrite_data {data}\n"
    ref = lammps_runs({"back": deck}, tmp_path / "lammps", files={"in.data": source})["back"]
    got = pylmp_run(deck, tmp_path / "pylmp", files={"in.data": source})
    assert_same_output(ref, got)
    assert_same_data(ref, got)
    assert got.data.count("\n") > 8000
