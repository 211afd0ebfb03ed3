"""fix print against LAMMPS: the printed lines and the file (title, append, screen no), the
schedule across runs (N, a step variable, run pre no, start/stop), and LAMMPS's ERROR texts."""

import pytest
from error_decks import lammps_errors, pylmp_error

pytestmark = pytest.mark.lammps

SCENE = """units lj
atom_style sphere
region box block 0 4 0 3 0 5
create_box 1 box
create_atoms 1 single 1 1 1
create_atoms 1 single 2 2 2
velocity all set 0.1 0 0
variable s equal step
variable nx equal 'v_s + 7'
fix 1 all nve/sphere
"""
DECK = SCENE + """
fix p all print 3 "step $s x ${s} $(v_s*2) ke $(ke:%.6f) t $(c_thermo_temp)" title 'my title' file out.txt
fix q all print v_nx 'nx $s' append app.txt screen no
run 7
run 4
unfix p
fix r all print 2 "again $s"
run 5
run 3 pre no post no
run 3 start 0 stop 30
"""


def printed(run) -> list[str]:
    return [line for line in run.stdout.splitlines()
            if line.startswith(("step ", "nx ", "again "))]


def test_prints_and_files_as_lammps(lammps, pylmp):
    ref, got = lammps(DECK), pylmp(DECK)
    assert ref.returncode == got.returncode == 0
    assert printed(got) == printed(ref)
    assert len(printed(ref)) == 4 + 6
    for name in ("out.txt", "app.txt"):
        assert (got.workdir / name).read_text() == (ref.workdir / name).read_text()


ERRORS = [
    "fix p all print", "fix p all print 0 hi", "fix p all print -2 hi", "fix p all print x hi",
    "fix p all print 10 hi foo", "fix p all print 10 hi file",
    "fix p all print 10 hi screen maybe", "fix p all print 10 hi title",
    "fix p all print v_nope hi\nrun 1", "variable q string 5\nfix p all print v_q hi\nrun 1",
    "fix p all print v_s hi\nrun 1", "fix p all print 10 hi file /no/such/dir/x.txt",
]


@pytest.fixture(scope="module")
def lammps_messages(tmp_path_factory):
    return dict(zip(ERRORS, lammps_errors([SCENE + t + "\n" for t in ERRORS],
                                          tmp_path_factory.mktemp("lammps"))))


@pytest.mark.lammps
@pytest.mark.parametrize("tail", ERRORS)
def test_errors_as_lammps(tail, lammps_messages, tmp_path):
    assert lammps_messages[tail] is not None
    assert pylmp_error(SCENE + tail + "\n", tmp_path) == lammps_messages[tail]
