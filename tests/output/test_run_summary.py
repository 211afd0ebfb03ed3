"""The run command and the lines around its thermo table, against LAMMPS: the setup banner,
the loop summary (timings masked: they are each engine's own), per-rank statistics, neighbor
counts, and which thermo rows each of run's options (pre/post/every/upto/start/stop) prints."""

import pytest
from output_harness import SCENE, both, summary_lines, thermo_blocks

pytestmark = pytest.mark.lammps


def test_run_options(tmp_path):
    deck = SCENE + """
thermo_style custom step atoms ke
thermo 3
run 10 post no
run 10 pre no post no
run 10 pre no
run 7 every 3 "print hello" "print 'step $(step)'"
run 5 pre no every 2 NULL
run 45 upto
run 5 start 0 stop 100
"""
    ref, ours = both(tmp_path, deck)
    assert summary_lines(ours.stdout) == summary_lines(ref.stdout)
    assert thermo_blocks(ours.stdout) == thermo_blocks(ref.stdout)
    printed = [line for line in ours.stdout.splitlines() if line.startswith(("hello", "step"))]
    assert printed == [line for line in ref.stdout.splitlines()
                       if line.startswith(("hello", "step"))]


def test_summary_in_si_units_has_no_performance_line(tmp_path):
    deck = """
units si
atom_style sphere
boundary p p p
comm_modify vel yes
region reg block 0 0.01 0 0.01 0 0.01 units box
create_box 1 reg
create_atoms 1 random 20 7 NULL overlap 0.002
set type 1 diameter 0.0005
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
neigh_modify check no
fix 1 all nve/sphere
thermo_style custom step atoms
run 3
run 0
"""
    ref, ours = both(tmp_path, deck)
    assert summary_lines(ours.stdout) == summary_lines(ref.stdout)
    assert not any(line.startswith("Performance") for line in ours.stdout.splitlines())
