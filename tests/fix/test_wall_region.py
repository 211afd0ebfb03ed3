"""fix wall/region against LAMMPS: grains falling in a cylinder whose side, floor and roof push
back with each wall style (lj93, lj126, lj1043, harmonic, morse), fix_modify energy and virial
yes; thermo ke, pe, pressure, the wall energy and force vector at full precision; its ERROR
texts; the closed form of the harmonic wall (force 2 eps (rc - r) along the face normal)."""

import numpy as np
import pytest
from error_decks import errors_as_lammps
from granular_pack import falling_pack

from pylmp.compare.testing import assert_agrees

CUP = falling_pack().replace(
    "fix 3 all wall/gran hooke/history 2000 NULL 50 NULL 0.5 1 zplane 0 8\n", "") + """
region cup cylinder z 2.5 2.5 2.4 0.0 8.0 units box
region core cylinder z 2.5 2.5 1.5 0.0 8.0 side out units box
delete_atoms region core
"""
DECK = CUP + """{walls}
compute pr all pressure thermo_temp
thermo_style custom step ke pe press {values} c_pr[4]
thermo_modify format float %.17g norm no
thermo 10
run 50
"""


def _deck(styles: list[str]) -> str:
    """Each style a wall/region fix of its own on the cup (their forces add), energy and
    virial in thermo pe and press; each fix's energy and force vector printed."""
    walls = "".join(f"fix w{k} all wall/region cup {s}\nfix_modify w{k} energy yes virial yes\n"
                    for k, s in enumerate(styles))
    values = " ".join(f"f_w{k} f_w{k}[1] f_w{k}[2] f_w{k}[3]" for k in range(len(styles)))
    return DECK.format(walls=walls, values=values)


pytestmark = pytest.mark.lammps


@pytest.mark.parametrize("styles, rtol", [
    (["lj93 1.0 1.0 2.5", "harmonic 10.0 1.0 1.5", "morse 1.0 2.0 1.0 2.5"], 0.0),
    # lj1043's force vector and the xy virial differ from LAMMPS's in their last bit
    (["lj126 0.2 0.5 1.5", "lj1043 0.2 0.5 1.5"], 1e-15),
], ids=["lj93-harmonic-morse", "lj126-lj1043"])
def test_wall_region_matches_lammps(styles, rtol, tmp_path):
    assert_agrees(_deck(styles), tmp_path, rtol=rtol)


ERRORS = [f"fix 4 all wall/region {tail}" for tail in (
    "", "cup lj93 1 1", "nope lj93 1 1 2.5", "cup bogus 1 1 2.5", "cup morse 1 1 2.5",
    "cup lj93 1 1 2.5 3", "cup lj93 1 1 0", "cup harmonic x 1 2.5", "cup colloid 1.0 1.0 2.5",
    "cup lj93 1 1 2.5\nregion cup delete", "cup lj93 1 1 2.5\nfix_modify 4 bogus yes")] + [
    "region small block 1 4 1 4 1 4 units box\nfix 4 all wall/region small harmonic 1 1 1"]
lammps_messages, test_wall_region_errors_as_lammps = errors_as_lammps(CUP, ERRORS, "\nrun 0\n")


def test_harmonic_wall_closed_form(inprocess):
    """A grain at height h above the floor of a block, nearer than the cutoff to it alone:
    its force is 2 eps (rc - h) upward and the wall energy eps (rc - h)^2."""
    run = inprocess("""atom_style sphere
region box block 0 10 0 10 0 10 units box
create_box 1 box
create_atoms 1 single 5 5 0.4 units box
region room block 0 10 0 10 0 10 units box
fix w all wall/region room harmonic 3.0 1.0 1.0
run 0
""")
    assert run.error is None, run.error
    fix = run.system.find_fix("w")
    assert np.allclose(run.atoms.f[0], [0.0, 0.0, 2 * 3.0 * 0.6], rtol=1e-14)
    assert fix.compute_scalar() == pytest.approx(3.0 * 0.6 * 0.6, rel=1e-14)
    assert fix.compute_vector(2) == pytest.approx(-2 * 3.0 * 0.6, rel=1e-14)
