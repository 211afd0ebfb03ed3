"""fix rigid/small's ERROR texts against LAMMPS's (one batch of LAMMPS processes)."""

from __future__ import annotations

import pytest
from error_decks import lammps_errors, pylmp_error

pytestmark = pytest.mark.lammps

HEAD = """units si
atom_style sphere
atom_modify map array
boundary p p f
region reg block 0 20 0 20 0 20 units box
create_box 1 reg
fix prop all property/atom mol ghost yes
create_atoms 1 single 5 5 5
create_atoms 1 single 5.7 5.3 5.2
create_atoms 1 single 12 12 12
create_atoms 1 single 12.8 12.1 11.7
set atom 1*2 mol 1
set atom 3*4 mol 2
pair_style gran/hooke/history 4e5 NULL 1e2 NULL 0.5 0
pair_coeff * *
comm_modify vel yes
fix g all gravity 9.8 vector 0 0 -1
variable ev equal 1.0
variable av atom mol
variable pairs atom floor((id+1)/2)
thermo_style custom step
"""

BAD = [
    "fix r all rigid/small",
    "fix r all rigid/small group",
    "fix r all rigid/small custom",
    "fix r all rigid/small custom nope",
    "fix r all rigid/small custom v_nope",
    "fix r all rigid/small custom v_ev",
    "fix r all rigid/small custom i_nope",
    "fix r all rigid/small molecule langevin 1 1 1",
    "fix r all rigid/small molecule langevin 1 1 0 5",
    "fix r all rigid/small molecule langevin 1 1 1 0",
    "fix r all rigid/small molecule infile",
    "fix r all rigid/small molecule reinit",
    "fix r all rigid/small molecule reinit maybe",
    "fix r all rigid/small molecule mol",
    "fix r all rigid/small molecule mol nope",
    "fix r all rigid/small molecule temp 1 1",
    "fix r all rigid/small molecule temp 1 1 1",
    "fix r all rigid/small molecule iso 1 1 1",
    "fix r all rigid/small molecule aniso 1 1",
    "fix r all rigid/small molecule x 1 1 1",
    "fix r all rigid/small molecule z 1 1",
    "fix r all rigid/small molecule tparam 1 1 1",
    "fix r all rigid/small molecule pchain 1",
    "fix r all rigid/small molecule couple",
    "fix r all rigid/small molecule couple bogus",
    "fix r all rigid/small molecule dilate",
    "fix r all rigid/small molecule dilate nope",
    "fix r all rigid/small molecule gravity",
    "fix r all rigid/small molecule gravity nope",
    "fix r all rigid/small molecule gravity prop",
    "fix r all rigid/small molecule bogus",
    "fix r all rigid/small molecule force * off off off",
    "fix r all rigid/small molecule infile nofile.txt",
    "set atom 4 mol 3\nfix r all rigid/small molecule",
    "group few id 1 2\nfix r few rigid/small custom v_pairs",
    "fix r all rigid/small molecule\nthermo_style one",   # 4 spheres, 2 bodies: 3 dof - 6
    "neigh_modify exclude molecule/intra",
    "neigh_modify exclude molecule/intra nope",
]


def test_error_texts(tmp_path):
    decks = [HEAD + line + "\nrun 0\n" for line in BAD]
    expected = lammps_errors(decks, tmp_path / "lammps")
    for k, (deck, want) in enumerate(zip(decks, expected)):
        assert want is not None, BAD[k]
        assert pylmp_error(deck, tmp_path / f"pylmp{k}") == want, BAD[k]


def test_no_molecule_attribute(tmp_path):
    deck = HEAD.replace("fix prop all property/atom mol ghost yes\n", "").replace(
        "set atom 1*2 mol 1\nset atom 3*4 mol 2\n", "") + "fix r all rigid/small molecule\n"
    decks = [deck, deck.replace("fix r all rigid/small molecule",
                                "neigh_modify exclude molecule/inter all")]
    wants = lammps_errors(decks, tmp_path / "lammps")
    assert wants == ["Fix rigid/small requires atom attribute molecule",
                     "Neigh_modify exclude molecule requires atom attribute molecule"]
    for k, (one, want) in enumerate(zip(decks, wants)):
        assert pylmp_error(one, tmp_path / f"pylmp{k}") == want


def test_accurate_run_style_refused(tmp_path):
    """pylmp's own run_style pylmp/accurate re-integrates contacts grain by grain, which a
    rigid body's constraint does not allow."""
    deck = HEAD + "fix r all rigid/small molecule\nrun_style pylmp/accurate\nrun 0\n"
    assert pylmp_error(deck, tmp_path) == ("Fix rigid/small with run_style pylmp/accurate is "
                                           "not modelled by pylmp (run_style verlet is)")
