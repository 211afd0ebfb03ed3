"""compute vacf against LAMMPS 22 Jul 2025 on a settling, thermostatted pile (all atoms and a
group, thermo at %.17g, also after a second run); free flight keeps it at |v0|^2; the
argument errors."""

import pytest
from setup_harness import lammps_runs, pylmp_run

DECK = """units lj
atom_style sphere
boundary p p fm
comm_modify vel yes
region box block 0 5 0 5 0 8
create_box 1 box
lattice sc 1.0
region fill block 0 5 0 5 0.5 4.5
create_atoms 1 region fill
set group all density 1.0
velocity all create 1.0 4928 loop geom
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 5.0 vector 0 0 -1
fix zl all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
timestep 0.001
region low block INF INF INF INF INF 2.2
group low region low
compute va all vacf
compute vl low vacf
thermo_style custom step c_va[*] c_vl[1] c_vl[4]
thermo_modify format float %.17g
thermo 50
run 150
velocity all scale 0.5
run 100
"""


def _is_number(word: str) -> bool:
    try:
        float(word)
    except ValueError:
        return False
    return True


def _thermo(lines):
    """The thermo rows: lines of numbers only, the first a step."""
    return [line for line in lines if line.split() and line.split()[0].isdigit()
            and all(_is_number(w) for w in line.split())]


@pytest.mark.lammps
def test_vacf_matches_lammps(tmp_path):
    ref = lammps_runs({"t": DECK}, tmp_path / "ref")["t"]
    got = pylmp_run(DECK, tmp_path / "pylmp")
    assert ref.error is None and got.error is None, (ref.error, got.error)
    theirs = _thermo(ref.lines)
    assert len(theirs) == 7
    assert _thermo(got.lines) == theirs


FREE = """units lj
atom_style sphere
region b block 0 10 0 10 0 10
create_box 1 b
create_atoms 1 single 1 1 1
create_atoms 1 single 2 2 2
velocity all set 0.5 -0.25 2.0
compute v all vacf
fix 1 all nve/sphere
thermo_style custom step c_v[*]
thermo_modify format float %.17g
run 20
"""


def test_vacf_of_free_flight_is_the_initial_speed_squared(tmp_path):
    got = pylmp_run(FREE, tmp_path)
    assert got.error is None, got.error
    last = [float(w) for w in _thermo(got.lines)[-1].split()]
    assert last[0] == 20
    assert last[1:] == [0.25, 0.0625, 4.0, 4.3125]


@pytest.mark.lammps
def test_vacf_errors(tmp_path):
    from error_decks import lammps_errors, pylmp_error
    deck = ("units lj\natom_style sphere\nregion b block 0 10 0 10 0 10\ncreate_box 1 b\n"
            "create_atoms 1 single 1 1 1\ncompute a all vacf x\nrun 0\n")
    theirs = lammps_errors([deck], tmp_path / "lammps")
    assert theirs[0] is not None
    assert pylmp_error(deck, tmp_path / "pylmp") == theirs[0]


RESTART = DECK.split("region low")[0] + """compute va all vacf
thermo_style custom step c_va[*]
thermo_modify format float %.17g
thermo 50
run 100
write_restart r.restart
clear
read_restart r.restart
comm_modify vel yes
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 5.0 vector 0 0 -1
fix zl all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
compute va all vacf
thermo_style custom step c_va[*]
thermo_modify format float %.17g
thermo 50
run 100
"""


@pytest.mark.lammps
def test_vacf_keeps_its_original_velocities_through_a_restart(tmp_path):
    ref = lammps_runs({"t": RESTART}, tmp_path / "ref")["t"]
    got = pylmp_run(RESTART, tmp_path / "pylmp")
    assert ref.error is None and got.error is None, (ref.error, got.error)
    theirs = _thermo(ref.lines)
    assert len(theirs) == 6
    # restored, not re-taken: after read_restart the correlation is not |v|^2 again
    assert theirs[3].split()[1:] != theirs[0].split()[1:]
    assert _thermo(got.lines) == theirs
