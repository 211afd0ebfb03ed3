"""fix ave/correlate against LAMMPS: a Hertzian pack falling on a wall, its kinetic energy,
a temperature and a vector element correlated (each type, ave one and running, start,
prefactor, overwrite, titles); the files byte-identical and f_ID[i][j] identical in thermo at
%.17g, across two runs; its ERROR texts; the closed form of a constant signal."""

import pytest
from error_decks import errors_as_lammps
from granular_pack import falling_pack

from pylmp.compare.testing import assert_agrees

SCENE = falling_pack("hertz/history", size=5.0, spacing=1.2, small=0.9) + """compute t all temp
variable k equal ke
variable s equal 0.5*step
"""

pytestmark = pytest.mark.lammps


# one fix per type, all in one deck (IDs 5-10, files c5.txt-c10.txt)
FIXES = [
    "ave/correlate 2 4 10 v_k c_t",
    "ave/correlate 1 5 10 v_k c_t c_thermo_press[3] type upper ave running overwrite "
    "prefactor 0.5",
    "ave/correlate 2 3 10 v_k v_s c_t type lower start 14 title1 T1",
    "ave/correlate 2 5 10 v_k c_t type auto/upper ave running",
    "ave/correlate 2 5 10 v_k v_s c_t type auto/lower title2 two",
    "ave/correlate 2 3 10 v_k c_t type full ave running title3 T3",
]


def test_ave_correlate_matches_lammps(tmp_path):
    """auto; upper, running, overwrite, prefactor; lower on a group with start and title1;
    auto/upper; auto/lower with title2; full with title3."""
    fixes = "".join(f"fix {5 + k} {'small' if k == 2 else 'all'} {f} file c{5 + k}.txt\n"
                    for k, f in enumerate(FIXES))
    columns = " ".join(f"f_{5 + k}[2][2] f_{5 + k}[3][3]" for k in range(len(FIXES)))
    deck = (SCENE + fixes + f"""thermo_style custom step ke f_5[1][1] f_6[2][3] {columns}
thermo_modify format float %.17g norm no
thermo 10
run 60
run 30
""")
    assert_agrees(deck, tmp_path, rtol=0.0)
    for k in range(len(FIXES)):
        ours = (tmp_path / "pylmp" / f"c{5 + k}.txt").read_text()
        assert ours == (tmp_path / "lammps" / f"c{5 + k}.txt").read_text(), k
        assert ours.count("\n") > 6


ERRORS = """fix 5 all ave/correlate 1 5 10
fix 5 all ave/correlate 1 5 10 v_k type foo
fix 5 all ave/correlate 1 5 10 v_k type
fix 5 all ave/correlate 1 5 10 v_k ave window 3
fix 5 all ave/correlate 0 5 10 v_k
fix 5 all ave/correlate 1 0 10 v_k
fix 5 all ave/correlate 1 5 0 v_k
fix 5 all ave/correlate 3 5 10 v_k
fix 5 all ave/correlate 1 11 10 v_k ave running
fix 5 all ave/correlate 1 5 10 v_k overwrite
fix 5 all ave/correlate 1 5 10 v_k bogus
fix 5 all ave/correlate 1 5 10 v_nope
fix 5 all ave/correlate 1 5 10 v_k[2]
fix 5 all ave/correlate 1 5 10 v_k prefactor
fix 5 all ave/correlate 1 5 10 c_nope
fix 5 all ave/correlate 1 5 10 f_nope
fix 5 all ave/correlate 1 5 10 v_k start x
fix 5 all ave/correlate 1 5 10 c_t[1][2]
fix 5 all ave/correlate 1 5 10 c_t[9]
fix 5 all ave/correlate 1 5 10 f_1
fix 5 all ave/correlate 1 5 10 f_1[1]
variable c atom x|fix 5 all ave/correlate 1 5 10 v_c
fix 4 all ave/time 5 1 5 v_k|fix 5 all ave/correlate 3 5 15 f_4
fix 5 all ave/correlate 1 5 10 v_k file
fix 5 all ave/correlate 1 5 10 v_k title2"""
ERRORS = [deck.replace("|", "\n") for deck in ERRORS.splitlines()]

lammps_messages, test_ave_correlate_errors_as_lammps = errors_as_lammps(
    SCENE, ERRORS, "\nrun 0\n")


def test_constant_signal_correlates_to_its_square(inprocess):
    """A constant value c: every lag's correlation is c^2 times the prefactor, the counts
    fall by one per lag (ave running: 7 samples at steps 0, 2, ..., 12)."""
    run = inprocess("""atom_style sphere
region box block 0 4 0 4 0 4
create_box 1 box
variable c equal 3.0
fix 5 all ave/correlate 2 4 12 v_c ave running prefactor 2.0
run 12
""")
    assert run.error is None, run.error
    fix = run.system.find_fix("5")
    assert [fix.compute_array(i, 1) for i in range(4)] == [7.0, 6.0, 5.0, 4.0]
    assert [fix.compute_array(i, 0) for i in range(4)] == [0.0, 2.0, 4.0, 6.0]
    assert [fix.compute_array(i, 2) for i in range(4)] == [18.0] * 4
