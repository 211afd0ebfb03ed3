"""fix evaporate against LAMMPS: grains deleted at random from a region every N steps (LAMMPS's
Park-Miller stream, its slot compaction), a group, a second fix on a moving region, molecule yes
on a hybrid sphere/molecular pack; thermo atoms and the fixes' counts, per-atom dumps; its ERROR
texts; the closed form (the count deleted is min(M, eligible) per call)."""

import pytest
from error_decks import errors_as_lammps
from granular_pack import falling_pack

from pylmp.compare.testing import assert_agrees

SCENE = falling_pack() + "region top block INF INF INF INF 4 8 units box\n"
THERMO = """thermo_style custom step atoms ke f_e1 f_e2
thermo_modify format float %.17g norm no
thermo 5
dump 1 all custom 10 evaporate.dump id x y z vx vy vz
dump_modify 1 format float %.17g sort id
"""
ATOMS = SCENE + """variable dx equal 0.05*step
region band block 0 2.5 INF INF INF INF units box move v_dx NULL NULL
fix e1 all evaporate 5 7 top 4821
fix e2 small evaporate 3 2 band 99
""" + THERMO + "run 30\nrun 20\n"
MOLECULES = SCENE.replace("atom_style sphere", "atom_style hybrid sphere molecular") + """
variable m atom 1+floor(id/4)
set atom 1*100 mol v_m
fix e1 all evaporate 5 6 top 4821 molecule yes
fix e2 small evaporate 10 1 top 7 molecule yes
""" + THERMO + "run 30\n"

pytestmark = pytest.mark.lammps


@pytest.mark.parametrize("deck", [ATOMS, MOLECULES], ids=["atoms", "molecules"])
def test_evaporate_matches_lammps(deck, tmp_path):
    assert_agrees(deck, tmp_path, rtol=0.0)


ERRORS = [f"fix 4 all evaporate {tail}" for tail in (
    "", "1 1 top", "0 1 top 5", "1 0 top 5", "1 1 nope 5", "1 1 top 0", "1 1 top 5 molecule",
    "1 1 top 5 molecule maybe", "1 1 top 5 bogus 1", "1 1 top 5 molecule yes", "1.5 1 top 5",
    "1 1 top 5\nregion top delete")]
lammps_messages, test_evaporate_errors_as_lammps = errors_as_lammps(SCENE, ERRORS, "\nrun 0\n")


def test_deletes_min_of_flux_and_eligible(inprocess):
    run = inprocess(SCENE + "region low block INF INF INF INF 0 1.5 units box\n"
                    "fix e all evaporate 2 1000 low 11\nfix f all evaporate 2 3 top 12\n")
    atoms = run.atoms
    low = int((atoms.x[: atoms.n, 2] < 1.5).sum())
    n0 = atoms.n
    run.lmp.command("run 2")
    assert run.system.find_fix("e").compute_scalar() == low
    assert run.system.find_fix("f").compute_scalar() == 3
    assert atoms.n == n0 - low - 3
