"""The flat-wall fixes against LAMMPS (src/fix_wall.cpp and its styles): wall/lj93, lj126,
lj1043, colloid, harmonic, morse on a Hertzian pack falling between two walls; thermo (ke, pe
with fix_modify energy, press and the summed stress/atom with fix_modify virial, the scalar
and the per-wall forces) identical at %.17g and per-atom z, fz dumps byte-identical; variable
positions, epsilon and sigma, lattice units, fld and pbc; the ERROR texts; the closed form of
the harmonic wall."""

import pytest
from error_decks import errors_as_lammps

from pylmp.compare.testing import assert_agrees

SCENE = """atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 5 0 5 0 8 units box
create_box 2 box
lattice sc 1.2
region inner block 0 5 0 5 0.7 7 units box
create_atoms 1 region inner
set group all type/fraction 2 0.5 77
set group all diameter 1.0
set type 2 diameter 0.9
set group all density 1.0
group small type 2
velocity all create 0.5 4928 loop geom
pair_style gran/hertz/history 2000 NULL 50 NULL 0.5 1
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 1.0 vector 0 0 -1
compute sa all stress/atom NULL fix
dump d all custom 20 dump.*.txt id z fz
dump_modify d format float %.17g sort id
compute ssum all reduce sum c_sa[1] c_sa[3]
timestep 0.001
"""
THERMO = """fix_modify 3 energy yes virial yes
thermo_style custom step ke pe press f_3 f_3[1] f_3[2] c_ssum[1] c_ssum[2]
thermo_modify format float %.17g norm no
thermo 20
"""

WALLS = {
    "lj93": "zlo 0.0 1.3 0.9 2.5 zhi 8.0 0.7 1.1 2.0",
    "lj126": "zlo -0.2 1.3 0.9 2.5 zhi EDGE 0.7 1.1 2.0",
    "lj1043": "zlo -0.3 1.3 0.9 2.5 zhi 8.0 0.7 1.1 2.0",
    "colloid": "zlo -0.6 1.3 0.9 2.5 zhi 8.6 0.7 1.1 2.0",
    "harmonic": "zlo 0.0 13 0.9 1.5 zhi 8.0 7 1.1 1.0",
    "morse": "zlo 0.0 1.3 2.0 0.9 2.5 zhi 8.0 0.7 1.5 1.1 2.0",
}

pytestmark = pytest.mark.lammps


@pytest.mark.parametrize("wall", sorted(WALLS))
def test_wall_matches_lammps(wall, tmp_path):
    """Every digit identical; for colloid LAMMPS's per-atom virial (summed by compute reduce)
    differs from -fwall*delta, which its global virial and pylmp's both are, by an ulp on some
    atoms: that column is allowed a relative 1e-15."""
    deck = SCENE + f"fix 3 all wall/{wall} {WALLS[wall]} units box\n" + THERMO + "run 100\n"
    assert_agrees(deck, tmp_path, rtol=1e-15 if wall == "colloid" else 0.0)


VARIABLE_DECK = SCENE + """variable zw equal -0.5+0.2*sin(0.05*step)
variable e equal 1.0+0.5*cos(0.03*step)
variable s equal 0.9+0.001*step
variable zt equal 8.2+0.1*sin(0.1*step)
fix 3 small wall/lj93 zlo v_zw v_e 0.9 2.5 zhi 8.4 0.7 v_s 2.0
""" + THERMO + """run 60
unfix 3
fix 3 all wall/harmonic zhi v_zt 8.0 1.0 1.2 zlo -0.6 v_e 1.0 1.5 units box fld yes
""" + THERMO + """run 40
unfix 3
fix 3 all wall/morse xlo -0.3 1.0 1.5 0.8 1.5 zlo 0.0 2.0 1.5 1.0 2.0 pbc yes units box
""" + THERMO + "run 40\n"


def test_variables_lattice_fld_pbc_match_lammps(tmp_path):
    """Variable and constant positions (times the lattice spacing 0.941), variable epsilon
    and sigma, on a group; then a box-unit harmonic wall acting before the pair forces (fld
    yes: none at setup); then a Morse wall on the periodic x face (pbc yes)."""
    assert_agrees(VARIABLE_DECK, tmp_path, rtol=0.0)


# bad arguments, one deck each: (missing, twice, cutoff, periodic, 2d-free z, keywords, numbers,
# variables, atoms on or behind the wall, zero radii)
ERRORS = """fix 3 all wall/lj93
fix 3 all wall/lj93 zlo 0 1 1
fix 3 all wall/lj93 units box
fix 3 all wall/lj93 zlo 0 1 1 2 zlo 0 1 1 2
fix 3 all wall/lj93 zlo 0 1 1 0
fix 3 all wall/lj93 zlo 0 1 1 -1 zhi 8 1 1 1
fix 3 all wall/lj93 xlo 0 1 1 2
fix 3 all wall/lj126 yhi EDGE 1 1 2
fix 3 all wall/lj93 zlo 0 1 1 2 units foo
fix 3 all wall/lj93 zlo 0 1 1 2 units
fix 3 all wall/lj93 zlo 0 1 1 2 fld maybe
fix 3 all wall/lj93 zlo 0 1 1 2 pbc
fix 3 all wall/lj93 zlo 0 1 1 2 bogus 1
fix 3 all wall/lj93 zlo x 1 1 2
fix 3 all wall/lj93 zlo 0 1 1 q
fix 3 all wall/morse zlo 0 1 1 2
fix 3 all wall/morse zlo 0 1 1 1 0
fix 3 all wall/harmonic zlo v_nope 1 1 2
fix 3 all wall/harmonic zlo 0 v_nope 1 2
variable a atom x|fix 3 all wall/lj126 zlo 0 1 v_a 2
variable a equal -1|fix 3 all wall/lj126 zlo -1 v_a 1 2
fix 3 all wall/harmonic zlo 1.0 1 1 2
fix 3 all wall/colloid zlo 0.5 1 1 2
set atom 1 diameter 0|fix 3 all wall/colloid zlo -1 1 1 2"""
ERRORS = [deck.replace("|", "\n") for deck in ERRORS.splitlines()]


lammps_messages, test_wall_errors_as_lammps = errors_as_lammps(SCENE, ERRORS, "\nrun 0\n")


def test_harmonic_wall_closed_form(inprocess):
    """One grain 0.4 from a zlo wall of cutoff 1 and epsilon 5: force 2 eps (rc - r) = 6 away
    from the wall, energy eps (rc - r)^2 = 1.8, the wall's force -6 in f_3[1]."""
    run = inprocess("""atom_style sphere
boundary p p f
region box block 0 4 0 4 0 4 units box
create_box 1 box
create_atoms 1 single 2 2 0.4 units box
fix 3 all wall/harmonic zlo 0.0 5.0 1.0 1.0 units box
run 0
""")
    assert run.error is None, run.error
    fix = run.system.find_fix("3")
    assert run.atoms.f[0, 2] == pytest.approx(6.0, rel=1e-15)
    assert fix.compute_scalar() == pytest.approx(1.8, rel=1e-15)
    assert fix.compute_vector(0) == pytest.approx(-6.0, rel=1e-15)
