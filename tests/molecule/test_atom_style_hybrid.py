"""atom_style hybrid sphere with bond, molecular, full and charge against LAMMPS: molecule IDs
and charges set, dumped, written (Masses and ``Atoms # hybrid`` sections in the sub-styles'
column order) and read back byte-identical; a molecule/intra exclusion on the style's own
molecule IDs; and the ERROR texts."""

from __future__ import annotations

from pathlib import Path

import pytest
from error_decks import lammps_errors, pylmp_error

from pylmp.compare.testing import run_both

pytestmark = pytest.mark.lammps

TEMPLATES = Path(__file__).parent / "templates"
DECK = """units lj
atom_style {style}
boundary p p f
comm_modify vel yes
region box block 0 8 0 8 0 10
create_box 2 box
mass 1 0.12345678901234567
mass 2 3.0
molecule v molecule.vshape
region ins block 0 8 0 8 2.5 7.5 units box
create_atoms 0 random 5 4821 ins mol v 77 overlap 0.2 units box
create_atoms 2 single 4 4 9 units box
set atom 26 diameter 0.61234567890123 density 1.7
{charge}
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
neigh_modify exclude molecule/intra all
fix g all gravity 10.0 vector 0 0 -1
fix w all wall/gran hooke 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
fix i all nve/sphere
timestep 0.001
thermo 25
dump d all custom 50 out.dump id mol x y z fx fy fz
dump_modify d format float %.17g sort id
run 50
write_data h.data
clear
units lj
atom_style {style}
read_data h.data
write_data h2.data
"""


@pytest.mark.parametrize("style, charge", [
    ("hybrid sphere bond", ""),
    ("hybrid molecular sphere 1", ""),
    ("hybrid sphere full", "set type 1 charge -0.123456789012345678"),
])
def test_hybrid_styles_as_lammps(tmp_path, style, charge):
    deck = DECK.format(style=style, charge=charge)
    ref, cand = run_both(deck, tmp_path, files=[TEMPLATES / "molecule.vshape"])
    assert cand.thermo() == ref.thermo()
    for name in ("out.dump", "h.data", "h2.data"):
        assert (cand.workdir / name).read_text().splitlines()[1:] == \
            (ref.workdir / name).read_text().splitlines()[1:], name
    assert "Atoms # hybrid" in (cand.workdir / "h2.data").read_text()


BASE = """units lj
atom_style {style}
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 single 1 1 1
"""
ERROR_DECKS = [BASE.format(style=style) + line for style, line in (
    ("hybrid sphere bond", "mass 1 0"),
    ("hybrid sphere bond", "mass 3 1"),
    ("hybrid sphere bond", "fix p all property/atom mol"),
    ("hybrid sphere charge", "set atom 1 mol 2"),
    ("hybrid sphere charge", "fix p all property/atom q"),
    ("hybrid sphere", "mass 1 1"),
    ("sphere", "mass 1 1"),
)] + ["units lj\natom_style hybrid sphere sphere", "units lj\natom_style hybrid sphere hybrid",
      "units lj\natom_style hybrid sphere foo"]


def test_error_texts(tmp_path):
    expected = lammps_errors(ERROR_DECKS, tmp_path / "lammps")
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(ERROR_DECKS)]
    assert [e and e.splitlines()[0] for e in expected] == got
    assert all(e is not None for e in expected)
