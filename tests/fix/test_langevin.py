"""fix langevin against LAMMPS, per atom (the same random stream): a ramped target with
per-type scale, omega yes and zero yes, an equal-style target, and the tally of the energy
taken out (thermo f_ID and ecouple); the argument errors; and the closed form: with no
random force (T = 0) the drag alone decays a free grain's speed as v' = -v/damp."""

import math

import numpy as np
import pytest
from fix_harness import (
    Scene,
    in_process,
    lammps_error,
    lammps_frames,
    pylmp_error,
    pylmp_frames,
    worst_scaled_error,
)

STEPS = 100


def _scene(seed):
    rng = np.random.default_rng(seed)
    n = 10
    scene = Scene(rng.uniform(2.0, 8.0, (n, 3)), rng.uniform(-1, 1, (n, 3)),
                  rng.uniform(-3, 3, (n, 3)), rng.uniform(0.8, 1.2, n),
                  rng.uniform(1.0, 3.0, n), dt=0.001)
    scene.groups["warm"] = [1, 2, 3, 4, 6, 7, 9]
    return scene


@pytest.mark.lammps
@pytest.mark.parametrize("langevin", [
    "1.0 2.0 0.5 48279 tally yes",
    "1.5 1.5 0.2 771 omega yes zero yes tally yes",
    "v_t 1.0 0.3 9113",
])
def test_langevin_matches_lammps(langevin, tmp_path, record_property):
    scene = _scene(51)
    commands = ["variable t equal 0.5+0.4*sin(0.1*step)",
                "fix 1 all nve/sphere",
                "fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 NULL",
                f"fix 4 warm langevin {langevin}"]
    ref, run = lammps_frames(scene, commands, STEPS, tmp_path, thermo=("f_4", "ecouple"))
    ours = pylmp_frames(scene, ref, commands, STEPS,
                        {"t": lambda s: 0.5 + 0.4 * math.sin(0.1 * s.ntimestep)})
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)
    rows = run.thermo()
    for row in rows:
        step = int(row["Step"])
        assert math.isclose(float(row["f_4"]), ours[step]["f_4"], rel_tol=1e-10,
                            abs_tol=1e-13), step
    if "tally yes" in langevin:
        assert float(rows[-1]["f_4"]) != 0.0


def test_langevin_drag_alone_decays_the_speed():
    scene = Scene([[5.0, 5.0, 5.0]], [[2.0, 0.0, -1.0]], [[0, 0, 0]], 1.0, 1.0)
    run = in_process(scene, np.full(1, 2.0), np.full(1, 0.5))
    run.command("fix 1 all langevin 0.0 0.0 0.25 1234")
    fix = run.system.find_fix("1")
    fix.init()
    a = run.system.atoms
    a.f[:1] = 0.0
    fix.tstyle = "equal"   # a zero target without a run's ramp
    fix.lmp.variables.functions["zero"] = lambda system: 0.0
    fix.tvar = "zero"
    fix.post_force()
    assert np.allclose(a.f[0], -2.0 * np.array([2.0, 0.0, -1.0]) / 0.25, rtol=1e-15)


@pytest.mark.lammps
@pytest.mark.parametrize("commands", [
    ["fix 1 all langevin 1 1 1"], ["fix 1 all langevin 1 1 0 5"],
    ["fix 1 all langevin 1 1 1 0"], ["fix 1 all langevin 1 1 1 5 foo"],
    ["fix 1 all langevin 1 1 1 5 omega"], ["fix 1 all langevin 1 1 1 5 omega x"],
    ["fix 1 all langevin 1 1 1 5 gjf yes"], ["fix 1 all langevin 1 1 1 5 angmom 3"],
    ["fix 1 all langevin 1 1 1 5 scale 3 1"], ["fix 1 all langevin 1 1 1 5 scale 1"],
    ["fix 1 all langevin 1 1 1 5 tally"], ["fix 1 all langevin 1 1 1 5 zero maybe"],
    ["fix 1 all langevin v_q 1 1 5"], ["fix 1 all langevin x 1 1 5"],
    ["fix 1 all langevin 1 1 1 5", "fix_modify 1 energy yes"],
], ids=lambda c: " | ".join(c))
def test_langevin_errors(commands, tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)
