"""Computes erotate/sphere, ke, temp (compute_modify extra/dof and dynamic/dof), reduce (all
modes, replace), property/atom, ke/atom and erotate/sphere/atom: closed-form values on hand-set
atoms, and the values LAMMPS prints for the same granular run (thermo at 15 digits, per-atom
values in a dump at 17)."""

import io
import math

import pytest
from output_harness import SCENE, both, thermo_blocks

from pylmp.interpreter import Interpreter
from pylmp.output.log import Output

THREE_GRAINS = """
atom_style sphere
region reg block -10 10 -10 10 -10 10 units box
create_box 2 reg
create_atoms 1 single 1 2 3 units box
create_atoms 1 single -4 5 6 units box
create_atoms 2 single 2 -7 9 units box
set atom 1 diameter 2.0 density 3.0
set atom 2 diameter 1.0 density 2.0
set atom 3 diameter 0.5 density 1.0
velocity all set 1.0 -2.0 0.5 units box
set atom 2 omega 3 0 4
set atom 3 omega 0 -2 0
group two type 2
run 0
"""


def _inprocess(extra: str = ""):
    lmp = Interpreter(output=Output(screen=io.StringIO()))
    lmp.commands_string(THREE_GRAINS + extra)
    return lmp


def _mass(d, rho):
    return rho * math.pi / 6.0 * d ** 3


MASSES = [_mass(2.0, 3.0), _mass(1.0, 2.0), _mass(0.5, 1.0)]
V2 = 1.0 + 4.0 + 0.25


def test_kinetic_and_rotational_energy_closed_form():
    lmp = _inprocess("compute k all ke\ncompute r all erotate/sphere\ncompute r2 two "
                     "erotate/sphere\n")
    computes = lmp.system.computes
    assert computes["k"].compute_scalar() == pytest.approx(0.5 * sum(MASSES) * V2, rel=1e-14)
    rot = 0.5 * 0.4 * (MASSES[1] * 0.25 * 25.0 + MASSES[2] * 0.0625 * 4.0)
    assert computes["r"].compute_scalar() == pytest.approx(rot, rel=1e-14)
    assert computes["r2"].compute_scalar() == pytest.approx(0.5 * 0.4 * MASSES[2] * 0.0625 * 4,
                                                           rel=1e-14)


def test_temperature_degrees_of_freedom():
    lmp = _inprocess("compute t all temp\ncompute_modify t extra/dof 0\n"
                     "compute tt two temp\nrun 0\n")
    computes = lmp.system.computes
    mv2 = sum(MASSES) * V2
    assert computes["thermo_temp"].dof == 6.0
    assert computes["thermo_temp"].compute_scalar() == pytest.approx(mv2 / 6.0, rel=1e-14)
    assert computes["t"].compute_scalar() == pytest.approx(mv2 / 9.0, rel=1e-14)
    assert computes["tt"].dof == 0.0 and computes["tt"].compute_scalar() == 0.0
    tensor = computes["t"].compute_vector()
    assert tensor[0] == pytest.approx(sum(MASSES), rel=1e-14)
    assert tensor[3] == pytest.approx(-2.0 * sum(MASSES), rel=1e-14)


def test_dynamic_dof_follows_the_atom_count():
    lmp = _inprocess("compute_modify thermo_temp dynamic/dof yes\nrun 0\n"
                     "delete_atoms group two\n")
    temp = lmp.system.computes["thermo_temp"]
    assert temp.compute_scalar() == pytest.approx((MASSES[0] + MASSES[1]) * V2 / 3.0,
                                                  rel=1e-14)
    assert temp.dof == 3.0


def test_reduce_modes_closed_form():
    lmp = _inprocess("""compute s all reduce sum x y
compute q all reduce sumsq x
compute a all reduce sumabs x
compute lo all reduce min x y replace 2 1
compute hi all reduce max y x replace 2 1
compute m all reduce ave z
compute mq all reduce avesq x
compute ma all reduce aveabs x
compute g two reduce max x
""")
    c = lmp.system.computes
    assert list(c["s"].compute_vector()) == [-1.0, 0.0]
    assert c["q"].compute_scalar() == 21.0
    assert c["a"].compute_scalar() == 7.0
    assert list(c["lo"].compute_vector()) == [-4.0, 5.0]    # y of the atom with the least x
    assert list(c["hi"].compute_vector()) == [5.0, -4.0]
    assert c["m"].compute_scalar() == 6.0
    assert c["mq"].compute_scalar() == 7.0
    assert c["ma"].compute_scalar() == pytest.approx(7.0 / 3.0, rel=1e-15)
    assert c["g"].compute_scalar() == 2.0


def test_property_atom_zero_outside_the_group():
    lmp = _inprocess("compute p two property/atom radius omegax\n")
    values = lmp.system.computes["p"].compute_peratom()
    ids = list(lmp.system.atoms.id)
    assert values[ids.index(3)].tolist() == [0.25, 0.0]
    assert values[ids.index(2)].tolist() == [0.0, 0.0]


@pytest.mark.lammps
def test_values_against_lammps(tmp_path):
    deck = SCENE + """
compute rot all erotate/sphere
compute rots small erotate/sphere
compute k all ke
compute kb big ke
compute tb big temp
compute_modify tb extra/dof 1
compute_modify thermo_temp dynamic/dof yes
compute pa all property/atom radius mass vx omegaz
compute pv all property/atom vz
compute ka all ke/atom
compute ea all erotate/sphere/atom
compute s2 big reduce sumsq x y z c_pa[1] c_pa[3]
compute s3 all reduce min x vx c_pa[4] c_pv replace 2 1
compute s4 small reduce max fz vy c_pv replace 2 1
compute s5 all reduce ave c_pa[2] c_ka vz
compute s6 all reduce avesq vx
compute s7 all reduce aveabs fz vx
compute s8 all reduce sumabs fx
compute s9 big reduce max c_ea
compute s10 all reduce sum c_ka c_ea
compute s1 all reduce sum vx vy vz fx fy fz
thermo_style custom step temp ke c_rot c_rots c_k c_kb c_tb c_tb[1] c_tb[4] \
c_thermo_temp[3] c_s2[*] c_s3[*] c_s4[1] c_s4[2] c_s5[*] c_s6 c_s7[*] c_s8 c_s9 c_s10[*] \
c_s1[*] fmax fnorm
thermo_modify format float %.15g
thermo 25
dump d all custom 50 peratom.txt id c_ka c_ea c_pa[*] c_pv
dump_modify d sort id format float %.17g
run 200
thermo_modify norm no
run 50
"""
    ref, ours = both(tmp_path, deck)
    assert thermo_blocks(ours.stdout) == thermo_blocks(ref.stdout)
    assert (tmp_path / "pylmp" / "peratom.txt").read_bytes() == \
        (tmp_path / "lammps" / "peratom.txt").read_bytes()
