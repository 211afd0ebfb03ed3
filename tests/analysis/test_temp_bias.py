"""compute temp/com and temp/partial against LAMMPS 22 Jul 2025 on a drifting, settling pile:
their scalars and tensors in thermo identical at %.17g, also as thermo's temperature; as the
bias of fix langevin (fix_modify temp) the per-atom dump identical; the argument errors."""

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
velocity all set 2.0 -1.0 NULL sum yes
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 5.0 vector 0 0 -1
fix zl all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
timestep 0.001
group low region fill
compute tc all temp/com
compute tcl low temp/com
compute tp all temp/partial 1 0 1
compute tpy low temp/partial 0 1 0
fix th all langevin 0.5 0.5 0.2 38211 zero yes
fix_modify th temp {bias}
thermo_style custom step temp c_tc c_tc[*] c_tcl c_tp c_tp[*] c_tpy c_tpy[2]
thermo_modify format float %.17g temp {thermo_temp}
thermo 50
dump d all custom 100 atoms.dump id x y z vx vy vz
dump_modify d sort id format float %.17g
run 200
"""


def _thermo(lines):
    start = next(k for k, line in enumerate(lines) if line.lstrip().startswith("Step"))
    stop = next(k for k, line in enumerate(lines) if line.startswith("Loop time"))
    return lines[start:stop]


@pytest.mark.lammps
@pytest.mark.parametrize("bias, thermo_temp", [("tc", "tp"), ("tp", "tc")])
def test_biased_temperatures_match_lammps(bias, thermo_temp, tmp_path):
    deck = DECK.format(bias=bias, thermo_temp=thermo_temp)
    ref = lammps_runs({"t": deck}, tmp_path / "ref")["t"]
    got = pylmp_run(deck, tmp_path / "pylmp")
    assert ref.error is None and got.error is None, (ref.error, got.error)
    assert _thermo(got.lines) == _thermo(ref.lines)
    ours = (tmp_path / "pylmp" / "atoms.dump").read_text()
    assert ours == (ref.workdir / "atoms.dump").read_text()


ERRORS = ["compute a all temp/com 1", "compute a all temp/partial 1 1",
          "compute a all temp/partial 1 0 x", "compute a all temp/partial 1 0 2"]


@pytest.mark.lammps
def test_temp_bias_errors(tmp_path):
    from error_decks import lammps_errors, pylmp_error
    head = ("units lj\natom_style sphere\nregion b block 0 10 0 10 0 10\ncreate_box 1 b\n"
            "create_atoms 1 single 1 1 1\n")
    decks = [head + line + "\nthermo_style custom step c_a\nrun 0\n" for line in ERRORS]
    decks.append("units lj\ndimension 2\natom_style sphere\nregion b block 0 10 0 10 -0.5 0.5"
                 "\ncreate_box 1 b\ncompute a all temp/partial 1 0 1\nrun 0\n")
    theirs = lammps_errors(decks, tmp_path / "lammps")
    for k, deck in enumerate(decks):
        assert theirs[k] is not None, deck
        assert pylmp_error(deck, tmp_path / f"pylmp{k}") == theirs[k], deck
