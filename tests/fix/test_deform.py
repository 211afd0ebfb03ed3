"""fix deform (orthogonal boxes) and compute temp/deform against LAMMPS: a granular pack
deformed by every style, with remap x, none and v (grains and their ghosts crossing periodic
boundaries take the box's velocity), over two runs (the second with start/stop); the box,
thermo and every atom bit-identical; LAMMPS's ERROR texts."""

import re

import pytest
from error_decks import lammps_errors, pylmp_error

pytestmark = pytest.mark.lammps

PACK = """units lj
atom_style sphere
boundary p p p
comm_modify vel yes
region box block 0 8 0 8 0 8 units box
create_box 1 box
create_atoms 1 random 150 5151 NULL units box overlap 1.0 maxtry 200
velocity all create 1.0 4321 loop geom
pair_style gran/hertz/history 2000 NULL 50 NULL 0.5 1
pair_coeff * *
fix 1 all nve/sphere
variable dy equal -0.001*step
variable ry equal -1.0
timestep 0.001
"""
RUN = """compute td all temp/deform
thermo_style custom step ke press vol lx ly lz xlo zhi c_td c_td[1] c_td[5]
thermo_modify format float %.15g
thermo 50
dump 1 all custom 100 a.dump id x y z vx vy vz
dump_modify 1 sort id format float %.17g
run 300
run 200 start 0 stop 600
"""
DEFORMS = [
    "1 z erate -0.2 x volume remap x units box",
    "2 z final 1 7 y volume remap x units box",
    "1 x scale 0.8 y vel -0.3 z delta -0.1 0.1 remap none units box",
    "1 z trate -0.3 x wiggle 0.4 0.2 y variable v_dy v_ry units box",
    "3 x erate -0.3 y erate -0.3 z volume remap none",
    "1 x erate 0.3 z volume remap v",
]


def rows(run) -> list[str]:
    return [ln for ln in run.stdout.splitlines()
            if re.match(r"^\s+\d+\s", ln) and len(ln.split()) == 12]


@pytest.mark.parametrize("deform", DEFORMS)
def test_deformed_pack_as_lammps(deform, lammps, pylmp):
    deck = PACK + f"fix d all deform {deform}\n" + RUN
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0, got.stdout[-500:]
    assert len(rows(ref)) == 12 and rows(got) == rows(ref)
    assert (got.workdir / "a.dump").read_text() == (ref.workdir / "a.dump").read_text()


SCENE = """units lj
atom_style sphere
boundary p p p
region box block 0 4 0 3 0 5
create_box 2 box
create_atoms 1 single 1 1 1
variable d equal 0.1*step
variable r equal 0.1
variable s string a
fix 1 all nve/sphere
"""
ERRORS = [
    "fix d all deform", "fix d all deform 0 x final 0 1", "fix d all deform 1 x",
    "fix d all deform 1 x final 0", "fix d all deform 1 x pressure 1 1",
    "fix d all deform 1 x foo 1", "fix d all deform 1 xy final 1",
    "fix d all deform 1 x wiggle 1 0", "fix d all deform 1 x variable d v_r",
    "fix d all deform 1 x variable v_d r", "fix d all deform 1 x volume",
    "fix d all deform 1 x final 0 1 remap q", "fix d all deform 1 x final 0 1 units q",
    "fix d all deform 1 x final 0 1 flip q", "fix d all deform 1 x final 0 1 bogus",
    "fix d all deform 1 x final 0 1 remap",
    "fix d all deform 1 x final 0 1\nfix e all deform 1 y final 0 1\nrun 1",
    "fix d all deform 1 x variable v_q v_r\nrun 1",
    "fix d all deform 1 x variable v_s v_r\nrun 1",
    "fix d all deform 1 x erate -2\nrun 1000",
    "compute t all temp/deform extra",
]


@pytest.fixture(scope="module")
def lammps_messages(tmp_path_factory):
    decks = [SCENE + t + "\n" for t in ERRORS]
    decks.append(SCENE.replace("p p p", "p p fs") + "fix d all deform 1 z final 0 1\n")
    return lammps_errors(decks, tmp_path_factory.mktemp("lammps"))


@pytest.mark.parametrize("k", range(len(ERRORS) + 1))
def test_errors_as_lammps(k, lammps_messages, tmp_path):
    deck = (SCENE + ERRORS[k] + "\n" if k < len(ERRORS) else
            SCENE.replace("p p p", "p p fs") + "fix d all deform 1 z final 0 1\n")
    assert lammps_messages[k] is not None
    assert pylmp_error(deck, tmp_path) == lammps_messages[k]
