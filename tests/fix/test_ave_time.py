"""fix ave/time against LAMMPS: every file (scalar and vector mode, ave one/running/window,
off, start, format, titles, overwrite, YAML) byte-identical, f_ID values in thermo identical
across two runs; the schedule against closed forms; LAMMPS's ERROR texts."""

import re

import pytest
from error_decks import lammps_errors, pylmp_error

SCENE = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 6 0 6 0 10 units box
create_box 1 box
create_atoms 1 random 40 5151 NULL units box overlap 1.0 maxtry 200
velocity all create 2.0 4321 loop geom
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 10
compute rot all erotate/sphere
compute r all reduce sum vx vy vz
compute t2 all temp
variable ke2 equal 2*ke
variable s equal step
"""
AVERAGES = """
fix a all ave/time 5 4 20 c_thermo_temp c_rot v_ke2 c_thermo_press[*] c_r[2] file a.txt
fix b all ave/time 10 1 10 c_thermo_temp v_ke2 ave running off 2 file b.txt format %20.16g start 30
fix c all ave/time 2 5 20 c_thermo_temp ave window 3 file c.txt title1 "first" title2 "second"
fix d all ave/time 1 1 5 c_t2 c_thermo_temp mode vector file d.txt ave window 2
fix e all ave/time 5 2 10 c_r mode vector file e.txt ave running overwrite
fix y all ave/time 5 1 20 c_rot v_ke2 file y.yaml
thermo_style custom step ke f_a[1] f_a[3] f_b[1] f_c f_d[2][1] f_e[3]
thermo_modify format float %.15g
thermo 20
run 100
run 37
"""
FILES = ("a.txt", "b.txt", "c.txt", "d.txt", "e.txt", "y.yaml")


def thermo_rows(run) -> list[str]:
    return [ln for ln in run.stdout.splitlines() if re.match(r"^\s+\d+\s", ln)]


@pytest.mark.lammps
def test_files_and_thermo_as_lammps(lammps, pylmp):
    ref, got = lammps(SCENE + AVERAGES), pylmp(SCENE + AVERAGES)
    assert ref.returncode == got.returncode == 0
    assert thermo_rows(got) == thermo_rows(ref)
    for name in FILES:
        assert (got.workdir / name).read_text() == (ref.workdir / name).read_text(), name


def test_schedule_closed_form(pylmp):
    """Samples of the step number on steps 6, 8, 10 average to 8; a running average of the
    epochs ending on 10, 20, 30 is their mean; a window of 2 keeps the last two."""
    deck = SCENE + """
fix a all ave/time 2 3 10 v_s file a.txt
fix b all ave/time 2 3 10 v_s ave running file b.txt
fix c all ave/time 2 3 10 v_s ave window 2 file c.txt
run 30
"""
    got = pylmp(deck)
    assert got.returncode == 0, got.stdout

    def column(name):
        lines = (got.workdir / name).read_text().splitlines()[2:]
        return [tuple(float(w) for w in ln.split()) for ln in lines]

    assert column("a.txt") == [(10, 8), (20, 18), (30, 28)]
    assert column("b.txt") == [(10, 8), (20, 13), (30, 18)]
    assert column("c.txt") == [(10, 8), (20, 13), (30, 23)]


ERRORS = [
    "fix a all ave/time 1 1", "fix a all ave/time 1 1 1 foo", "fix a all ave/time 0 1 1 v_s",
    "fix a all ave/time 1 0 1 v_s", "fix a all ave/time 1 1 0 v_s",
    "fix a all ave/time 2 1 3 v_s", "fix a all ave/time 2 3 4 v_s",
    "fix a all ave/time 1 1 1 v_s file", "fix a all ave/time 1 1 1 v_s ave",
    "fix a all ave/time 1 1 1 v_s ave foo", "fix a all ave/time 1 1 1 v_s ave window",
    "fix a all ave/time 1 1 1 v_s ave window 0", "fix a all ave/time 1 1 1 v_s start",
    "fix a all ave/time 1 1 1 v_s mode", "fix a all ave/time 1 1 1 v_s mode foo",
    "fix a all ave/time 1 1 1 v_s off", "fix a all ave/time 1 1 1 v_s off 2",
    "fix a all ave/time 1 1 1 v_s overwrite", "fix a all ave/time 1 1 1 v_s format",
    "fix a all ave/time 1 1 1 v_s title1", "fix a all ave/time 1 1 1 v_s bogus",
    "fix a all ave/time 1 1 1 c_nope", "fix a all ave/time 1 1 1 c_thermo_temp[7]",
    "fix a all ave/time 1 1 1 c_r", "fix a all ave/time 1 1 1 f_1",
    "fix a all ave/time 1 1 1 f_nope", "fix a all ave/time 1 1 1 v_nope",
    "variable t string hi\nfix a all ave/time 1 1 1 v_t", "fix a all ave/time 1 1 1 v_s[1]",
    "fix a all ave/time 1 1 1 c_r c_thermo_temp mode vector",
    "fix a all ave/time 1 1 1 c_thermo_press c_thermo_temp mode vector",
    "fix a all ave/time 1 1 1 c_thermo_temp[1][2]",
    "fix a all ave/time 1 1 1 v_s file /no/such/dir/f",
    "fix a all ave/time 1 1 1 c_thermo_temp[1] mode vector",
    "fix a all ave/time 1 1 1 v_s mode vector",
    "fix a all ave/time 1 1 1 v_s\nthermo_style custom step f_a[1]",
    "fix a all ave/time 1 1 1 c_t2 c_rot\nthermo_style custom step f_a[3]",
    "fix a all ave/time 1 1 1 c_t2 c_thermo_temp mode vector\n"
    "thermo_style custom step f_a[2][3]",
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
