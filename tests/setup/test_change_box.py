"""change_box against LAMMPS: each operation alone and in sequence (final, delta, scale,
volume with one and two dims, boundary changes resetting image flags, set/remap, shrink-wrap,
lattice and box units), the printed box lines and the data file written after; errors."""

import pytest
from setup_harness import assert_same_data, assert_same_output, lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

SCENE = """atom_style sphere
boundary p p fs
region b block -3 3 -2 2 0 5 units box
create_box 2 b
create_atoms 1 random 30 2024 NULL units box
set atom 5*9 image 2 -1 0
velocity all create 1.3 777 dist gaussian
group low id <= 15
"""
OPS = {
    "final": "change_box all x final -4 4 y final -1 1.5 units box",
    "final_lattice_default": "change_box all x final -4 4",
    "final_lattice": "lattice sc 0.5\nchange_box all x final -4 4 remap",
    "delta_remap": "change_box all x delta -1 2 z delta 0 3 remap units box",
    "scale_remap": "change_box all x scale 1.3 y scale 0.7 remap",
    "volume_one": "change_box all x scale 1.1 y volume remap",
    "volume_two": "change_box all x final -4 4 y volume z volume remap units box",
    "set_remap": "change_box low x delta -1 1 set x scale 2 remap units box",
    "remap_group": "change_box low y scale 1.5 remap",
    "boundary": "change_box all boundary f p p",
    "boundary_shrink": "change_box all boundary s m p",
    "ortho": "change_box all ortho",
    "two_d": None,
}
TWO_D = """dimension 2
atom_style sphere
region b block 0 4 0 3 -0.5 0.5
create_box 1 b
create_atoms 1 random 12 99 NULL
change_box all x scale 2 y volume remap
"""
DECKS = {name: (SCENE + op + "\n" if op else TWO_D) + "write_data {data}\n"
         for name, op in OPS.items()}
ERRORS = {
    "before_box": "change_box all x final 0 1\n",
    "missing": SCENE + "change_box all\n",
    "group": SCENE + "change_box nope x final 0 1\n",
    "x_missing": SCENE + "change_box all x\n",
    "final_missing": SCENE + "change_box all x final 1\n",
    "flavor": SCENE + "change_box all x foo 1\n",
    "volume_first": SCENE + "change_box all y volume\n",
    "volume_same": SCENE + "change_box all x scale 2 x volume\n",
    "volume_three": SCENE + "change_box all x scale 2 y volume z volume y volume\n",
    "tilt": SCENE + "change_box all xy final 1\n",
    "units": SCENE + "change_box all x final 0 3 units foo\n",
    "keyword": SCENE + "change_box all x final 0 3 bogus\n",
    "only_units": SCENE + "change_box all units box\n",
    "boundary_letter": SCENE + "change_box all boundary pq p p\n",
    "boundary_short": SCENE + "change_box all boundary p p\n",
    "boundary_mixed": SCENE + "change_box all boundary pf p p\n",
    "bounds": SCENE + "change_box all x final 3 1 units box\n",
    "ortho_dump": SCENE + "dump d all atom 1 a.dump\nchange_box all ortho\n",
    "two_d_z": "dimension 2\natom_style sphere\nregion b block 0 4 0 3 -0.5 0.5\n"
               "create_box 1 b\nchange_box all z final -1 1\n",
    "two_d_boundary": "dimension 2\natom_style sphere\nregion b block 0 4 0 3 -0.5 0.5\n"
                      "create_box 1 b\nchange_box all boundary p p f\n",
    "lost": SCENE.replace("p p fs", "p f fs") + "change_box all y final -1 1 units box\n"
            "fix 1 all nve/sphere\nrun 0\n",
}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return lammps_runs({**DECKS, **ERRORS}, tmp_path_factory.mktemp("change_box"))


@pytest.mark.parametrize("name", DECKS)
def test_changes_box_as_lammps(name, reference, tmp_path):
    got = pylmp_run(DECKS[name], tmp_path)
    assert_same_output(reference[name], got)
    assert_same_data(reference[name], got)


@pytest.mark.parametrize("name", ERRORS)
def test_change_box_errors_as_lammps(name, reference, tmp_path):
    ref = reference[name]
    assert ref.error is not None
    assert pylmp_run(ERRORS[name], tmp_path).error == ref.error
