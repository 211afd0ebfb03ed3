"""Atom-style variables against LAMMPS: per-atom values of formulas (arithmetic, libm
functions, ternary/&&/||, gmask/rmask/grmask, group functions, v_/c_ references, random())
through dump custom byte-identical; group variable; set, fix addforce (energy variable), fix
setforce and compute reduce with atom-style variables over a short run; misuse errors with
LAMMPS's texts."""

from pathlib import Path

import pytest
from error_decks import lammps_errors, pylmp_error

pytestmark = pytest.mark.lammps

FORMULAS = """atom_modify map array
atom_style sphere
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 random 20 123 NULL
create_atoms 2 random 20 321 NULL
set type 1 diameter 0.5
set type 2 diameter 0.3
velocity all create 1.0 4928 loop geom
variable eq equal 1.0/3
variable a atom "x*y/(z+1) - v_eq*vx^2 + sqrt(radius)*exp(-vy) + sin(id)*cos(type) + atan2(y,x)"
variable b atom "ternary(x>2, ln(x), log(y+1)) + (x>1 && y<3) + (z>2 || vz>0) + !(vx>0) + &
  round(vx*3) + floor(vy) + ceil(vz) + abs(vx) + asin(vx/10)+acos(vy/10)+tan(vz)"
variable c atom "mass*v_a + gmask(all) + rmask(box) + count(all) + xcm(all,x) + (type==2)*v_b % &
  0.7 + ramp(1,2)*id"
variable d atom "random(0,1,777)*x"
region half block 0 2 INF INF INF INF
group big variable c
variable e atom "grmask(all,half) + x[3] "

compute ke all ke/atom
variable f atom "c_ke*2+v_e"
dump 1 all custom 1 d.txt id v_a v_b v_c v_d v_f
dump_modify 1 format float %.17g
run 0
print "$(v_a[3]) $(count(big))"
"""

USES = """atom_style sphere
atom_modify map array
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 random 20 123 NULL
create_atoms 2 random 20 321 NULL
set type 1 diameter 0.5
set type 2 diameter 0.3
variable dd atom "0.2+0.01*id"
variable m atom "0.5+x*0.1"
variable vv atom "sin(y)*0.3"
set group all diameter v_dd vx v_vv
set type 2 mass v_m omega v_vv 0.1 v_dd
set type 1 density v_m
timestep 0.001
velocity all create 1.0 4928 loop geom mom no
variable fx atom "-x*0.1"
variable fz atom "-vz*0.5+mass"
variable ee atom "x*0.1"
fix 1 all nve/sphere
fix 2 all addforce v_fx 0.01 v_fz energy v_ee
group g1 type 1
fix 3 g1 setforce NULL v_fx v_fz
compute r all reduce sum v_fx v_m
thermo_style custom step ke f_2 f_2[1] f_2[2] f_2[3] f_3[1] f_3[2] c_r[1] c_r[2]
thermo_modify format float %.15g
dump 1 all custom 5 d.txt id x y z vx vy vz radius mass omegax omegaz v_fz
dump_modify 1 format float %.17g
run 20
"""


RANDOM_AND_FILE = """atom_style sphere
atom_modify map array
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 random 30 123 NULL
create_atoms 2 random 30 321 NULL
velocity all create 1.0 4928 loop geom
variable n atom "normal(1,0.5,4321)+x"
variable m atom "ternary(type==1, random(0,2,99), 0)"
dump 1 all custom 1 d.txt id v_n v_m
dump_modify 1 format float %.17g
run 0
variable af atomfile af.txt
dump 2 all custom 1 d2.txt id v_af
dump_modify 2 format float %.17g
run 0
next af
run 0
compute ke all ke/atom
compute t all temp
compute b all chunk/atom bin/1d x lower 0.5 units box
run 0
"""

ATOMFILE = """# comment
3
1 2.5
5 -1.0e-3
17 7
# next set
2
2 1.5   # trailing
60 9
"""


VELOCITY = """atom_style sphere
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 random 30 123 NULL
create_atoms 2 random 30 321 NULL
group t2 type 2
variable vx atom "x*0.5-y"
variable vz atom "sin(z)"
variable e equal 0.25
velocity t2 set v_vx v_e v_vz
velocity all set NULL v_vx NULL sum yes
dump 1 all custom 1 d.txt id vx vy vz
dump_modify 1 format float %.17g
run 0
"""


def _same_files(lammps, pylmp, deck, names, files=()):
    ref, cand = lammps(deck, files=files), pylmp(deck, files=files)
    assert ref.returncode == 0 and cand.returncode == 0, (ref.stdout[-500:], cand.stdout[-500:])
    for name in names:
        a = (Path(ref.workdir) / name).read_bytes()
        b = (Path(cand.workdir) / name).read_bytes()
        assert a == b, name
    return ref, cand


def test_formulas_per_atom_identical(lammps, pylmp):
    ref, cand = _same_files(lammps, pylmp, FORMULAS, ["d.txt"])
    printed = [line for line in ref.stdout.splitlines() if line.startswith("1.0468")]
    assert printed and printed[0] in cand.stdout


def test_random_normal_and_atomfile(lammps, pylmp, tmp_path):
    """normal() and random() in a ternary branch draw per atom in atom order from one
    generator shared by all atom-style variables; an atomfile's two sets via next."""
    values = tmp_path / "af.txt"
    values.write_text(ATOMFILE)
    _same_files(lammps, pylmp, RANDOM_AND_FILE, ["d.txt", "d2.txt"], files=[values])


def test_velocity_set_with_atom_variables(lammps, pylmp):
    _same_files(lammps, pylmp, VELOCITY, ["d.txt"])


def test_set_addforce_setforce_reduce(lammps, pylmp):
    ref, cand = _same_files(lammps, pylmp, USES, ["d.txt"])
    assert ref.thermo() == cand.thermo()


BASE = """atom_style sphere
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 random 10 123 NULL
variable a atom x*2
variable e equal 1
compute kea all ke/atom
"""
ERRORS = [
    "variable b equal v_a+1\nprint $b",
    "variable b atom 2^0+x\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom 1/(x-x)\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom sqrt(-x)\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom mol\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom c_thermo_temp+x\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom c_kea[1]\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom sum(x)\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "group g variable nope",
    "group g variable e",
    "set group all mass v_e",
    "set group all mass v_nope",
    "dump 1 all custom 1 d.txt v_e",
    "variable b atom ln(x-10)\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "run 0\nvariable b equal c_kea\nprint $b",
    "run 0\nvariable b equal c_kea[1]\nprint $b",
    "variable b equal gmask(all)\nprint $b",
    "variable b equal rmask(box)\nprint $b",
    "fix av all ave/atom 1 1 1 x\nrun 0\nvariable b equal f_av\nprint $b",
    "variable b atom gmask(nope)\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom rmask(nope)\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom v_nope+x\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom x*(y\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom\n",
    "variable a equal 1",
    "variable b atom v_b+1\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom normal(1,-1,5)\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atom random(1,2,-5)\ndump 1 all custom 1 d.txt v_b\nrun 0",
    "variable b atomfile nofile.txt",
    "next a",
]


def test_error_texts(tmp_path):
    decks = [BASE + body for body in ERRORS]
    expected = lammps_errors(decks, tmp_path / "lammps")
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    mismatched = [(body, e, g) for body, e, g in zip(ERRORS, expected, got) if e != g]
    assert not mismatched, mismatched
