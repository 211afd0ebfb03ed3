"""Shrink-wrapped boundaries and atoms lost through non-periodic ones, as LAMMPS handles them:
the box each step (s follows the atoms, m never inside its initial bounds), the atom count,
the lost-atom warning or error, and the order atoms are stored in (exchange fills a lost
atom's slot with the last atom; Atom::sort reorders by spatial bins every 1000 steps)."""

from __future__ import annotations

import pytest

from pylmp.compare.engines import run_lammps, run_pylmp, thermo_tables

pytestmark = pytest.mark.lammps

FLYING = """atom_style sphere
boundary s m f
region box block 0 10 0 10 0 10 units box
create_box 1 box
create_atoms 1 single 5 5 5 units box
create_atoms 1 single 4 6 5 units box
create_atoms 1 single 6 3 2 units box
set atom 1 vx 3.0 vy 2.0 vz 4.0
set atom 2 vx -2.0 vy -3.0 vz 0.0
set atom 3 vx 0.5 vy 9.0 vz -1.0
comm_modify vel yes
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
timestep 0.01
fix 1 all nve/sphere
thermo_style custom step atoms xlo xhi ylo yhi zlo zhi vol
thermo_modify format float %.15g lost ${lost}
thermo 10
run ${steps}
"""


def _both(deck, tmp_path, **variables):
    ref = run_lammps(deck, tmp_path / "lammps", variables)
    ours = run_pylmp(deck, tmp_path / "pylmp", variables)
    return ref, ours


def _errors(run):
    return [ln.rsplit(" (", 1)[0] for ln in run.stdout.splitlines() if ln.startswith("ERROR")]


def _warnings(run, text):
    return [ln.rsplit(" (", 1)[0] for ln in run.stdout.splitlines()
            if ln.startswith("WARNING") and text in ln]


def test_shrink_wrap_and_lost_atoms_warn(tmp_path):
    """Two of three atoms leave through z (f): the s and m sides follow the rest until one atom
    is left and the box is too thin for neighbor bins, which is an error in both engines."""
    ref, ours = _both(FLYING, tmp_path, lost="warn", steps=300)
    assert thermo_tables(ours.stdout) == thermo_tables(ref.stdout)
    assert len(thermo_tables(ref.stdout)) == 21
    assert _warnings(ours, "Lost atoms") == _warnings(ref, "Lost atoms") != []
    assert _errors(ours) == _errors(ref) != []


@pytest.mark.parametrize("lost", ["ignore", "error"])
def test_lost_atoms_ignore_or_error(lost, tmp_path):
    ref, ours = _both(FLYING, tmp_path, lost=lost, steps=150)
    assert thermo_tables(ours.stdout) == thermo_tables(ref.stdout)
    assert _errors(ours) == _errors(ref)
    assert _warnings(ours, "Lost atoms") == _warnings(ref, "Lost atoms") == []


SORTED = """atom_style sphere
boundary p s fm
lattice sc 1.2
region box block 0 6 0 6 0 6
create_box 1 box
create_atoms 1 box
comm_modify vel yes
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
atom_modify sort ${every} 0.0
timestep 0.001
fix 1 all nve/sphere
dump d all custom 250 order.dump id x y z
dump_modify d format float %.17g
thermo_style custom step atoms ke vol
thermo_modify format float %.15g lost ignore
thermo 250
run 2000
"""


@pytest.mark.parametrize("every", [1000, 100])
def test_atom_order_after_exchange_and_sort(every, tmp_path):
    """Atoms crossing the bottom (f) are deleted, the others sorted into bins: the dump,
    written in storage order, lists the same ids in the same order with the same values."""
    ref, ours = _both(SORTED, tmp_path, every=every)
    assert ref.returncode == 0 and ours.returncode == 0, ours.stdout[-2000:]
    assert thermo_tables(ours.stdout) == thermo_tables(ref.stdout)
    atoms = [row["Atoms"] for row in thermo_tables(ref.stdout)]
    assert atoms[0] != atoms[-1]
    assert (tmp_path / "pylmp" / "order.dump").read_text() == \
        (tmp_path / "lammps" / "order.dump").read_text()
