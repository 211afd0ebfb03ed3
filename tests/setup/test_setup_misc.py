"""delete_atoms, displace_atoms, timestep/reset_timestep against LAMMPS, and the state the
simple setting commands leave (newton, comm_modify, boundary, atom_modify sort, regions)."""

import numpy as np
import pytest
from setup_harness import assert_same_output, lammps_runs, pylmp_run

FCC = ("atom_style sphere\nlattice fcc 0.9\nregion b block 0 3 0 3 0 3\ncreate_box 3 b\n"
       "create_atoms 1 box\n")
DECKS = {
    "delete_region_compress": FCC + "region r block 0 1 INF INF INF INF\n"
                                    "delete_atoms region r\nwrite_data {data}\n",
    "delete_group_no_compress": FCC + "group a id 2:50:7\ndelete_atoms group a compress no\n"
                                      "write_data {data}\n",
    "delete_then_create": FCC + "group a id <= 30\ndelete_atoms group a compress no\n"
                                "create_atoms 2 single 0.5 0.5 0.5\nwrite_data {data}\n",
    "displace_move": FCC + "displace_atoms all move 0.1 -3.0 0.05\nwrite_data {data}\n",
    "displace_random": FCC + "group a type 1\n"
                             "displace_atoms a random 0.1 0.2 0.3 1234 units box\n"
                             "write_data {data}\n",
    "displace_out_of_fixed_box": "atom_style sphere\nboundary f f f\nlattice sc 1\n"
                                 "region b block 0 4 0 4 0 4\ncreate_box 1 b\n"
                                 "create_atoms 1 box\ndisplace_atoms all move 2 0 0\n"
                                 "write_data {data}\n",
    "time_bookkeeping": "atom_style sphere\nregion b block 0 4 0 4 0 4\ncreate_box 1 b\n"
                        "variable t equal time\nvariable s equal step\nreset_timestep 100\n"
                        "print \"B $s $t\"\ntimestep 0.01\nreset_timestep 150\n"
                        "print \"C $s $t\"\nreset_timestep 50\nprint \"D $s $t\"\n"
                        "reset_timestep 60 time 3.5\nprint \"E $s $t\"\nreset_timestep 70\n"
                        "print \"F $s $t\"\nwrite_data {data}\n",
    "read_data_resets_step": "atom_style sphere\nregion b block 0 4 0 4 0 4\ncreate_box 1 b\n"
                             "reset_timestep 20\nwrite_data {dir}/step.data\nclear\n"
                             "atom_style sphere\nread_data {dir}/step.data\n"
                             "write_data {data}\n",
}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return lammps_runs(DECKS, tmp_path_factory.mktemp("misc"))


@pytest.mark.lammps
@pytest.mark.parametrize("name", DECKS)
def test_same_as_lammps(name, reference, tmp_path):
    got = pylmp_run(DECKS[name], tmp_path)
    assert_same_output(reference[name], got)
    assert got.data == reference[name].data


def test_settings_land_in_the_system(tmp_path):
    got = pylmp_run("atom_style sphere\nunits si\nboundary p sf fm\nnewton off\n"
                    "comm_modify vel yes cutoff 2.5\natom_modify map array sort 50 0.25\n"
                    "timestep 2e-6\nregion b block 0 1 0 1 0 1 units box\ncreate_box 1 b\n",
                    tmp_path)
    system = got.lmp.system
    assert got.error is None
    assert system.units.style == "si" and system.dt == 2e-6
    assert system.box.boundary == [["p", "p"], ["s", "f"], ["f", "m"]]
    assert (system.newton_pair, system.newton_bond) == (False, False)
    assert system.comm_vel and system.comm_cutoff == 2.5
    assert (system.atoms.sortfreq, system.atoms.sort_binsize) == (50, 0.25)
    assert system.box.defined and system.atoms.ntypes == 1


def test_region_shapes_closed_form(tmp_path):
    """Points on a grid against the shapes' equations (surfaces count as inside)."""
    got = pylmp_run("atom_style sphere\nregion b block 0 4 0 4 0 4\ncreate_box 1 b\n"
                    "region s sphere 2 2 2 1.5 units box\n"
                    "region c cylinder y 1 2 1.25 0.5 3.5 units box\n"
                    "region k block 1 2 INF 3 EDGE EDGE units box side out\n"
                    "region p plane 2 2 2 0 0 -2 units box\n", tmp_path)
    regions = got.lmp.system.regions
    g = np.linspace(-0.5, 4.5, 21)
    x = np.array(np.meshgrid(g, g, g)).reshape(3, -1).T
    r = np.linalg.norm(x - 2.0, axis=1)
    np.testing.assert_array_equal(regions["s"].inside(x), r <= 1.5)
    radial = np.hypot(x[:, 0] - 1, x[:, 2] - 2)
    np.testing.assert_array_equal(regions["c"].inside(x), (radial <= 1.25) & (x[:, 1] >= 0.5)
                                  & (x[:, 1] <= 3.5))
    in_block = (x[:, 0] >= 1) & (x[:, 0] <= 2) & (x[:, 1] <= 3) & (x[:, 2] >= 0) & (x[:, 2] <= 4)
    np.testing.assert_array_equal(regions["k"].inside(x), ~in_block)
    np.testing.assert_array_equal(regions["p"].inside(x), x[:, 2] <= 2)
    assert regions["s"].match(2, 2, 3.5) and not regions["s"].match(2, 2, 3.51)
    assert not regions["k"].bboxflag and not regions["p"].bboxflag
