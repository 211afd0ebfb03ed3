"""fix ave/histo against LAMMPS 22 Jul 2025 on a settling pile: per-atom attributes with
beyond extra and ave running, a per-atom compute with ave window, global scalars, an
atom-style variable with beyond end and overwrite, local pair distances, a global array
column (compute rdf): the files, and thermo reading the fix's vector and array, identical;
the argument errors; the closed form (counts of known values)."""

import numpy as np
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
compute ke all ke/atom
compute pl all pair/local dist
compute r all rdf 10
variable sp atom sqrt(vx*vx+vy*vy+vz*vz)
group low region fill
fix h1 all ave/histo 10 5 50 -2.0 2.0 8 vx vy vz mode vector ave running beyond extra file h1.out
fix h2 low ave/histo 10 1 50 0 0.5 5 c_ke file h2.out ave window 2 mode vector
fix h3 all ave/histo 25 2 50 -1 1 4 c_thermo_press[1] c_thermo_temp file h3.out
fix h4 all ave/histo 50 1 50 0.0 1.0 6 v_sp mode vector beyond end ave running overwrite file h4.out title1 "# speeds"
fix h5 all ave/histo 5 2 50 0.5 1.0 5 c_pl mode vector kind local file h5.out
fix h6 all ave/histo 50 1 50 0.0 3.0 6 c_r[2] mode vector file h6.out
thermo_style custom step f_h1[1] f_h1[2] f_h1[3] f_h1[4] f_h2[3][2] f_h2[1][1] f_h1[4][3] f_h5[1] f_h4[2][3]
thermo_modify format float %.17g
thermo 50
run 200
"""


def _thermo(lines):
    start = next(k for k, line in enumerate(lines) if line.lstrip().startswith("Step"))
    stop = next(k for k, line in enumerate(lines) if line.startswith("Loop time"))
    return lines[start:stop]


@pytest.mark.lammps
def test_ave_histo_matches_lammps(tmp_path):
    ref = lammps_runs({"histo": DECK}, tmp_path / "ref")["histo"]
    got = pylmp_run(DECK, tmp_path / "pylmp")
    assert ref.error is None and got.error is None, (ref.error, got.error)
    assert _thermo(got.lines) == _thermo(ref.lines)
    for name in ("h1.out", "h2.out", "h3.out", "h4.out", "h5.out", "h6.out"):
        ours = (tmp_path / "pylmp" / name).read_text()
        assert ours == (ref.workdir / name).read_text(), name
        assert len(ours.splitlines()) > 3


def test_counts_of_known_values(tmp_path):
    deck = """units lj
atom_style sphere
region box block 0 10 0 10 0 10
create_box 1 box
create_atoms 1 single 1.0 1.0 1.0
create_atoms 1 single 2.5 1.0 1.0
create_atoms 1 single 4.0 1.0 1.0
create_atoms 1 single 9.5 1.0 1.0
fix h all ave/histo 1 1 1 0.0 5.0 5 x mode vector
run 0
"""
    got = pylmp_run(deck, tmp_path)
    assert got.error is None, got.error
    fix = got.lmp.system.find_fix("h")
    counts = [fix.compute_array(i, 1) for i in range(5)]
    assert counts == [0.0, 1.0, 1.0, 0.0, 1.0]
    assert [fix.compute_vector(i) for i in range(4)] == [3.0, 1.0, 1.0, 9.5]
    assert np.isclose(fix.compute_array(2, 0), 2.5)


ERRORS = ["10 5 50 -2 2 8", "0 1 10 0 1 4 vx", "10 1 15 0 1 4 vx", "10 1 50 0 1 4 vx",
          "10 1 50 0 1 4 vx mode vector foo", "10 1 50 0 1 4 vx mode bad",
          "10 1 50 0 1 4 vx mode vector beyond bad", "10 1 50 0 1 4 vx mode vector ave window",
          "10 1 50 0 1 4 vx mode vector ave one overwrite",
          "10 1 50 0 1 4 c_thermo_temp vx mode vector", "10 1 50 0 1 4 c_nope",
          "10 1 50 0 1 4 c_thermo_temp kind peratom",
          "10 1 50 0 1 4 c_thermo_press mode vector kind bad", "10 1 50 0 1 4 v_nope",
          "10 1 50 0 1 4 c_thermo_press[7]", "10 5 50 x 1 4 vx",
          "10 1 50 0 1 4 c_ka[1] mode vector", "10 1 50 0 1 4 c_thermo_press[1] mode vector",
          "10 1 50 0 1 4 v_at", "10 1 50 0 1 4 v_eq mode vector", "10 1 50 0 1 4 f_nope",
          "10 1 50 0 1 4 c_ka mode vector kind local", "10 1 50 0 1 4 vx mode vector start",
          "10 1 50 0 1 4 vx mode vector title1"]


@pytest.mark.lammps
def test_ave_histo_errors(tmp_path):
    from error_decks import lammps_errors, pylmp_error
    head = ("units lj\natom_style sphere\nregion b block 0 10 0 10 0 10\ncreate_box 1 b\n"
            "create_atoms 1 single 1 1 1\ncompute ka all ke/atom\nvariable at atom vx\n"
            "variable eq equal 1\n")
    decks = [head + f"fix a all ave/histo {line}\nrun 0\n" for line in ERRORS]
    theirs = lammps_errors(decks, tmp_path / "lammps")
    for k, deck in enumerate(decks):
        assert theirs[k] is not None, ERRORS[k]
        assert pylmp_error(deck, tmp_path / f"pylmp{k}") == theirs[k], ERRORS[k]
