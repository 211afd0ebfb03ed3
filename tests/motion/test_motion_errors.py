"""Bad arguments to fix move, fix viscous, fix momentum and compute temp/sphere: pylmp raises the message LAMMPS
prints for the same commands (taken from a LAMMPS run, not written down here)."""

import pytest
from setup_harness import lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

MOVE = "fix 1 all move"
CASES = [
    [MOVE], [f"{MOVE} foo"], [f"{MOVE} linear 1 1"], [f"{MOVE} linear x 1 1"],
    [f"{MOVE} wiggle 1 1 1"], [f"{MOVE} wiggle 1 1 1 0"], [f"{MOVE} wiggle 1 NULL 1 -0.5"],
    [f"{MOVE} rotate 0 0 0 0 0 1"], [f"{MOVE} rotate 0 0 0 0 0 1 0"],
    [f"{MOVE} rotate 0 0 0 0 0 0 1"], [f"{MOVE} rotate 0 0 0 0 0 1 -1 units box foo"],
    [f"{MOVE} transrot 1 0 0 0 0 0 0 0 1"], [f"{MOVE} transrot 1 0 0 0 0 0 0 0 1 -2"],
    [f"{MOVE} transrot NULL 0 0 0 0 0 0 0 1 2"], [f"{MOVE} transrot 1 0 0 0 0 0 0 0 0 2"],
    [f"{MOVE} variable NULL NULL NULL NULL NULL"], [f"{MOVE} variable x NULL NULL NULL NULL NULL"],
    [f"{MOVE} variable NULL NULL NULL NULL NULL 3"],
    [f"{MOVE} variable v_a NULL NULL NULL NULL NULL"],
    [f"{MOVE} linear 1 1 1 units"], [f"{MOVE} linear 1 1 1 units foo"],
    [f"{MOVE} linear 1 1 1 foo"], [f"{MOVE} linear 1 1 1 update dipole"],
    [f"{MOVE} rotate 0 0 0 0 0 1 1 update dipole"], [f"{MOVE} rotate 0 0 0 0 0 1 1 update foo"],
    [f"{MOVE} rotate 0 0 0 0 0 1 1 update"], [f"{MOVE} wiggle 1 1 1 0 units foo"],
    # viscous
    ["fix 1 all viscous"], ["fix 1 all viscous x"], ["fix 1 all viscous 1.0 scale"],
    ["fix 1 all viscous 1.0 scale 1"], ["fix 1 all viscous 1.0 scale 2 1.0"],
    ["fix 1 all viscous 1.0 scale 0 1.0"], ["fix 1 all viscous 1.0 scale x 1.0"],
    ["fix 1 all viscous 1.0 scale 1 y"], ["fix 1 all viscous 1.0 foo"],
    # momentum
    ["fix 1 all momentum"], ["fix 1 all momentum 0 linear 1 1 1"],
    ["fix 1 all momentum x linear 1 1 1"], ["fix 1 all momentum 1"],
    ["fix 1 all momentum 1 rescale"], ["fix 1 all momentum 1 linear 1 1"],
    ["fix 1 all momentum 1 linear 1 2 1"], ["fix 1 all momentum 1 linear 1 yes 1"],
    ["fix 1 all momentum 1 foo"], ["group none empty", "fix 1 none momentum 1 linear 1 1 1"],
]


CASES_2D = [[f"{MOVE} linear 1 1 1"], [f"{MOVE} wiggle 1 1 1 1"],
            [f"{MOVE} rotate 0 0 0 1 0 1 1"], [f"{MOVE} transrot 0 0 1 0 0 0 0 0 1 1"],
            [f"{MOVE} transrot 0 0 0 0 0 0 0 1 1 1"],
            [f"{MOVE} variable NULL NULL v_a NULL NULL NULL"],
            [f"{MOVE} variable NULL NULL NULL NULL NULL v_a"]]


HEAD_3D = """units lj
atom_style sphere
region box block 0 10 0 10 0 10
create_box 1 box
create_atoms 1 single 5 5 5
create_atoms 1 single 6 6 6
"""
HEAD_2D = """units lj
dimension 2
atom_style sphere
region box block 0 10 0 10 -0.5 0.5
create_box 1 box
create_atoms 1 single 5 5 0
create_atoms 1 single 6 6 0
"""


def _decks():
    decks = {}
    for head, cases in ((HEAD_3D, CASES), (HEAD_2D, CASES_2D)):
        for commands in cases:
            decks[_name(head, commands)] = head + "\n".join(commands) + "\nrun 0\n"
    return decks


def _name(head, commands):
    return ("2d_" if head is HEAD_2D else "") + str(abs(hash(tuple(commands))))


@pytest.fixture(scope="module")
def lammps_results(tmp_path_factory):
    return lammps_runs(_decks(), tmp_path_factory.mktemp("motion_errors"))


@pytest.mark.parametrize("commands", CASES, ids=lambda c: " | ".join(c))
def test_message_is_lammps_own(commands, lammps_results, tmp_path):
    name = _name(HEAD_3D, commands)
    ref = lammps_results[name]
    got = pylmp_run(_decks()[name], tmp_path)
    assert ref.error is not None
    assert got.error == ref.error
@pytest.mark.parametrize("commands", CASES_2D, ids=lambda c: " | ".join(c))
def test_2d_message_is_lammps_own(commands, lammps_results, tmp_path):
    name = _name(HEAD_2D, commands)
    ref = lammps_results[name]
    got = pylmp_run(_decks()[name], tmp_path)
    assert ref.error is not None
    assert got.error == ref.error
