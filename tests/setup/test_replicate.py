"""replicate against LAMMPS: ids, order, unwrapped-and-remapped positions with new image
flags, velocities, spins, groups and types of every copy (write_data byte-identical), the
printed lines, the errors; and a chute flow continued after replicate gives LAMMPS's thermo."""

import pytest
from setup_harness import assert_same_data, assert_same_output, lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

SCENE = """atom_style sphere
boundary {boundary}
region b block -3 3 -2 2 0 5 units box
create_box 3 b
create_atoms 1 random 30 2024 NULL units box
set atom 1*10 type 2
set type 2 diameter 0.35
set atom 5*9 image 2 -1 0
set atom 12 image -1 3 0
velocity all create 1.3 777 dist gaussian
set group all omega 0.5 -1.5 2.25
group small type 2
"""
DECKS = {
    "periodic_2x3x2": SCENE.format(boundary="p p p") + "replicate 2 3 2\nwrite_data {data}\n",
    "shrink_z": SCENE.format(boundary="p p fs") + "replicate 3 1 1\nwrite_data {data}\n",
    "nonperiodic_z": SCENE.format(boundary="p p fm") + "replicate 1 2 2\nwrite_data {data}\n",
    "bbox": SCENE.format(boundary="p p p") + "replicate 2 2 1 bbox\nwrite_data {data}\n",
    "bond_periodic": SCENE.format(boundary="p p p")
    + "replicate 1 1 3 bond/periodic\ngroup copies id > 30\nset group copies vx 9\n"
      "write_data {data}\n",
    "twice": SCENE.format(boundary="p p p") + "replicate 2 1 1\nreplicate 1 2 1\n"
    "write_data {data}\n",
    "two_d": "dimension 2\natom_style sphere\nregion b block 0 4 0 3 -0.5 0.5\n"
             "create_box 1 b\ncreate_atoms 1 random 12 99 NULL\nset atom 3 image 1 1 0\n"
             "replicate 2 2 1\nwrite_data {data}\n",
    "empty": "atom_style sphere\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\n"
             "replicate 2 2 2 bbox\nwrite_data {data}\n",
}
PRE = "atom_style sphere\nregion b block 0 4 0 3 0 5\ncreate_box 1 b\n"
ERRORS = {
    "before_box": "replicate 2 2 2\n",
    "too_few": PRE + "replicate 2 2\n",
    "too_many": PRE + "replicate 2 2 2 bbox bbox\n",
    "zero": PRE + "replicate 2 0 1\n",
    "not_integer": PRE + "replicate 2 1.5 1\n",
    "bad_keyword": PRE + "replicate 2 1 1 bondlist\n",
    "two_d_z": "dimension 2\natom_style sphere\nregion b block 0 4 0 3 -0.5 0.5\n"
               "create_box 1 b\nreplicate 1 1 2\n",
    "pair_history": "atom_style sphere\ncomm_modify vel yes\nregion b block 0 4 0 3 0 5\n"
                    "create_box 1 b\ncreate_atoms 1 single 1 1 1\n"
                    "pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0\npair_coeff * *\n"
                    "fix 1 all nve/sphere\nrun 0\nreplicate 2 1 1\n",
    "wall_history": "atom_style sphere\nboundary p p f\ncomm_modify vel yes\n"
                    "region b block 0 4 0 3 0 5\ncreate_box 1 b\n"
                    "fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 5\n"
                    "replicate 2 1 1\n",
}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return lammps_runs({**DECKS, **ERRORS}, tmp_path_factory.mktemp("replicate"))


@pytest.mark.parametrize("name", DECKS)
def test_replicates_as_lammps(name, reference, tmp_path):
    got = pylmp_run(DECKS[name], tmp_path)
    assert_same_output(reference[name], got)
    assert_same_data(reference[name], got)


@pytest.mark.parametrize("name", ERRORS)
def test_replicate_errors_as_lammps(name, reference, tmp_path):
    ref = reference[name]
    assert ref.error is not None
    assert pylmp_run(ERRORS[name], tmp_path).error == ref.error


def test_wall_without_history_replicates(tmp_path):
    """Only a wall that keeps shear history stores per-atom values."""
    deck = ("atom_style sphere\nboundary p p f\nregion b block 0 4 0 3 0 5\ncreate_box 1 b\n"
            "create_atoms 1 single 1 1 1\n"
            "fix w all wall/gran hooke 2000 NULL 50 NULL 0.5 0 zplane 0 5\n"
            "replicate 2 1 1\nwrite_data {data}\n")
    got = pylmp_run(deck, tmp_path)
    assert got.error is None and got.lmp.system.atoms.n == 2


FLOW = """atom_style sphere
boundary p p fm
comm_modify vel yes
region b block 0 6 0 4 0 8 units box
create_box 2 b
create_atoms 1 random 120 4242 NULL units box overlap 1.0 maxtry 100
set type 1 diameter 1.0
velocity all create 0.5 1234 loop geom
replicate 2 2 1
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
region floor block INF INF INF INF INF 0.5 units box
group base region floor
fix 1 all gravity 1.0 chute 26.0
fix 2 base freeze
fix 3 all nve/sphere
fix 4 all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 NULL
compute r all erotate/sphere
thermo_style custom step atoms ke c_r
thermo_modify format float %.15g
thermo 50
dump d all custom 200 grains.dump id type x y z vx vy vz omegax omegay omegaz
dump_modify d sort id format float %.17g
run 400
"""


def test_flow_after_replicate_agrees(tmp_path):
    """The replicated pack flows as LAMMPS's does: thermo and the final dump identical."""
    from pylmp.compare.testing import assert_agrees

    assert_agrees(FLOW, tmp_path, rtol=0.0)
