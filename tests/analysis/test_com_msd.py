"""compute com, compute gyration and compute msd (com, average) against LAMMPS 22 Jul 2025 on grains drifting
across periodic sides and settling on a wall: thermo identical to the printed digit
(%.17g); their argument errors; and the closed form of a grain in uniform motion."""

import math

import pytest
from setup_harness import lammps_runs, pylmp_run

DECK = """units lj
atom_style sphere
boundary p p fm
comm_modify vel yes
region box block 0 5 0 5 0 8
create_box 2 box
lattice sc 1.0
region fill block 0 5 0 5 1 4
create_atoms 1 region fill
set type 1 type/fraction 2 0.3 12345
set type 1 diameter 0.95
set type 2 diameter 0.9
set group all density 1.0
velocity all create 1.0 4928 loop geom
velocity all set 8.0 4.0 NULL sum yes
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 1.0 vector 0 0 -1
fix zl all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
timestep 0.001
group small type 2
compute cm all com
compute cms small com
compute m all msd
compute mc small msd com yes
compute ma all msd average yes
compute mb small msd com yes average yes
compute g all gyration
compute gs small gyration
thermo_style custom step c_cm[*] c_cms[3] c_m[*] c_mc[*] c_ma[4] c_mb[*] c_g c_g[*] c_gs
thermo_modify format float %.17g
thermo 50
run 400
"""

UNIFORM = """units lj
atom_style sphere
boundary p p p
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 single 1.0 1.0 1.0
set atom 1 diameter 1.0 density 1.0
velocity all set 2.0 -1.0 0.5
fix 1 all nve/sphere
timestep 0.01
compute m all msd
compute c all com
thermo_style custom step c_m[*] c_c[*]
thermo 100
run 500
"""


def _thermo(lines):
    start = next(k for k, line in enumerate(lines) if line.lstrip().startswith("Step"))
    stop = next(k for k, line in enumerate(lines) if line.startswith("Loop time"))
    return lines[start:stop]


@pytest.mark.lammps
def test_com_and_msd_match_lammps(tmp_path):
    ref = lammps_runs({"msd": DECK}, tmp_path / "ref")["msd"]
    got = pylmp_run(DECK, tmp_path / "pylmp")
    assert ref.error is None and got.error is None, (ref.error, got.error)
    assert _thermo(got.lines) == _thermo(ref.lines)
    # grains crossed the periodic sides, so the unwrapping was exercised
    assert (got.lmp.system.atoms.image[:, 0] != 0).sum() > 10


def test_msd_of_uniform_motion_is_its_displacement_squared(tmp_path):
    got = pylmp_run(UNIFORM, tmp_path)
    assert got.error is None, got.error
    header = _thermo(got.lines)
    last = header[-1].split()
    t = 500 * 0.01
    dx, dy, dz = 2.0 * t, -1.0 * t, 0.5 * t
    msd = [float(w) for w in last[1:5]]
    expected = [dx * dx, dy * dy, dz * dz, dx * dx + dy * dy + dz * dz]
    for a, b in zip(msd, expected):
        assert math.isclose(a, b, rel_tol=1e-9)
    com = [float(w) for w in last[5:8]]
    for a, b in zip(com, (1.0 + dx, 1.0 + dy, 1.0 + dz)):
        assert math.isclose(a, b, rel_tol=1e-9)


ERRORS = ["compute a all com 1", "compute a all gyration 1", "compute a all msd foo", "compute a all msd com",
          "compute a all msd com maybe", "compute a all msd average",
          "compute a all msd average yes com"]


@pytest.mark.lammps
def test_com_msd_errors(tmp_path):
    from error_decks import lammps_errors, pylmp_error
    head = ("units lj\natom_style sphere\nregion b block 0 10 0 10 0 10\ncreate_box 1 b\n"
            "create_atoms 1 single 1 1 1\n")
    decks = [head + line + "\nrun 0\n" for line in ERRORS]
    theirs = lammps_errors(decks, tmp_path / "lammps")
    for k, deck in enumerate(decks):
        assert theirs[k] is not None, ERRORS[k]
        assert pylmp_error(deck, tmp_path / f"pylmp{k}") == theirs[k], ERRORS[k]
