"""group ID dynamic against LAMMPS (src/group.cpp, src/fix_group.cpp): membership by region,
atom-style variable and custom property, every N, re-definition and group static, fixes acting
on the dynamic group while grains fall through the region; its ERROR texts, among them the
fixes that refuse dynamic groups; the closed form (the group holds exactly the atoms the
criteria select at the steps it is updated)."""

import numpy as np
import pytest
from error_decks import errors_as_lammps
from granular_pack import falling_pack

from pylmp.compare.testing import assert_agrees

pytestmark = pytest.mark.lammps

SCENE = falling_pack() + """region low block INF INF INF INF INF 3.0 units box
variable fast atom vx*vx+vy*vy+vz*vz>0.3
fix p all property/atom i_flag d_weight
set group all i_flag 1
set type 2 d_weight 0.0
set type 1 d_weight 1.5
"""
THERMO = """variable nlow equal count(low)
variable nfast equal count(fast)
variable nheavy equal count(heavy)
thermo_style custom step ke v_nlow v_nfast v_nheavy
thermo_modify format float %.17g norm no
thermo 5
"""
REGION_VAR = SCENE + """group low dynamic all region low
group fast dynamic small var fast every 3
group heavy dynamic all property weight property flag
fix drag low viscous 0.5
fix push fast addforce 0.2 0 0
""" + THERMO + """dump 1 all custom 20 dyn.dump id type x y z vx vy vz fx fy fz
dump_modify 1 format float %.17g sort id
run 60
group low dynamic all region low every 4
unfix push
fix push fast addforce 0 0.3 0
run 30
group fast static
run 20
"""


def test_dynamic_groups_match_lammps(tmp_path):
    assert_agrees(REGION_VAR, tmp_path, rtol=0.0)


def test_membership_is_the_criteria(tmp_path):
    """After each update the low group is exactly the atoms below z = 3 (the closed form)."""
    from shared_harness import run_deck
    deck = SCENE + "group low dynamic all region low\nrun 25\n"
    run = run_deck(deck, tmp_path)
    atoms = run.lmp.system.atoms
    bit = run.lmp.system.groups.bit("low")
    inside = (atoms.mask[: atoms.n] & bit) != 0
    run.lmp.release()
    # the mask was set after the last step's position update, before the forces: the atoms
    # were where they are now
    assert inside.any() and not inside.all()
    np.testing.assert_array_equal(inside, atoms.x[: atoms.n, 2] <= 3.0)


ERRORS = [
    "group g dynamic all region nope", "group g dynamic all var nope",
    "group g dynamic all property nope", "group g dynamic all every 0",
    "group g dynamic all every 1.5", "group g dynamic all bogus 1", "group g dynamic nope region low",
    "group all dynamic all region low", "group g dynamic g region low", "group g dynamic all",
    "group g dynamic all region", "group g dynamic all property",
    "group g dynamic all region low\ngroup h dynamic g region low",
    "group g dynamic all region low\ngroup h dynamic all region low\n"
    "group g dynamic h region low",
    "variable e equal 1\ngroup g dynamic all var e",
    "group g dynamic all region low\ngroup h subtract all g",
    "group g dynamic all region low\ngroup h union all g",
    "group g dynamic all region low\ngroup h intersect all g",
    "group g dynamic all region low\ngroup g static extra",
    "group g dynamic all region low\nfix 5 g freeze",
    "group g dynamic all region low\nfix 5 g move linear 1 0 0",
    "group g dynamic all region low\nfix 5 g spring/self 1",
    "group g dynamic all region low\nfix 5 g ave/atom 1 1 1 x",
    "group g dynamic all region low\nfix 5 g store/state 1 x",
    "group g dynamic all region low\nfix 5 g print 1 hi",
    "group g dynamic all region low\nfix 5 g wall/gran hooke 2000 NULL 50 NULL 0.5 1 zplane 0 8",
    "group g dynamic all region low\nfix 5 g wall/gran/region hooke 2000 NULL 50 NULL 0.5 1 "
    "region low",
    "group g dynamic all region low\ncompute 5 g msd", "group all dynamic small region low",
    "group g dynamic all region low\nneigh_modify exclude group g all",
    "group g dynamic all region low\ngroup g static\nfix 5 g freeze\nfix 6 g nope",
]
lammps_messages, test_group_dynamic_errors_as_lammps = errors_as_lammps(SCENE, ERRORS,
                                                                         "\nrun 0\n")
