"""fix wall/gran against LAMMPS, in-process (the wall isolated from the rest of pylmp): each
model style on each wall style, with grains started overlapping the wall with tangential
velocity and spin (100 steps, every atom every step); sliding, sticking and the options; the
restitution of a hooke wall against the closed form. Wiggling and shearing copies of every
wall run as whole decks in test_full_decks.py."""

import math

import numpy as np
import pytest
from fix_harness import Scene, lammps_frames, pylmp_frames, worst_scaled_error

pytestmark = pytest.mark.lammps

STEPS = 100
MODELS = {"hooke": "2000.0 NULL 50.0 NULL", "hooke/history": "2000.0 NULL 50.0 NULL",
          "hertz/history": "200000.0 NULL 50.0 NULL"}
# wall style -> (its arguments, the axis normal to the wall; 3 for the cylinder)
WALLS = {"xplane": ("xplane 0.0 10.0", 0), "yplane": ("yplane 0.0 10.0", 1),
         "zplane": ("zplane 0.0 NULL", 2), "zcylinder": ("zcylinder 4.0", 3)}
# motion -> a wall option valid for every wall style above
MOTIONS = {"still": "", "shear": "shear y 0.7"}


def overlapping_scene(axis: int, seed: int, n: int = 6) -> Scene:
    """Grains overlapping the wall(s) by 1-5% of a diameter, sliding and spinning."""
    rng = np.random.default_rng(seed)
    diameter = rng.uniform(0.8, 1.2, n)
    overlap = rng.uniform(0.01, 0.05, n)
    v = rng.uniform(-1.5, 1.5, (n, 3))
    omega = rng.uniform(-4.0, 4.0, (n, 3))
    density = rng.uniform(1.0, 3.0, n)
    if axis == 3:
        angle = rng.uniform(0.0, 2.0 * math.pi, n)
        r = 4.0 - diameter / 2 + overlap
        x = np.stack([r * np.cos(angle), r * np.sin(angle), rng.uniform(-3, 3, n)], axis=1)
        return Scene(x, v, omega, diameter, density, lo=(-5, -5, -5), hi=(5, 5, 5), dt=0.001)
    x = rng.uniform(2.0, 8.0, (n, 3))
    low = np.arange(n) < n // 2
    x[low, axis] = diameter[low] / 2 - overlap[low]
    # on the zplane wall the upper side is open (NULL): those grains start in free flight
    x[~low, axis] = 10.0 - diameter[~low] / 2 + overlap[~low]
    return Scene(x, v, omega, diameter, density, dt=0.001)


@pytest.mark.parametrize("motion", sorted(MOTIONS))
@pytest.mark.parametrize("wall", sorted(WALLS))
@pytest.mark.parametrize("model", sorted(MODELS))
def test_wall_matches_lammps(model, wall, motion, tmp_path, record_property):
    wall_args, axis = WALLS[wall]
    if motion == "shear" and axis == 1:
        motion_args = "shear x 0.7"       # shear must be in the wall's plane
    else:
        motion_args = MOTIONS[motion]
    scene = overlapping_scene(axis, seed=len(model) * 31 + axis * 7 + len(motion))
    toward = ["1 0 0", "0 1 0", "0 0 1", "1 1 0"][axis]
    commands = ["fix 1 all nve/sphere",
                # pushes grains into the low walls and keeps the contacts going
                f"fix 2 all gravity 5.0 vector {' '.join('-' + c for c in toward.split())}",
                f"fix 3 all wall/gran {model} {MODELS[model]} 0.3 1 {wall_args} {motion_args}"]
    ref, _ = lammps_frames(scene, commands, STEPS, tmp_path)
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)


@pytest.mark.parametrize("model", ["hooke/history", "hertz/history"])
@pytest.mark.parametrize("extra", ["0.05 1", "1000.0 1", "0.3 0", "0.3 1 limit_damping"])
def test_sliding_sticking_and_options(model, extra, tmp_path, record_property):
    """Always sliding (the Coulomb rescale of the history), never sliding, no tangential
    damping, and limit_damping."""
    scene = overlapping_scene(2, seed=11)
    commands = ["fix 1 all nve/sphere", "fix 2 all gravity 5.0 vector 0 0 -1",
                f"fix 3 all wall/gran {model} {MODELS[model]} {extra} zplane 0.0 NULL"]
    ref, _ = lammps_frames(scene, commands, STEPS, tmp_path)
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)


def test_rotating_cylinder(tmp_path, record_property):
    """shear x on a zcylinder spins the wall about z; LAMMPS adds each contact's tangential
    wall velocity to the wall velocity cumulatively over the atoms, which pylmp keeps."""
    scene = overlapping_scene(3, seed=5)
    commands = ["fix 1 all nve/sphere",
                "fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zcylinder 4.0 "
                "shear x 0.5"]
    ref, _ = lammps_frames(scene, commands, STEPS, tmp_path)
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, (worst, step, where)


def rebound(dt: float, kn: float, gamma_n: float, tmp_path) -> tuple[float, float]:
    """(measured, closed-form) restitution of one grain hitting a hooke zplane wall."""
    v_in = 1.0
    scene = Scene([[5.0, 5.0, 0.5 + 1e-9]], [[0.0, 0.0, -v_in]], [[0.0, 0.0, 0.0]], 1.0, 1.0,
                  dt=dt)
    commands = ["fix 1 all nve/sphere",
                f"fix 2 all wall/gran hooke {kn} NULL {gamma_n} NULL 0.5 1 zplane 0.0 NULL"]
    ref, _ = lammps_frames(scene, commands, 0, tmp_path)
    mass = ref[0].data[0, ref[0].columns.index("mass")]
    omega0 = math.sqrt(kn / mass - gamma_n * gamma_n / 4)
    contact_time = math.pi / omega0
    ours = pylmp_frames(scene, ref, commands, int(1.5 * contact_time / dt))
    v_out = ours[max(ours)]["v"][0, 2]
    return v_out / v_in, math.exp(-gamma_n * contact_time / 2)


def test_hooke_wall_restitution_is_the_closed_form(tmp_path, record_property):
    """e = exp(-gamma_n t_c / 2), t_c = pi / sqrt(kn/m - gamma_n^2/4), wall mass = grain mass,
    within the step's error: the dashpot acts on the half-step velocity and the contact starts
    and ends within a step, both errors of order gamma_n dt."""
    for dt in (4e-5, 1e-5):
        measured, expected = rebound(dt, 2000.0, 50.0, tmp_path / str(dt))
        record_property(f"e_error_dt{dt}", abs(measured - expected))
        assert abs(measured - expected) <= 50.0 * dt, (dt, measured, expected)
