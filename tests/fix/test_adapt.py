"""fix adapt against LAMMPS: grain diameters set and scaled by variables (masses following at
constant density, or not), reset at the end of a run, over two runs; charges set and scaled on a
hybrid sphere/charge pack; its ERROR texts, among them the pair styles' (the granular styles
expose no parameter); the closed form (density stays constant as the diameter grows)."""

import numpy as np
import pytest
from error_decks import errors_as_lammps
from granular_pack import falling_pack

from pylmp.compare.testing import assert_agrees

DYNAMIC = falling_pack().replace("atom_style sphere", "atom_style sphere 1")
THERMO = """compute p all property/atom radius mass
compute r all reduce sum c_p[1] c_p[2]
thermo_style custom step ke c_r[1] c_r[2]
thermo_modify format float %.17g norm no
thermo 10
"""
DIAMETER = DYNAMIC + """variable grow equal 0.9+0.002*step
variable shrink equal 1.0-0.001*step
fix a1 small adapt 5 atom diameter v_grow reset yes
fix a2 all adapt 3 atom diameter v_shrink scale yes mass no
""" + THERMO + """dump 1 all custom 20 adapt.dump id radius mass x y z vx vy vz
dump_modify 1 format float %.17g sort id
run 60
run 30
"""
CHARGE = DYNAMIC.replace("atom_style sphere 1", "atom_style hybrid sphere 1 charge") + """
set group all charge 0.5
variable q equal 0.1*step
variable s equal 1.0+0.01*step
fix a1 small adapt 4 atom charge v_q reset yes
fix a2 all adapt 0 atom charge v_s scale yes
compute c all property/atom q
dump 1 all custom 5 charge.dump id q
dump_modify 1 format float %.17g sort id
run 20
run 10
"""

pytestmark = pytest.mark.lammps


@pytest.mark.parametrize("deck", [DIAMETER, CHARGE], ids=["diameter", "charge"])
def test_adapt_matches_lammps(deck, tmp_path):
    assert_agrees(deck, tmp_path, rtol=0.0)


SCENE = DYNAMIC + "variable d equal 1.0+0.01*step\nvariable a atom x\n"
ERRORS = [
    "fix 4 all adapt", "fix 4 all adapt 1", "fix 4 all adapt -1 atom diameter v_d",
    "fix 4 all adapt 1 bogus", "fix 4 all adapt 1 atom diameter",
    "fix 4 all adapt 1 pair gran/hooke kn * *", "fix 4 all adapt 1 kspace",
    "fix 4 all adapt 1 pair gran/hooke/history kn * * v_d",
    "fix 4 all adapt 1 pair gran/hooke kn * * v_d", "fix 4 all adapt 1 pair lj/cut epsilon * * v_d",
    "fix 4 all adapt 1 pair gran/hooke:2 kn * * v_d", "fix 4 all adapt 1 pair gran/hooke kn 1 3 v_d",
    "fix 4 all adapt 1 pair gran/hooke kn * * d", "fix 4 all adapt 1 atom diameter v_nope",
    "fix 4 all adapt 1 atom charge v_d", "fix 4 all adapt 1 atom mass v_d",
    "fix 4 all adapt 1 atom diameter v_a", "fix 4 all adapt 1 atom diameter v_d scale",
    "fix 4 all adapt 1 atom diameter v_d bogus", "fix 4 all adapt 1 kspace v_d",
    "fix 4 all adapt 1 bond harmonic k 1 v_d", "fix 4 all adapt 1 angle harmonic k 1 v_d",
    "fix 4 all adapt 1 atom diameter v_d reset maybe", "fix 4 all adapt 1 atom diameter d",
    "fix 4 all adapt 1 atom diameter/disc v_d",
]
lammps_messages, test_adapt_errors_as_lammps = errors_as_lammps(SCENE, ERRORS, "\nrun 0\n")


def test_not_dynamic_sphere_refuses_diameter(inprocess):
    run = inprocess(falling_pack() + "variable d equal 1\nfix 4 all adapt 1 atom diameter v_d\n"
                    "run 0\n")
    assert run.error.startswith("Fix adapt changes atom radii but atom_style sphere is not "
                                "dynamic")


def test_density_stays_constant(inprocess):
    """Diameter set to 1.3 from 1 (and 0.9): each grain's mass grows by the cube of its
    radius ratio, so mass / radius^3 is unchanged; reset yes gives the radii and masses back."""
    run = inprocess(DYNAMIC + "variable d equal 1.3\nfix 4 all adapt 0 atom diameter v_d "
                    "reset yes\n")
    atoms = run.atoms
    n = atoms.n
    density = atoms.rmass[:n] / atoms.radius[:n] ** 3
    radius0, mass0 = atoms.radius[:n].copy(), atoms.rmass[:n].copy()
    run.system.find_fix("4").setup_pre_force()
    assert np.all(atoms.radius[:n] == 0.65)
    assert np.allclose(atoms.rmass[:n] / atoms.radius[:n] ** 3, density, rtol=1e-14)
    run.system.find_fix("4").post_run()
    assert np.array_equal(atoms.radius[:n], radius0)
    assert np.allclose(atoms.rmass[:n], mass0, rtol=1e-14)
