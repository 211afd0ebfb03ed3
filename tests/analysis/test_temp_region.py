"""compute temp/region against LAMMPS 22 Jul 2025 on a drifting, settling pile whose atoms cross
the region: its scalar and tensor in thermo identical at %.17g, also as thermo's temperature
with compute_modify extra/dof; as the bias of fix langevin (fix_modify temp) the per-atom dump
identical; the closed form; the argument errors."""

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
velocity all set 2.0 -1.0 NULL sum yes
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 5.0 vector 0 0 -1
fix zl all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
timestep 0.001
region low block INF INF INF INF INF 2.2
region side sphere 2.5 2.5 2.0 1.7 side out
group upper region fill
compute tr all temp/region low
compute ts upper temp/region side
compute_modify ts extra/dof {extra}
{thermostat}
thermo_style custom step temp c_tr c_tr[*] c_ts c_ts[*]
thermo_modify format float %.17g temp {thermo_temp}
thermo 50
dump d all custom 100 atoms.dump id x y z vx vy vz
dump_modify d sort id format float %.17g
run 200
"""

LANGEVIN = "fix th all langevin 0.5 0.5 0.2 38211 zero yes\nfix_modify th temp tr"


def _thermo(lines):
    start = next(k for k, line in enumerate(lines) if line.lstrip().startswith("Step"))
    stop = next(k for k, line in enumerate(lines) if line.startswith("Loop time"))
    return lines[start:stop]


@pytest.mark.lammps
@pytest.mark.parametrize("thermostat, thermo_temp, extra", [
    (LANGEVIN, "ts", 3), ("", "tr", 0)], ids=["langevin-bias", "thermo-temp"])
def test_temp_region_matches_lammps(thermostat, thermo_temp, extra, tmp_path):
    deck = DECK.format(thermostat=thermostat, thermo_temp=thermo_temp, extra=extra)
    ref = lammps_runs({"t": deck}, tmp_path / "ref")["t"]
    got = pylmp_run(deck, tmp_path / "pylmp")
    assert ref.error is None and got.error is None, (ref.error, got.error)
    assert _thermo(got.lines) == _thermo(ref.lines)
    ours = (tmp_path / "pylmp" / "atoms.dump").read_text()
    assert ours == (ref.workdir / "atoms.dump").read_text()


CLOSED_FORM = """units lj
atom_style sphere
region b block 0 10 0 10 0 10
create_box 1 b
create_atoms 1 single 1 1 1
create_atoms 1 single 2 2 2
create_atoms 1 single 8 8 8
set atom 1 mass 2.0
set atom 2 mass 3.0
velocity all set 1.0 -2.0 0.5
set atom 3 vx 7.0
region r block 0 5 0 5 0 5
compute t all temp/region r
"""


def test_temp_region_closed_form(tmp_path):
    from shared_harness import run_deck
    run = run_deck(CLOSED_FORM, tmp_path)
    assert run.error is None, run.error
    compute = run.system.computes["t"]
    compute.init()
    compute.setup()
    # two atoms inside: 3 dof each less 3 extra; sum m v^2 = (2 + 3) * (1 + 4 + 0.25)
    assert compute.compute_scalar() == 5 * 5.25 / 3.0
    assert compute.dof == 3.0
    tensor = compute.compute_vector()
    assert np.allclose(tensor, 5 * np.array([1.0, 4.0, 0.25, -2.0, 0.5, -1.0]), rtol=1e-15)
    v = run.atoms.v.copy()
    compute.remove_bias_all()
    assert np.array_equal(run.atoms.v[2], [0.0, 0.0, 0.0])
    assert np.array_equal(run.atoms.v[:2], v[:2])
    compute.restore_bias_all()
    assert np.array_equal(run.atoms.v, v)
    assert [compute.dof_remove(i) for i in range(3)] == [0, 0, 1]


ERRORS = ["compute a all temp/region", "compute a all temp/region r",
          "compute a all temp/region q x",
          "region q block 0 5 0 5 0 5\ncompute a all temp/region q\nregion q delete"]


@pytest.mark.lammps
def test_temp_region_errors(tmp_path):
    from error_decks import lammps_errors, pylmp_error
    head = ("units lj\natom_style sphere\nregion b block 0 10 0 10 0 10\ncreate_box 1 b\n"
            "create_atoms 1 single 1 1 1\n")
    decks = [head + line + "\nthermo_style custom step c_a\nrun 0\n" for line in ERRORS]
    theirs = lammps_errors(decks, tmp_path / "lammps")
    for k, deck in enumerate(decks):
        assert theirs[k] is not None, deck
        assert pylmp_error(deck, tmp_path / f"pylmp{k}") == theirs[k], deck
