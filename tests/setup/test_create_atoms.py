"""lattice + region + create_box + create_atoms against LAMMPS: every lattice style, every region
style, side in/out, units box/lattice, INF/EDGE bounds, single/random placement, 2d, and each
unit system. The data files must be text-identical (every coordinate the same double) and the
printed lines the same."""

import math

import pytest
from setup_harness import assert_same_data, assert_same_output, lammps_runs, pylmp_run

S = "atom_style sphere\n"
DECKS = {
    "sc_box": S + "lattice sc 0.9\nregion b block 0 5 0 5 0 5\ncreate_box 1 b\n"
                  "create_atoms 1 box\nwrite_data {data}\n",
    "bcc_origin_fm": S + "boundary p p fm\nlattice bcc 1.1 origin 0.1 0.2 0.3\n"
                         "region b block 0 4 0 3 0 5\ncreate_box 2 b\ncreate_atoms 2 box\n"
                         "write_data {data}\n",
    "fcc_cylinders": S + "boundary f f f\nlattice fcc 0.8\nregion b block 0 6 0 6 0 6\n"
                         "create_box 2 b\nregion c cylinder z 3 3 2 1 5\ncreate_atoms 1 region c\n"
                         "region c2 cylinder x 3 3 1.5 INF EDGE side out\n"
                         "create_atoms 2 region c2 basis 1 1 basis 2 2\nwrite_data {data}\n",
    "fcc_cylinder_y_box_units": S + "lattice fcc 0.8\nregion b block 0 6 0 6 0 6\n"
                                    "create_box 1 b\n"
                                    "region c cylinder y 4.1 3.3 2.2 EDGE 5.5 units box\n"
                                    "create_atoms 1 region c\nwrite_data {data}\n",
    "si_sphere": S + "units si\nlattice fcc 0.01\nregion b block 0 5 0 5 0 5\ncreate_box 2 b\n"
                     "region s sphere 2.5 2.5 2.5 2\ncreate_atoms 1 region s\n"
                     "region o sphere 2.5 2.5 2.5 2.2 side out\ncreate_atoms 2 region o\n"
                     "write_data {data}\n",
    "plane_halves": S + "lattice sc 1.0\nregion b block 0 6 0 6 0 6\ncreate_box 2 b\n"
                        "region p plane 3 3 3 1 0.5 -0.3\ncreate_atoms 1 region p\n"
                        "region q plane 3 3 3 1 0.5 -0.3 side out\ncreate_atoms 2 region q\n"
                        "write_data {data}\n",
    "block_out_inf": S + "lattice bcc 1.2\nregion b block 0 5 0 5 0 5\ncreate_box 1 b\n"
                         "region hole block 1 3 INF INF 2 EDGE side out\n"
                         "create_atoms 1 region hole\nwrite_data {data}\n",
    "cgs_spacing_origin": S + "units cgs\nlattice sc 0.5 spacing 1 2 1.5 origin 0.5 0.5 0\n"
                              "region b block 0 4 0 4 0 4\ncreate_box 1 b\ncreate_atoms 1 box\n"
                              "write_data {data}\n",
    "fcc_orient": S + "lattice fcc 1.0 orient x 1 1 0 orient y -1 1 0 orient z 0 0 1\n"
                      "region b block 0 4 0 4 0 4\ncreate_box 1 b\ncreate_atoms 1 box\n"
                      "write_data {data}\n",
    "hex_2d": S + "dimension 2\nlattice hex 0.8\nregion b block 0 10 0 6 -0.5 0.5\n"
                  "create_box 1 b\ncreate_atoms 1 box\nwrite_data {data}\n",
    "sq_2d_out": S + "dimension 2\nboundary p f p\nlattice sq 0.7\n"
                     "region b block 0 10 0 6 -0.5 0.5\ncreate_box 1 b\n"
                     "region c cylinder z 5 3 2 INF INF side out\ncreate_atoms 1 region c\n"
                     "write_data {data}\n",
    "sq2_2d": S + "dimension 2\nlattice sq2 0.9\nregion b block 0 4 0 5 -0.5 0.5\n"
                  "create_box 1 b\ncreate_atoms 1 box\nwrite_data {data}\n",
    "single_remap": S + "region b block -2 2 -2 2 -2 2 units box\ncreate_box 2 b\n"
                        "create_atoms 1 single 0 0 0\n"
                        "create_atoms 2 single 3.5 0.5 -1.5 remap yes units box\n"
                        "create_atoms 2 single 1.9999 0 0 units box\n"
                        "create_atoms 2 single 2 0 0 units box\nwrite_data {data}\n",
    "single_lattice_units": S + "lattice sc 0.5\nregion b block 0 3 0 3 0 3\ncreate_box 1 b\n"
                                "create_atoms 1 single 1.5 0.25 2\nwrite_data {data}\n",
    "random_region": S + "region b block 0 10 0 10 0 10 units box\ncreate_box 2 b\n"
                         "create_atoms 1 random 50 12345 NULL\n"
                         "region r sphere 5 5 5 3 units box\n"
                         "create_atoms 2 random 20 777 r overlap 1.0 maxtry 50\n"
                         "write_data {data}\n",
    "random_overlap_warning": S + "boundary p f p\nregion b block 0 10 0 10 0 10 units box\n"
                                  "create_box 1 b\ncreate_atoms 1 random 200 4321 NULL "
                                  "overlap 1.2 maxtry 10 units box\nwrite_data {data}\n",
    "random_cylinder_out": S + "region b block 0 6 0 6 0 6 units box\ncreate_box 1 b\n"
                               "region c cylinder z 3 3 2 INF INF units box side out\n"
                               "create_atoms 1 random 40 99 c\nwrite_data {data}\n",
    "random_2d": S + "dimension 2\nregion b block 0 10 0 10 -0.5 0.5 units box\n"
                     "create_box 1 b\ncreate_atoms 1 random 30 999 NULL\nwrite_data {data}\n",
    "random_shrinkwrap": S + "boundary s s m\nregion b block 0 10 0 10 0 10 units box\n"
                             "create_box 1 b\ncreate_atoms 1 random 30 999 NULL\n"
                             "write_data {data}\n",
    "sphere_region_box": S + "region b sphere 1 2 3 4 units box\ncreate_box 1 b\n"
                             "lattice sc 2.0\ncreate_atoms 1 box\nwrite_data {data}\n",
    "empty_box": S + "region b block 0 1 0 1 0 1\ncreate_box 3 b\nwrite_data {data}\n",
    "hcp_diamond": S + "units si\nlattice hcp 0.02\nregion b block 0 3 0 2 0 2\n"
                       "create_box 2 b\ncreate_atoms 1 box\nlattice diamond 0.015\n"
                       "create_atoms 2 box\nwrite_data {data}\n",
    "custom_lattice": S + "lattice custom 1.5 a1 1 0 0 a2 0.5 1 0 a3 0 0.3 1.2 basis 0 0 0 "
                          "basis 0.5 0.25 0.75\nregion b block 0 4 0 4 0 4\ncreate_box 2 b\n"
                          "create_atoms 1 box basis 2 2\nwrite_data {data}\n",
    "region_lattice_units_2d": S + "dimension 2\nlattice hex 1.1\n"
                                   "region b block 0 8 0 5 -0.5 0.5\ncreate_box 1 b\n"
                                   "region s sphere 4 2.5 0 2\ncreate_atoms 1 region s\n"
                                   "write_data {data}\n",
}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return lammps_runs(DECKS, tmp_path_factory.mktemp("create_atoms"))


@pytest.mark.lammps
@pytest.mark.parametrize("name", DECKS)
def test_same_atoms_as_lammps(name, reference, tmp_path):
    ref = reference[name]
    got = pylmp_run(DECKS[name], tmp_path)
    assert_same_output(ref, got)
    assert_same_data(ref, got)


def test_fcc_counts_and_sphere_defaults(tmp_path):
    """Closed form: n^3 fcc cells hold 4 n^3 atoms; the lj spacing of reduced density rho is
    (4/rho)^(1/3); a created sphere has diameter 1 and density 1."""
    got = pylmp_run(S + "lattice fcc 0.5\nregion b block 0 3 0 4 0 5\ncreate_box 1 b\n"
                        "create_atoms 1 box\n", tmp_path)
    atoms = got.lmp.system.atoms
    assert atoms.n == 4 * 3 * 4 * 5
    assert got.lmp.system.lattice.xlattice == pytest.approx((4 / 0.5) ** (1 / 3), rel=1e-15)
    assert set(atoms.radius) == {0.5}
    assert set(atoms.rmass) == {4.0 * math.pi / 3.0 * 0.5 * 0.5 * 0.5}
    assert list(atoms.id) == list(range(1, atoms.n + 1))
