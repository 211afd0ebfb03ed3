"""fix temp/rescale, temp/berendsen and nve/noforce against LAMMPS on a falling granular pack:
constant and ramped targets, a variable target, windows and fractions, a group, fix_modify
temp with a biased temperature; thermo temp, ecouple and the fixes' energies at full
precision; their ERROR texts; closed forms (a Berendsen step's lambda, free flight)."""

import math

import numpy as np
import pytest
from error_decks import errors_as_lammps
from granular_pack import falling_pack

from pylmp.compare.testing import assert_agrees

SCENE = falling_pack()
THERMO = """thermo_style custom step temp ke ecouple f_t1 f_t2
thermo_modify format float %.17g norm no
thermo 5
"""
RESCALE = SCENE + """variable ramp equal 0.3+0.001*step
fix t1 all temp/rescale 5 0.2 0.05 0.01 0.5
fix t2 small temp/rescale 3 v_ramp 1.0 0.02 1.0
""" + THERMO.replace("thermo 5", "thermo 15") + "run 45\nrun 30\n"
BERENDSEN = SCENE + """compute vz all temp/partial 0 0 1
fix t1 all temp/berendsen 0.4 0.1 0.05
fix t2 small temp/berendsen 0.2 0.2 0.5
fix_modify t2 temp vz
""" + THERMO + "run 40\nrun 20\n"
NOFORCE = SCENE.replace("fix 1 all nve/sphere", "fix 1 all nve/noforce") + """
thermo_style custom step ke pe
thermo_modify format float %.17g norm no
thermo 10
dump 1 all custom 20 noforce.dump id x y z vx vy vz
dump_modify 1 format float %.17g sort id
run 40
"""

pytestmark = pytest.mark.lammps


@pytest.mark.parametrize("deck", [RESCALE, BERENDSEN, NOFORCE],
                         ids=["rescale", "berendsen", "noforce"])
def test_thermostats_match_lammps(deck, tmp_path):
    assert_agrees(deck, tmp_path, rtol=0.0)


ERRORS = [
    "fix 4 all temp/rescale", "fix 4 all temp/rescale 0 1 1 0.1 1",
    "fix 4 all temp/rescale 10 1 1 0.1", "fix 4 all temp/rescale 10 v_nope 1 0.1 1",
    "fix 4 all temp/rescale 10 v_a 1 0.1 1", "fix 4 all temp/rescale 10 x 1 0.1 1",
    "fix 4 all temp/berendsen", "fix 4 all temp/berendsen 1 1", "fix 4 all temp/berendsen 1 1 0",
    "fix 4 all temp/berendsen v_nope 1 1", "fix 4 all temp/berendsen v_a 1 1",
    "fix 4 all temp/berendsen 1 1 1 extra", "fix 4 all nve/noforce extra",
    "fix 4 all temp/rescale 1 1 1 0.1 1\nfix_modify 4 temp",
    "fix 4 all temp/rescale 1 1 1 0.1 1\nfix_modify 4 temp nope",
    "fix 4 all temp/rescale 3 1 1 0.1 1\nthermo_style custom step f_4\nthermo 5",
    "fix 4 all temp/berendsen 1 1 1\nfix_modify 4 temp", "fix 4 all temp/berendsen 1 1 1\n"
    "fix_modify 4 temp nope", "fix 4 all temp/berendsen 1 1 1\ncompute k all ke\n"
    "fix_modify 4 temp k",
]
lammps_messages, test_thermostat_errors_as_lammps = errors_as_lammps(
    SCENE + "variable a atom x\n", ERRORS, "\nrun 0\n")


def test_berendsen_step_and_free_flight(inprocess):
    """One Berendsen step scales every velocity by sqrt(1 + dt/Tdamp (T0/T - 1)); nve/noforce
    moves each grain by dt v and leaves v alone."""
    run = inprocess(SCENE.replace("fix 1 all nve/sphere", "fix 1 all nve/noforce")
                    + "unfix 2\nunfix 3\npair_style none\nfix t all temp/berendsen 2.0 2.0 0.1\n")
    atoms, system = run.atoms, run.system
    n = atoms.n
    x0, v0 = atoms.x[:n].copy(), atoms.v[:n].copy()
    temperature = system.computes["t_temp"]
    run.lmp.command("run 0")
    t0 = temperature.compute_scalar()
    lamda = math.sqrt(1.0 + system.dt / 0.1 * (2.0 / t0 - 1.0))
    run.lmp.command("run 1")
    assert np.allclose(atoms.x[:n], x0 + system.dt * v0, rtol=1e-14, atol=0)
    assert np.allclose(atoms.v[:n], v0 * lamda, rtol=1e-14, atol=0)
