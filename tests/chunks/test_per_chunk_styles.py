"""fix ave/atom, compute reduce/region, compute reduce/chunk and compute chunk/spread/atom
against LAMMPS in a granular scene under gravity: per-atom outputs through dump custom
byte-identical, reductions through thermo identical; LAMMPS's ERROR texts."""

from pathlib import Path

import pytest
from error_decks import lammps_errors, pylmp_error

pytestmark = pytest.mark.lammps

AVE_ATOM = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 8 0 8 0 12 units box
create_box 2 box
create_atoms 1 random 150 5151 NULL units box overlap 1.0 maxtry 200
create_atoms 2 random 80 777 NULL units box overlap 1.0 maxtry 200
set type 2 diameter 0.8
velocity all create 2.0 4321 loop geom
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 12
timestep 0.001
group t2 type 2
compute ke all ke/atom
variable h atom "z*2"
fix av all ave/atom 10 5 50 x z vz c_ke v_h
fix av1 t2 ave/atom 25 2 50 fz
compute ch all chunk/atom f_av[2] discard yes
compute lay all chunk/atom bin/1d z lower 2 units box
fix ac all ave/chunk 50 1 50 lay f_av[3] f_av1 file ac.txt
compute r all reduce sum f_av[1] f_av[4] f_av1
thermo_style custom step c_r[1] c_r[2] c_r[3]
thermo_modify format float %.15g
thermo 50
dump 1 all custom 50 d.txt id f_av[1] f_av[2] f_av[3] f_av[4] f_av[5] f_av1 c_ch
dump_modify 1 format float %.17g
run 200
"""

REDUCE_REGION = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 8 0 8 0 12 units box
create_box 2 box
create_atoms 1 random 150 5151 NULL units box overlap 1.0 maxtry 200
create_atoms 2 random 80 777 NULL units box overlap 1.0 maxtry 200
velocity all create 2.0 4321 loop geom
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 12
timestep 0.001
group t2 type 2
region low block INF INF INF INF 0 5 units box
region cyl cylinder z 4 4 2.5 INF INF units box side out
compute ke all ke/atom
variable s atom "vx*vx+vy*vy"
compute r1 all reduce/region low sum vx vz c_ke v_s
compute r2 t2 reduce/region cyl ave vz c_ke
compute r3 all reduce/region low max vz x replace 2 1
compute r4 all reduce/region cyl min c_ke
thermo_style custom step c_r1[1] c_r1[2] c_r1[3] c_r1[4] c_r2[1] c_r2[2] c_r3[1] c_r3[2] c_r4
thermo_modify format float %.15g
thermo 50
run 200
"""

REDUCE_SPREAD = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 8 0 8 0 12 units box
create_box 2 box
create_atoms 1 random 150 5151 NULL units box overlap 1.0 maxtry 200
create_atoms 2 random 80 777 NULL units box overlap 1.0 maxtry 200
velocity all create 2.0 4321 loop geom
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 12
timestep 0.001
group t2 type 2
compute ke all ke/atom
variable s atom "vx*vx+vy*vy"
compute lay all chunk/atom bin/1d z lower 2 units box
compute typ all chunk/atom type
compute rs all reduce/chunk lay sum c_ke
compute rmax t2 reduce/chunk lay max v_s
compute rmin all reduce/chunk typ min c_ke
compute ra all reduce/chunk lay sum c_ke v_s
fix ac all ave/chunk 10 2 50 lay vz density/number
compute sp all chunk/spread/atom lay c_rs c_ra[2] f_ac[3] f_ac[4] c_rmax
compute sp1 t2 chunk/spread/atom typ c_rmin
variable e equal c_rs[2]+c_rmax[5]
thermo_style custom step c_rs[1] c_rs[3] c_rmax[2] c_rmin[1] c_rmin[2] v_e
thermo_modify format float %.15g
thermo 50
dump 1 all custom 50 d.txt id c_sp[*] c_sp1
dump_modify 1 format float %.17g
run 200
"""


def _agree(lammps, pylmp, deck, names=()):
    ref, cand = lammps(deck), pylmp(deck)
    assert ref.returncode == 0 and cand.returncode == 0, (ref.stdout[-500:], cand.stdout[-500:])
    for name in names:
        assert (Path(ref.workdir) / name).read_bytes() == \
            (Path(cand.workdir) / name).read_bytes(), name
    assert ref.thermo() == cand.thermo()


def test_ave_atom(lammps, pylmp):
    _agree(lammps, pylmp, AVE_ATOM, ["d.txt", "ac.txt"])


def test_reduce_region(lammps, pylmp):
    _agree(lammps, pylmp, REDUCE_REGION)


def test_reduce_chunk_and_spread(lammps, pylmp):
    _agree(lammps, pylmp, REDUCE_SPREAD, ["d.txt"])


BASE = """atom_style sphere
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 random 10 123 NULL
compute b all chunk/atom bin/1d x lower 0.5 units box
compute ke all ke/atom
compute r all reduce/chunk b sum c_ke
variable e equal 1
"""
ERRORS = [
    "fix a all ave/atom 2 3 10 xu",
    "fix a all ave/atom 3 3 10 x",
    "fix a all ave/atom 2 3 10 c_nope",
    "fix a all ave/atom 2 3 10 v_e",
    "compute q all reduce/region nope sum x",
    "compute q all reduce/chunk nope sum c_ke",
    "compute q all reduce/chunk b avg c_ke",
    "compute q all reduce/chunk b sum x",
    "compute q all reduce/chunk b sum c_nope",
    "compute q all chunk/spread/atom b c_ke",
    "compute q all chunk/spread/atom b c_r[1]",
    "compute q all chunk/spread/atom nope c_r",
    "thermo_style custom step c_r[9]\nrun 0",
]


def test_error_texts(tmp_path):
    decks = [BASE + body for body in ERRORS]
    expected = lammps_errors(decks, tmp_path / "lammps")
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    mismatched = [(body, e, g) for body, e, g in zip(ERRORS, expected, got) if e != g]
    assert not mismatched, mismatched
