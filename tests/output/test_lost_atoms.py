"""thermo_modify lost: atoms leaving through a non-periodic boundary are an error at the next
thermo output (LAMMPS's default), a warning the first time, or ignored; the Atoms column and
the loop summary count what is left."""

import pytest
from output_harness import both, lammps_messages, pylmp_messages, thermo_blocks

pytestmark = pytest.mark.lammps

ESCAPE = """\
atom_style sphere
boundary p p f
newton off
comm_modify vel yes
region reg block 0 10 0 10 0 10 units box
create_box 1 reg
create_atoms 1 random 30 4 NULL overlap 1.5
velocity all create 30.0 17 loop geom
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
timestep 0.001
fix 1 all nve/sphere
thermo_style custom step atoms ke
thermo 50
"""


@pytest.mark.parametrize("mode", ["warn", "ignore"])
def test_lost_atoms_warned_or_ignored(tmp_path, mode):
    deck = ESCAPE + f"thermo_modify lost {mode}\nrun 250\nrun 100\n"
    ref, ours = both(tmp_path, deck)
    assert thermo_blocks(ours.stdout) == thermo_blocks(ref.stdout)
    loop = [line.split(" steps ")[1] for line in ours.stdout.splitlines()
            if line.startswith("Loop time")]
    assert loop == [line.split(" steps ")[1] for line in ref.stdout.splitlines()
                    if line.startswith("Loop time")]


def test_lost_atoms_are_an_error_by_default(tmp_path):
    deck = ESCAPE + "run 250\n"
    expected = lammps_messages(tmp_path, deck)
    assert expected and expected[-1].startswith("ERROR: Lost atoms: original 30 current")
    assert pylmp_messages(tmp_path, deck) == expected
