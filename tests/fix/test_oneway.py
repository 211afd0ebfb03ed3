"""fix oneway against LAMMPS: each direction word's sign, a frequency, a moving grain bed in a
region; its argument errors; the closed form (after one call every selected component points
the chosen way, the others are untouched)."""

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

STEPS = 80


def _scene(seed: int, n: int = 10) -> Scene:
    rng = np.random.default_rng(seed)
    diameter = rng.uniform(0.8, 1.2, n)
    x = rng.uniform(2.0, 8.0, (n, 3))
    x[:, 2] = diameter / 2 - rng.uniform(0.01, 0.05, n)
    return Scene(x, rng.uniform(-4, 4, (n, 3)), rng.uniform(-3, 3, (n, 3)), diameter,
                 rng.uniform(1.0, 3.0, n), dt=0.001)


@pytest.mark.lammps
@pytest.mark.parametrize("oneway", ["fix 4 all oneway 1 mid x", "fix 4 some oneway 3 mid -Y",
                                    "fix 4 all oneway 2 mid -z"])
def test_oneway_matches_lammps(oneway, tmp_path):
    scene = _scene(31)
    scene.groups["some"] = [1, 2, 3, 4, 5, 6]
    commands = ["region mid block 3.5 6.5 INF INF INF INF units box",
                "fix 1 all nve/sphere", "fix 2 all gravity 9.8 vector 0 0 -1",
                "fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 NULL",
                oneway]
    ref, _ = lammps_frames(scene, commands, STEPS, tmp_path)
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    assert worst == 0.0, (worst, step, where)


def test_oneway_turns_the_selected_components():
    scene = _scene(32, n=8)
    run = in_process(scene, np.ones(8), scene.diameter / 2)
    system = run.system
    run.command("region left block 0 5 INF INF INF INF units box")
    run.command("fix 1 all oneway 1 left -x")
    a = system.atoms
    before = a.v[:8].copy()
    system.find_fix("1").end_of_step()
    inside = a.x[:8, 0] <= 5.0
    assert np.all(a.v[:8, 0][inside] <= 0.0)
    assert np.array_equal(np.abs(a.v[:8, 0]), np.abs(before[:, 0]))
    assert np.array_equal(a.v[:8, 0][~inside], before[~inside, 0])
    assert np.array_equal(a.v[:8, 1:], before[:, 1:])


@pytest.mark.lammps
@pytest.mark.parametrize("commands", [
    ["fix 1 all oneway"], ["fix 1 all oneway 1 r"], ["fix 1 all oneway 0 r x"],
    ["fix 1 all oneway x r x"], ["fix 1 all oneway 1.5 r x"], ["fix 1 all oneway 1 r x"],
    ["region r block 0 5 0 5 0 5", "fix 1 all oneway 1 r x", "region r delete"],
], ids=lambda c: " | ".join(c))
def test_oneway_errors(commands, tmp_path):
    s = Scene([[5.0, 5.0, 5.0]], [[0, 0, 0]], [[0, 0, 0]], 1.0, 1.0)
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)
