"""neigh_modify exclude molecule/intra and molecule/inter against LAMMPS: overlapping
clumps (create_atoms mol) falling onto a wall under gran pair styles for 100 steps, per-atom
positions, velocities, forces and torques byte-identical in dumps, thermo identical; bin and
nsq builds, ghost yes and a group-restricted exclusion; and the ERROR texts."""

from __future__ import annotations

from pathlib import Path

import pytest
from error_decks import lammps_errors, pylmp_error
from shared_harness import run_deck

from pylmp.compare.testing import run_both

pytestmark = pytest.mark.lammps

TEMPLATES = Path(__file__).parent / "templates"
FILES = [TEMPLATES / "molecule.vshape", TEMPLATES / "molecule.data"]
DECK = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
fix prop all property/atom mol ghost yes
region box block 0 8 0 8 0 10
create_box 2 box
molecule v molecule.vshape
molecule d molecule.data
region ins block 0 8 0 8 2.5 7.5 units box
create_atoms 0 random 6 4821 ins mol v 77 overlap 0.2 units box
create_atoms 1 random 4 99 ins mol d 5 overlap 0.2 units box
group heavy type 2
group light type 1
pair_style {pair}
pair_coeff * *
neighbor 0.3 {style}
neigh_modify delay 0 {exclude}
fix g all gravity 10.0 vector 0 0 -1
fix w all wall/gran hooke 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
fix i all nve/sphere
timestep 0.001
thermo_style custom step atoms ke pe
thermo 20
dump d all custom 25 out.dump id mol x y z vx vy vz fx fy fz tqx tqy tqz
dump_modify d format float %.17g sort id
run 100
"""
CASES = [
    ("gran/hooke 2000.0 NULL 50.0 NULL 0.5 0", "nsq",
     "exclude molecule/intra heavy exclude type 1 2"),
    ("gran/hertz/history 2000.0 NULL 50.0 NULL 0.5 1", "bin", "exclude molecule/intra all"),
    ("gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0", "bin",
     "exclude molecule/intra heavy exclude molecule/inter light"),
]


@pytest.mark.parametrize("pair, style, exclude", CASES)
def test_forces_as_lammps_with_molecule_exclusions(tmp_path, pair, style, exclude):
    deck = DECK.format(pair=pair, style=style, exclude=exclude)
    ref, cand = run_both(deck, tmp_path, files=FILES)
    assert cand.thermo() == ref.thermo()
    assert (cand.workdir / "out.dump").read_text() == (ref.workdir / "out.dump").read_text()


def test_intra_exclusion_as_lammps_and_what_it_removes(tmp_path):
    """gran/hooke with molecule/intra identical to LAMMPS; without the exclusion the
    overlapping spheres of each clump repel, so the run differs."""
    pair = "gran/hooke 2000.0 NULL 50.0 NULL 0.5 0"
    ref, cand = run_both(DECK.format(pair=pair, style="bin",
                                     exclude="exclude molecule/intra all"), tmp_path, files=FILES)
    assert cand.thermo() == ref.thermo()
    assert (cand.workdir / "out.dump").read_text() == (ref.workdir / "out.dump").read_text()
    unexcluded = DECK.format(pair=pair, style="bin", exclude="exclude none").replace(
        "run 100", "thermo_modify lost ignore\nrun 100")
    run = run_deck(unexcluded, tmp_path / "none",
                   files={f.name: f.read_text() for f in FILES})
    assert run.error is None
    run.lmp.release()
    assert (tmp_path / "none" / "out.dump").read_text() != \
        (cand.workdir / "out.dump").read_text()


BASE = """units lj
atom_style sphere
region box block 0 10 0 10 0 10
create_box 2 box
create_atoms 1 single 1 1 1
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
comm_modify vel yes
"""
ERROR_DECKS = [BASE + line for line in (
    "neigh_modify exclude molecule/intra all",
    "neigh_modify exclude molecule/intra",
    "fix p all property/atom mol\nneigh_modify exclude molecule/intra nope",
    "fix p all property/atom mol\nneigh_modify exclude molecule/inter",
    "neigh_modify exclude group all nope",
    "neigh_modify exclude type 1",
    "neigh_modify exclude foo",
    "neigh_modify exclude",
)]


def test_error_texts(tmp_path):
    expected = lammps_errors(ERROR_DECKS, tmp_path / "lammps")
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(ERROR_DECKS)]
    assert [e and e.splitlines()[0] for e in expected] == got
    assert all(e is not None for e in expected)
