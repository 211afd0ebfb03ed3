"""fix wall/reflect against LAMMPS: EDGE, constant (box units) and equal-style variable walls
bouncing grains that fly at them; the closed form of one reflection; the argument errors."""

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

STEPS = 200


@pytest.mark.lammps
def test_wall_reflect_matches_lammps(tmp_path, record_property):
    rng = np.random.default_rng(21)
    n = 10
    x = rng.uniform(2.0, 8.0, (n, 3))
    v = rng.uniform(-40.0, 40.0, (n, 3))
    v[8:] = rng.uniform(-0.5, 0.5, (2, 3))   # outside the wall group: they stay in the box
    scene = Scene(x, v, rng.uniform(-3, 3, (n, 3)), rng.uniform(0.8, 1.2, n),
                  rng.uniform(1.0, 3.0, n), dt=0.001)
    scene.groups["bouncing"] = [1, 2, 3, 4, 5, 6, 7, 8]
    commands = ["variable ywall equal 1.0+0.5*sin(0.05*step)",
                "fix 1 all nve/sphere", "fix 2 all gravity 9.8 vector 0 0 -1",
                "fix 3 bouncing wall/reflect xlo EDGE xhi 9.0 ylo v_ywall yhi EDGE zlo EDGE "
                "zhi EDGE units box"]
    ref, _ = lammps_frames(scene, commands, STEPS, tmp_path)
    ours = pylmp_frames(scene, ref, commands, STEPS,
                        {"ywall": lambda s: 1.0 + 0.5 * math.sin(0.05 * s.ntimestep)})
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)
    # the walls did act: some grain ends on the far side of where it would have flown
    last = ours[STEPS]["x"]
    assert (last[:8, 0] >= 0.0).all() and (last[:8, 0] <= 9.0).all()
    assert (last[:8, 2] >= 0.0).all()


def test_wall_reflect_mirrors_position_and_velocity():
    scene = Scene([[0.5, 5.0, 5.0], [9.5, 5.0, 5.0]], [[0, 0, 0], [0, 0, 0]],
                  [[0, 0, 0], [0, 0, 0]], 0.1, 1.0)
    run = in_process(scene, np.ones(2), np.full(2, 0.05))
    a = run.system.atoms
    a.x[0, 0], a.v[0, 0] = 0.25, -3.0
    a.x[1, 0], a.v[1, 0] = 9.75, 2.0
    run.command("fix 1 all wall/reflect xlo 0.5 xhi 9.5 units box")
    fix = run.system.find_fix("1")
    fix.init()
    fix.post_integrate()
    assert a.x[0, 0] == 0.75 and a.v[0, 0] == 3.0
    assert a.x[1, 0] == 9.25 and a.v[1, 0] == -2.0


@pytest.mark.lammps
@pytest.mark.parametrize("commands", [
    ["fix 1 all wall/reflect"], ["fix 1 all wall/reflect xlo"],
    ["fix 1 all wall/reflect xlo EDGE xlo 1"], ["fix 1 all wall/reflect xlo EDGE foo"],
    ["fix 1 all wall/reflect xlo EDGE units"], ["fix 1 all wall/reflect xlo EDGE units foo"],
    ["fix 1 all wall/reflect xlo x"], ["fix 1 all wall/reflect xlo v_q"],
    ["fix 1 all wall/reflect units box"],
], ids=lambda c: " | ".join(c))
def test_wall_reflect_errors(commands, tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)


@pytest.mark.lammps
def test_wall_reflect_refuses_a_periodic_dimension(tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0, boundary="f p f")
    commands = ["fix 1 all wall/reflect ylo EDGE"]
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)


@pytest.mark.lammps
def test_wall_reflect_refuses_an_atom_style_variable(tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    commands = ["fix 1 all wall/reflect xlo v_e"]
    expected = lammps_error(tmp_path, s, ["variable e atom x"] + commands)
    assert pylmp_error(s, commands, other_styles=("e",)) == expected
