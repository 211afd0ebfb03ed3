"""What the clump decks need besides the inserting fixes: neigh_modify exclude
molecule/intra|inter (Neighbor::exclusion's molecule rules) and atom_modify first
(Atom::first_reorder), against LAMMPS: the same atoms to the last bit, the same ERROR texts."""

from __future__ import annotations

import pytest
from deposit_harness import assert_same_insertions, dump_lines
from error_decks import lammps_errors, pylmp_error
from test_pour_clumps import FILES, HEAD_3D

pytestmark = pytest.mark.lammps

SCENE = HEAD_3D + [
    "neighbor 0.3 bin", "neigh_modify delay 0",
    "pair_style gran/hooke/history 4000.0 NULL 100.0 NULL 0.5 0", "pair_coeff * *",
    "fix z all wall/gran hooke/history 4000.0 NULL 100.0 NULL 0.5 0 zplane 0.1 NULL",
    "fix 1 all nve/sphere",
    "region slab block 3 17 3 17 2 12 units box",
    "fix ins all deposit 30 0 10 5151 region slab mol mix near 1.2 vz -1 -0.5 units box",
    "thermo 100", "thermo_style custom step atoms ke", "thermo_modify format float %.15g"]


@pytest.mark.parametrize("rule", ["molecule/intra all", "molecule/inter all",
                                  "molecule/intra loose"])
def test_molecule_exclusions_match_lammps(rule, tmp_path):
    """Clumps of overlapping spheres, not rigid: without their intra-molecule contacts they
    stay whole, without the inter-molecule ones they pass through each other."""
    deck = SCENE + ["group loose type 2", f"neigh_modify exclude {rule}"] + dump_lines(
        400, columns="id mol x y z vx vy vz omegax omegay omegaz") + ["run 400"]
    assert_same_insertions("\n".join(deck) + "\n", tmp_path, files=FILES)


def test_first_group_orders_atoms_as_lammps(tmp_path):
    """atom_modify first: the group's atoms kept at the front (the neighbor lists, and so the
    sums of the forces, follow that order)."""
    deck = ["atom_style sphere", "atom_modify map array first heavy", "boundary p p f",
            "comm_modify vel yes", "region reg block 0 8 0 8 0 8 units box",
            "create_box 2 reg", "create_atoms 1 random 120 7 reg overlap 0.9",
            "create_atoms 2 random 60 8 reg overlap 0.9", "group heavy type 2",
            "velocity all create 1.0 4 loop geom",
            "pair_style gran/hertz/history 4000.0 NULL 100.0 NULL 0.5 1", "pair_coeff * *",
            "fix 1 all nve/sphere", "timestep 0.001",
            "fix z all wall/gran hertz/history 4000.0 NULL 100.0 NULL 0.5 0 zplane 0 8",
            "neighbor 0.2 bin", "neigh_modify every 1 delay 0",
            "thermo 100", "thermo_style custom step atoms ke",
            "thermo_modify format float %.15g"] + dump_lines(
        300, columns="id x y z vx vy vz omegax omegay omegaz") + ["run 300"]
    assert_same_insertions("\n".join(deck) + "\n", tmp_path)


BAD = [
    "neigh_modify exclude molecule/intra",
    "neigh_modify exclude molecule/intra nope",
    "neigh_modify exclude molecule/inter all extra",
    "atom_modify first",
    "atom_modify first nope\nrun 0",
    "group g type 1\natom_modify first g sort 100 1.0",
    "group g type 1\natom_modify first g\natom_modify sort 100 1.0",
]


def test_bad_exclusions_and_first_groups_get_lammps_errors(tmp_path):
    head = ["atom_style sphere", "region reg block 0 10 0 10 0 10 units box",
            "create_box 1 reg", "create_atoms 1 random 5 1 reg"]
    decks = ["\n".join(head + ["fix prop all property/atom mol", line]) + "\n" for line in BAD]
    decks.append("\n".join(head + ["neigh_modify exclude molecule/intra all"]) + "\n")
    expected = lammps_errors(decks, tmp_path / "lammps")
    got = [pylmp_error(deck, tmp_path / f"pylmp{k}") for k, deck in enumerate(decks)]
    assert got == expected
    assert None not in expected
