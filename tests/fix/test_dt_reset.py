"""fix dt/reset against LAMMPS: a Hertzian pack falling on a wall with the step size chosen
every N steps (lattice and box units, Tmin/Tmax bounds or NULL, emax, a group), thermo time,
dt and the fix's scalar at full precision across runs, timestep and reset_timestep time; its
ERROR texts; the closed forms of free flight (dt = Xmax/|v|, each step moves Xmax) and of the
bounds."""

import numpy as np
import pytest
from error_decks import errors_as_lammps
from granular_pack import falling_pack

from pylmp.compare.testing import assert_agrees

SCENE = falling_pack("hertz/history", size=6.0, spacing=1.5, small=0.8)
THERMO = """thermo_style custom step time dt ke f_4
thermo_modify format float %.17g norm no
thermo 10
"""

pytestmark = pytest.mark.lammps


@pytest.mark.parametrize("fix", [
    "fix 4 all dt/reset 5 1e-4 0.01 0.02",
    "fix 4 small dt/reset 3 NULL NULL 0.01 units box emax 0.05",
], ids=["lattice-bounds", "box-emax-group"])
def test_dt_reset_matches_lammps(fix, tmp_path):
    deck = (SCENE + fix + "\n" + THERMO + "run 120\n"
            + "timestep 0.001\nrun 40\n"
            + "unfix 4\nreset_timestep 1000 time 2.5\n" + fix + "\nrun 40\n")
    assert_agrees(deck, tmp_path, rtol=0.0)


ERRORS = [
    "fix 4 all dt/reset", "fix 4 all dt/reset 10 1e-5 0.01", "fix 4 all dt/reset 0 1e-5 0.01 0.1",
    "fix 4 all dt/reset 1.5 NULL NULL 0.1", "fix 4 all dt/reset 10 -1 0.01 0.1",
    "fix 4 all dt/reset 10 NULL -1 0.1", "fix 4 all dt/reset 10 1 0.5 0.1",
    "fix 4 all dt/reset 10 NULL x 0.1", "fix 4 all dt/reset 10 NULL NULL 0",
    "fix 4 all dt/reset 10 NULL NULL 0.1 units", "fix 4 all dt/reset 10 NULL NULL 0.1 units foo",
    "fix 4 all dt/reset 10 NULL NULL 0.1 emax", "fix 4 all dt/reset 10 NULL NULL 0.1 emax 0",
    "fix 4 all dt/reset 10 NULL NULL 0.1 bogus 1",
    "fix 4 all dt/reset 10 NULL NULL 0.1 emax 1 units",
    "fix 4 all dt/reset 10 NULL NULL 0.1\ndump 1 all atom 10 d.txt\nreset_timestep 5",
    "fix 4 all dt/reset 10 NULL NULL 0.1\nreset_timestep 5",
    "fix 4 all dt/reset 10 NULL NULL 0.1\ndump 1 all atom 10 d.txt\nrun 0\nreset_timestep 5",
]


lammps_messages, test_dt_reset_errors_as_lammps = errors_as_lammps(SCENE, ERRORS, "\nrun 0\n")


FREE = """atom_style sphere
region box block 0 20 0 20 0 20 units box
create_box 1 box
create_atoms 1 single 1 1 1 units box
velocity all set 3.0 4.0 0.0 units box
fix 1 all nve/sphere
"""


def test_free_flight_moves_xmax_each_step(inprocess):
    """No force: dt = Xmax/|v| = 0.1/5, and each step moves the grain by Xmax."""
    run = inprocess(FREE + "fix 4 all dt/reset 1 NULL NULL 0.1 units box\nrun 10\n")
    assert run.error is None, run.error
    system = run.system
    assert system.dt == 0.1 / 5.0
    assert system.time == pytest.approx(10 * 0.02, rel=1e-14)
    assert np.allclose(run.atoms.x[0], [1.0 + 10 * 0.06, 1.0 + 10 * 0.08, 1.0], rtol=1e-14)
    assert system.find_fix("4").compute_scalar() == 0.0


def test_bounds_and_accelerated_steps(inprocess):
    """Tmax caps the free-flight dt; under a constant force the estimate keeps every step's
    displacement within Xmax, and dt changes on every step as the grain speeds up."""
    capped = inprocess(FREE + "fix 4 all dt/reset 1 NULL 0.01 0.1 units box\nrun 5\n")
    assert capped.system.dt == 0.01
    run = inprocess(FREE + "fix 2 all gravity 50.0 vector 0 0 -1\n"
                    "fix 4 all dt/reset 1 NULL NULL 0.05 units box\n")
    system, fix = run.system, run.system.find_fix("4")
    steps = []
    for _ in range(20):
        before = run.atoms.x[0].copy()
        run.lmp.command("run 1")
        steps.append(np.linalg.norm(run.atoms.x[0] - before))
    assert max(steps) <= 0.05 * (1 + 1e-12)
    assert min(steps) > 0.04
    assert fix.compute_scalar() == system.ntimestep
