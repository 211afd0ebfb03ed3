"""fix vector against LAMMPS: intensive and extensive computes (scalars and vector elements)
recorded every N steps across two runs, an nmax ring of rows, read back as f_ID[i] and
f_ID[i][j] in formulas; its ERROR texts; the closed form of recording the step number."""

import pytest
from error_decks import errors_as_lammps
from granular_pack import falling_pack

from pylmp.compare.testing import run_both

SCENE = falling_pack() + "compute rot all erotate/sphere\ncompute kk all ke\n"
DECK = SCENE + """fix v1 all vector 5 c_thermo_temp
fix v2 all vector 10 c_rot c_kk nmax 3
fix v3 all vector 4 c_thermo_press[3]
thermo_style custom step ke c_rot
thermo_modify format float %.17g norm no
thermo 10
run 30
print "A $(f_v1[1]:%.17g) $(f_v1[7]:%.17g) $(f_v2[1][1]:%.17g) $(f_v2[3][2]:%.17g) $(f_v3[8]:%.17g)"
run 25
print "B $(f_v1[12]:%.17g) $(f_v2[1][1]:%.17g) $(f_v2[2][2]:%.17g) $(f_v2[3][1]:%.17g) $(f_v3[14]:%.17g)"
variable n1 equal f_v1[12]
print "C ${n1}"
"""


def _printed(run) -> list[str]:
    return [line for line in run.stdout.splitlines() if line[:2] in ("A ", "B ", "C ")]


@pytest.mark.lammps
def test_vector_matches_lammps(tmp_path):
    lammps_run, pylmp_run = run_both(DECK, tmp_path)
    assert len(_printed(lammps_run)) == 3
    assert _printed(pylmp_run) == _printed(lammps_run)


ERRORS = [
    "fix 4 all vector", "fix 4 all vector 5", "fix 4 all vector 0 c_thermo_temp",
    "fix 4 all vector 5 x", "fix 4 all vector 5 c_foo", "fix 4 all vector 5 c_thermo_press[7]",
    "fix 4 all vector 5 f_1", "fix 4 all vector 5 f_3[1]", "fix 4 all vector 5 v_foo",
    "fix 4 all vector 5 c_thermo_temp nmax", "fix 4 all vector 5 c_thermo_temp nmax 0",
    "fix 4 all vector 5 c_thermo_temp[1][2]", "fix 4 all vector 5 c_thermo_temp bogus",
    "fix 4 all vector 5 c_thermo_press[*]", "fix 4 all vector 5 c_thermo_temp c_rot",
    "fix 4 all vector 5 c_rot[1]", "fix 4 all vector 5 c_thermo_temp[7]",
    "variable a atom x\nfix 4 all vector 5 v_a", "variable a equal 1\nfix 4 all vector 5 v_a[1]",
    "fix 5 all vector 5 c_thermo_temp\nfix 4 all vector 2 f_5",
    "fix 4 all vector 5 c_rot\nuncompute rot",
]
lammps_messages, test_vector_errors_as_lammps = errors_as_lammps(SCENE, ERRORS, "\nrun 0\n")


def test_records_every_nth_step_and_keeps_the_last_nmax(inprocess):
    """Recording the step: row i holds (i - 1) N from the first multiple of N at or after the
    definition; with nmax 3 only the last three, oldest first."""
    run = inprocess(SCENE + "run 3\nvariable s equal step\nfix all_rows all vector 4 v_s\n"
                    "fix last all vector 4 v_s v_s nmax 3\nrun 30\n")
    every = run.system.find_fix("all_rows")
    assert every.size_vector == 8
    assert [every.compute_vector(i) for i in range(8)] == [4.0 * k for k in range(1, 9)]
    last = run.system.find_fix("last")
    assert last.size_array_rows == 3
    assert [last.compute_array(i, 1) for i in range(3)] == [24.0, 28.0, 32.0]
