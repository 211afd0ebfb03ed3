"""The setup commands through the command line: the same deck through ``lmp`` and
``python -m pylmp`` (pylmp.compare.engines), data files and printed lines compared."""

import pytest
from setup_harness import normalise

pytestmark = pytest.mark.lammps

DECK = """# a granular scene built every way the setup commands allow
units           lj
atom_style      sphere
dimension       3
boundary        p p fm
newton          off
comm_modify     vel yes
lattice         fcc 0.6
region          box block 0 5 0 5 0 8
create_box      3 box
region          lower block INF INF INF INF 0 3
create_atoms    1 region lower
region          ball sphere 2.5 2.5 6 1.2
create_atoms    2 random 25 8817 ball overlap 0.6 maxtry 100
group           grains type 1 2
set             type 2 diameter 0.6 density 2.0
set             group grains omega 0 0 0.1
velocity        grains create 0.5 4311 dist gaussian mom yes rot yes
timestep        0.001
reset_timestep  10
write_data      out.data
"""


def test_command_line_matches_lammps(lammps, pylmp):
    ref = lammps(DECK)
    got = pylmp(DECK)
    assert ref.returncode == 0 and got.returncode == 0, got.stdout + got.stderr
    assert (got.workdir / "out.data").read_text() == (ref.workdir / "out.data").read_text()

    def lines(run):
        return [ln for ln in normalise(run.stdout.splitlines()) if not ln.startswith("pylmp ")]
    assert lines(got) == lines(ref)
