"""velocity against LAMMPS: create with loop all/local/geom, uniform/gaussian, mom/rot, sum,
groups, temp compute, 2d, SI units; set/scale/ramp/zero. Same seed, same velocities."""

import numpy as np
import pytest
from setup_harness import assert_same_data, assert_same_output, lammps_runs, pylmp_run

FCC = ("atom_style sphere\nlattice fcc 0.9\nregion b block 0 3 0 3 0 3\ncreate_box 3 b\n"
       "create_atoms 1 box\n")
SQ_2D = ("atom_style sphere\ndimension 2\nlattice sq 0.8\nregion b block 0 6 0 5 -0.5 0.5\n"
         "create_box 2 b\ncreate_atoms 1 box\n")
HALF = "region r block 0 1.5 INF INF INF INF\ngroup a region r\n"
DECKS = {
    "all_uniform": FCC + "velocity all create 1.5 87287\nwrite_data {data}\n",
    "all_gaussian_rot": FCC + "set type 1 diameter 0.7\n"
                              "velocity all create 2.0 4928459 dist gaussian rot yes\n"
                              "write_data {data}\n",
    "geom_no_mom": FCC + "velocity all create 1.0 1234 loop geom mom no\nwrite_data {data}\n",
    "geom_gaussian": FCC + "velocity all create 1.0 1234 loop geom dist gaussian rot yes\n"
                           "write_data {data}\n",
    "local_gaussian": FCC + "velocity all create 1.0 5555 loop local dist gaussian\n"
                            "write_data {data}\n",
    "group_then_sum": FCC + HALF + "velocity a create 3.0 42\n"
                                   "velocity all create 0.5 43 sum yes\nwrite_data {data}\n",
    "user_temp_mismatch": FCC + HALF + "compute t a temp\n"
                                       "velocity all create 1.0 7 temp t\nwrite_data {data}\n",
    "set_scale_ramp_zero": FCC + "velocity all set 1 NULL -2 units box\n"
                                 "velocity all set NULL 0.5 NULL sum yes\n"
                                 "velocity all scale 2.5\nvelocity all ramp vx 0 1 z 0 3\n"
                                 "velocity all zero linear\nwrite_data {data}\n",
    "set_lattice_units": FCC + HALF + "velocity a set 0.5 -0.25 1\nwrite_data {data}\n",
    "ramp_box_sum": FCC + "velocity all create 1 3\n"
                          "velocity all ramp vy -1 2 x 0.5 4 units box sum yes\n"
                          "write_data {data}\n",
    "zero_angular": FCC + "velocity all create 1.0 99\nvelocity all zero angular\n"
                          "write_data {data}\n",
    "two_d_rot": SQ_2D + "velocity all create 1.0 321 rot yes dist gaussian\n"
                         "write_data {data}\n",
    "image_flags_rot": FCC + "set atom 1*20 image 1 -1 2\n"
                             "velocity all create 1.0 11 rot yes\nwrite_data {data}\n",
}
# SI grains: the inertia tensor is tiny, so LAMMPS's Group::omega takes its Jacobi branch,
# which pylmp reproduces to round-off rather than bit for bit
SI = {"si_rot": "atom_style sphere\nunits si\nregion b block 0 0.01 0 0.01 0 0.01 units box\n"
                "create_box 1 b\ncreate_atoms 1 random 40 5 NULL\n"
                "set type 1 diameter 0.001 density 2500\n"
                "velocity all create 1e-3 77 rot yes\nwrite_data {data}\n"}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return lammps_runs({**DECKS, **SI}, tmp_path_factory.mktemp("velocity"))


@pytest.mark.lammps
@pytest.mark.parametrize("name", DECKS)
def test_same_velocities_as_lammps(name, reference, tmp_path):
    got = pylmp_run(DECKS[name], tmp_path)
    assert_same_output(reference[name], got)
    assert_same_data(reference[name], got)


@pytest.mark.lammps
def test_si_rotation_removed_to_roundoff(reference, tmp_path):
    got = pylmp_run(SI["si_rot"], tmp_path)
    assert_same_output(reference["si_rot"], got)
    assert_same_data(reference["si_rot"], got, rtol=1e-15)


def test_created_temperature_and_momentum(tmp_path):
    """Closed form: the created velocities have zero total momentum and zero angular momentum
    (mom yes, rot yes) and temperature sum(m v^2) / (3N - 3) equal to the request."""
    got = pylmp_run(FCC + "velocity all create 2.25 5 rot yes dist gaussian\n", tmp_path)
    atoms = got.lmp.system.atoms
    m, v, x = atoms.rmass, atoms.v, atoms.x
    assert np.abs((m[:, None] * v).sum(axis=0)).max() < 1e-13
    xcm = (m[:, None] * x).sum(axis=0) / m.sum()
    assert np.abs((m[:, None] * np.cross(x - xcm, v)).sum(axis=0)).max() < 1e-12
    t = (m * (v * v).sum(axis=1)).sum() / (3 * atoms.n - 3)
    assert t == pytest.approx(2.25, rel=1e-14)
