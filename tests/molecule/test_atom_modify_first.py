"""atom_modify first group (in.rigid.gravity uses it) against LAMMPS: the group's atoms kept
at the front of the atom arrays at every exchange, seen in the storage order of unsorted
dumps, through a run with insertions by fix pour and deletions; and the ERROR texts."""

from __future__ import annotations

import pytest
from error_decks import lammps_errors, pylmp_error

from pylmp.compare.testing import run_both

pytestmark = pytest.mark.lammps

DECK = """units lj
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
region box block 0 6 0 6 0 12
create_box 2 box
create_atoms 1 random 30 4821 NULL overlap 1.0 maxtry 100
create_atoms 2 random 20 99 NULL overlap 1.0 maxtry 100
set type * diameter 1.0
group big type 2
atom_modify sort 5 1.0 first big
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix g all gravity 10.0 vector 0 0 -1
fix w all wall/gran hooke 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
region top block 0 6 0 6 9 12
fix p all pour 10 2 555 region top diam one 1.0
fix i all nve/sphere
timestep 0.001
thermo 20
dump d all custom 20 order.dump id type x y z
dump_modify d format float %.17g
run 60
region low block 0 6 0 6 0 3
delete_atoms region low
run 40
"""


def test_first_group_order_as_lammps(tmp_path):
    ref, cand = run_both(DECK, tmp_path)
    assert cand.thermo() == ref.thermo()
    assert (cand.workdir / "order.dump").read_text() == (ref.workdir / "order.dump").read_text()


BASE = """units lj
atom_style sphere
region box block 0 10 0 10 0 10
create_box 2 box
create_atoms 1 single 1 1 1
group g type 1
"""
ERROR_DECKS = [BASE + line for line in (
    "atom_modify first nope\nrun 0",
    "atom_modify first",
    "atom_modify first g sort 10 1.0",
    "atom_modify first g\ngroup g delete",
)]


def test_error_texts(tmp_path):
    expected = lammps_errors(ERROR_DECKS, tmp_path / "lammps")
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(ERROR_DECKS)]
    assert [e and e.splitlines()[0] for e in expected] == got
    assert all(e is not None for e in expected)
