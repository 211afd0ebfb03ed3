"""set and group against LAMMPS: selections by atom/type/group/region, every sphere keyword,
one selection for all keywords of a command, group styles and their printed counts."""

import pytest
from setup_harness import assert_same_data, assert_same_output, lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

FCC = ("atom_style sphere\nlattice fcc 0.9\nregion b block 0 3 0 3 0 3\ncreate_box 3 b\n"
       "create_atoms 1 box\n")
DECKS = {
    "set_keywords": FCC + "region r block 0 1.5 INF INF INF INF\nset region r type 2\n"
                          "set type 2 diameter 0.8 density 2.5\nset type 1 mass 3.0\n"
                          "set atom 5*10 omega 0.1 -0.2 0.3\nset group all vx 0.5 vz -1e-3\n"
                          "set atom 3 image 1 -2 3\nset type 2 type/fraction 3 0.4 4567\n"
                          "set type 3 x 1.0 y 2.5\nset atom * vy 0.25\nwrite_data {data}\n",
    "set_selects_once": FCC + "set type 1 type 2 mass 3\nset atom 1 diameter 0 density 4\n"
                              "write_data {data}\n",
    "set_type_ranges": FCC + "set atom 1*12 type 3\nset type 2* diameter 0.3\n"
                             "set type *2 density 5\nwrite_data {data}\n",
    "set_density_disc_2d": "atom_style sphere\ndimension 2\nlattice sq 0.8\n"
                           "region b block 0 6 0 5 -0.5 0.5\ncreate_box 2 b\ncreate_atoms 1 box\n"
                           "set group all density/disc 2.0\n"
                           "set atom 1*3 diameter 2 density/disc 3\nwrite_data {data}\n",
    "groups": FCC + "region r block 0 1.5 INF INF INF INF\ngroup a region r\ngroup b type 1\n"
                    "group c id 1:20:3 50 60:62\ngroup d subtract b a\ngroup e union a c\n"
                    "group f intersect a c\ngroup g id <= 10\ngroup h type <> 1 2\n"
                    "group i id != 5\ngroup j id > 100\ngroup k type == 1\ngroup l id >= 7\n"
                    "group m id < 3\ngroup c clear\ngroup c empty\ngroup a delete\n"
                    "group n union e f\ngroup n static\nset group n type 3\n"
                    "group b subtract b n\nwrite_data {data}\n",
    "group_reuse_slot": FCC + "group a id 1:5\ngroup b id 6:10\ngroup a delete\n"
                              "group c id 11:15\nset group c type 2\nset group b type 3\n"
                              "write_data {data}\n",
}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return lammps_runs(DECKS, tmp_path_factory.mktemp("set_group"))


@pytest.mark.parametrize("name", DECKS)
def test_same_as_lammps(name, reference, tmp_path):
    got = pylmp_run(DECKS[name], tmp_path)
    assert_same_output(reference[name], got)
    assert_same_data(reference[name], got)
