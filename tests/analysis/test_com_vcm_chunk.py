"""compute com/chunk and vcm/chunk against LAMMPS 22 Jul 2025: layers of a drifting pile that
crosses the periodic sides (bins in z; molecule-free type chunks with ids once), read by fix
ave/time mode vector and thermo: the file and the thermo digits identical; the errors."""

import pytest
from setup_harness import lammps_runs, pylmp_run

DECK = """units lj
atom_style sphere
boundary p p fm
comm_modify vel yes
region box block 0 5 0 5 0 8
create_box 2 box
lattice sc 1.0
region fill block 0 5 0 5 0.5 4.5
create_atoms 1 region fill
set type 1 type/fraction 2 0.4 12345
set group all density 1.0
velocity all create 1.0 4928 loop geom
velocity all set 6.0 3.0 NULL sum yes
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 5.0 vector 0 0 -1
fix zl all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
timestep 0.001
compute layers all chunk/atom bin/1d z lower 1.0 units box
compute kinds all chunk/atom type ids once
compute lc all com/chunk layers
compute lv all vcm/chunk layers
compute kc all com/chunk kinds
fix av all ave/time 50 1 50 c_lc[*] c_lv[*] file chunks.out mode vector
thermo_style custom step c_lc[2][1] c_lv[3][2] c_kc[1][1] c_kc[2][3]
thermo_modify format float %.17g
thermo 50
run 300
"""


def _thermo(lines):
    start = next(k for k, line in enumerate(lines) if line.lstrip().startswith("Step"))
    stop = next(k for k, line in enumerate(lines) if line.startswith("Loop time"))
    return lines[start:stop]


@pytest.mark.lammps
def test_com_and_vcm_chunk_match_lammps(tmp_path):
    ref = lammps_runs({"c": DECK}, tmp_path / "ref")["c"]
    got = pylmp_run(DECK, tmp_path / "pylmp")
    assert ref.error is None and got.error is None, (ref.error, got.error)
    assert _thermo(got.lines) == _thermo(ref.lines)
    ours = (tmp_path / "pylmp" / "chunks.out").read_text()
    assert ours == (ref.workdir / "chunks.out").read_text()
    assert (got.lmp.system.atoms.image[:, 0] != 0).sum() > 10


ERRORS = ["com/chunk", "com/chunk cc 1", "com/chunk nope", "com/chunk tt", "vcm/chunk cc 1",
          "vcm/chunk tt"]


@pytest.mark.lammps
def test_com_vcm_chunk_errors(tmp_path):
    from error_decks import lammps_errors, pylmp_error
    head = ("units lj\natom_style sphere\nregion b block 0 10 0 10 0 10\ncreate_box 1 b\n"
            "create_atoms 1 single 1 1 1\ncompute cc all chunk/atom bin/1d x lower 0.5\n"
            "compute tt all temp\n")
    decks = [head + f"compute a all {line}\nrun 0\n" for line in ERRORS]
    theirs = lammps_errors(decks, tmp_path / "lammps")
    for k, deck in enumerate(decks):
        assert theirs[k] is not None, ERRORS[k]
        assert pylmp_error(deck, tmp_path / f"pylmp{k}") == theirs[k], ERRORS[k]
