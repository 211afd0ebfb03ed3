"""compute rdf against LAMMPS 22 Jul 2025: two grain types settling in a periodic box, g(r)
and coord(r) per type-pair histogram with and without a cutoff, read by thermo (c_ID[i][j])
and averaged by fix ave/time mode vector into a file: thermo and the file identical; the
argument errors; and the closed form of the coordination number (the pair count)."""

import pytest
from setup_harness import lammps_runs, pylmp_run

DECK = """units lj
atom_style sphere
boundary p p fm
comm_modify vel yes cutoff 3.5
region box block 0 6 0 6 0 8
create_box 2 box
lattice sc 1.0
region fill block 0 6 0 6 0.5 5.5
create_atoms 1 region fill
set type 1 type/fraction 2 0.4 12345
set type 1 diameter 0.95
set type 2 diameter 0.8
set group all density 1.0
velocity all create 1.0 4928 loop geom
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 5.0 vector 0 0 -1
fix zl all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
timestep 0.001
group small type 2
compute r all rdf 12
compute rc all rdf 25 1 1 1 2 2 2 * * cutoff 2.5
compute rs small rdf 10 cutoff 2.0
fix av all ave/time 50 2 100 c_rc[*] file rdf.out mode vector
thermo_style custom step c_r[3][2] c_r[8][3] c_rc[10][2] c_rc[20][5] c_rc[25][9] c_rs[6][2]
thermo_modify format float %.17g
thermo 50
run 300
"""


def _thermo(lines):
    start = next(k for k, line in enumerate(lines) if line.lstrip().startswith("Step"))
    stop = next(k for k, line in enumerate(lines) if line.startswith("Loop time"))
    return lines[start:stop]


@pytest.mark.lammps
def test_rdf_matches_lammps(tmp_path):
    ref = lammps_runs({"rdf": DECK}, tmp_path / "ref")["rdf"]
    got = pylmp_run(DECK, tmp_path / "pylmp")
    assert ref.error is None and got.error is None, (ref.error, got.error)
    assert _thermo(got.lines) == _thermo(ref.lines)
    ours = (tmp_path / "pylmp" / "rdf.out").read_text()
    assert ours == (ref.workdir / "rdf.out").read_text()
    assert len(ours.splitlines()) > 50


def test_coordination_counts_pairs(tmp_path):
    """The last coord(r) of the all-all histogram is the mean number of neighbors within the
    cutoff: twice the pair count over the atom count."""
    deck = DECK.replace("run 300", "run 0")
    got = pylmp_run(deck, tmp_path)
    assert got.error is None, got.error
    system = got.lmp.system
    compute = system.computes["rc"]
    array = compute.compute_array()
    a = system.atoms
    import numpy as np
    x = a.x[:a.n]
    prd = system.box.prd
    d = x[:, None, :] - x[None, :, :]
    for k in (0, 1):   # periodic in x and y
        d[..., k] -= prd[k] * np.round(d[..., k] / prd[k])
    r = np.sqrt((d * d).sum(axis=2))
    pairs = int(((r < 2.5) & (r > 0)).sum())
    assert array[-1, 8] == pytest.approx(pairs / a.n, rel=1e-12)


ERRORS = ["compute a all rdf", "compute a all rdf 0", "compute a all rdf 10 1",
          "compute a all rdf 10 1 1 cutoff", "compute a all rdf 10 1 1 cutoff 2 foo",
          "compute a all rdf 10 2 1", "compute a all rdf x",
          "compute a all rdf 10 cutoff 9"]


@pytest.mark.lammps
def test_rdf_errors(tmp_path):
    from error_decks import lammps_errors, pylmp_error
    head = ("units lj\natom_style sphere\ncomm_modify vel yes\n"
            "region b block 0 10 0 10 0 10\ncreate_box 1 b\ncreate_atoms 1 single 1 1 1\n"
            "pair_style gran/hooke 1000 NULL 50 NULL 0.5 0\npair_coeff * *\n")
    decks = [head + line + "\nthermo_style custom step c_a[1][2]\nrun 0\n" for line in ERRORS]
    theirs = lammps_errors(decks, tmp_path / "lammps")
    for k, deck in enumerate(decks):
        assert theirs[k] is not None, ERRORS[k]
        assert pylmp_error(deck, tmp_path / f"pylmp{k}") == theirs[k], ERRORS[k]
