"""fix nve/sphere, nve and gravity against LAMMPS (per atom, every step of 100) and against the
closed form of free fall."""

import math

import numpy as np
import pytest
from fix_harness import Scene, lammps_frames, pylmp_frames, worst_scaled_error

pytestmark = pytest.mark.lammps

STEPS = 100
rng = np.random.default_rng(7)


def flight_scene(n=5, dimension=3):
    x = rng.uniform(3.0, 7.0, (n, 3))
    v = rng.uniform(-1.0, 1.0, (n, 3))
    omega = rng.uniform(-3.0, 3.0, (n, 3))
    if dimension == 2:
        x[:, 2] = v[:, 2] = 0.0
        omega[:, :2] = 0.0
        return Scene(x, v, omega, rng.uniform(0.5, 1.0, n), rng.uniform(1.0, 3.0, n),
                     lo=(0, 0, -0.5), hi=(10, 10, 0.5), dimension=2, boundary="f f p", dt=0.002)
    return Scene(x, v, omega, rng.uniform(0.5, 1.0, n), rng.uniform(1.0, 3.0, n), dt=0.002)


# (gravity arguments, LAMMPS variable commands, their pylmp side)
GRAVITY = {
    "spherical": ("9.81 spherical 30.0 -160.0", [], {}),
    "vector": ("2.5 vector 1.0 -2.0 -3.0", [], {}),
    "chute": ("1.0 chute 26.0", [], {}),
    "variable magnitude": (
        "v_g spherical 0.0 -180.0", ["variable g equal 9.8*(1.0+0.5*sin(step*0.1))"],
        {"g": lambda s: 9.8 * (1.0 + 0.5 * math.sin(s.ntimestep * 0.1))}),
    "variable angles": (
        "3.0 spherical v_phi v_theta",
        ["variable phi equal 2.0*step", "variable theta equal 120.0+0.5*step"],
        {"phi": lambda s: 2.0 * s.ntimestep, "theta": lambda s: 120.0 + 0.5 * s.ntimestep}),
    "variable vector": (
        "2.0 vector v_gx 0.5 v_gz",
        ["variable gx equal 0.01*step", "variable gz equal -1.0-0.02*step"],
        {"gx": lambda s: 0.01 * s.ntimestep, "gz": lambda s: -1.0 - 0.02 * s.ntimestep}),
    "variable chute": (
        "1.5 chute v_angle", ["variable angle equal 10.0+0.2*step"],
        {"angle": lambda s: 10.0 + 0.2 * s.ntimestep}),
}


@pytest.mark.parametrize("case", sorted(GRAVITY))
def test_nve_sphere_with_gravity_matches_lammps(case, tmp_path, record_property):
    args, variable_commands, functions = GRAVITY[case]
    scene = flight_scene()
    commands = variable_commands + ["fix 1 all nve/sphere", f"fix 2 all gravity {args}"]
    ref, run = lammps_frames(scene, commands, STEPS, tmp_path, thermo=("f_2",))
    ours = pylmp_frames(scene, ref, commands, STEPS, functions)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-12, (worst, step, where)
    # the field's potential energy, as LAMMPS prints it at full precision
    rows = run.thermo()
    assert len(rows) == STEPS + 1
    for row in rows:
        step = int(row["Step"])
        assert math.isclose(float(row["f_2"]), ours[step]["f_2"], rel_tol=1e-14, abs_tol=1e-14)


@pytest.mark.parametrize("args", ["1.0 spherical 0.0 -90.0", "2.0 vector 1.0 -1.0 5.0",
                                  "1.0 chute 30.0"])
def test_gravity_in_2d_stays_in_plane(args, tmp_path, record_property):
    scene = flight_scene(dimension=2)
    commands = ["fix 1 all nve/sphere disc", f"fix 2 all gravity {args}", "fix 3 all enforce2d"]
    ref, _ = lammps_frames(scene, commands, STEPS, tmp_path)
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-12, (worst, step, where)
    assert np.all(ours[STEPS]["f"][:, 2] == 0.0)


def test_plain_nve_and_a_group(tmp_path, record_property):
    scene = flight_scene(n=6)
    scene.groups["half"] = [1, 3, 5]
    commands = ["fix 1 half nve", "fix 2 all gravity 4.0 vector 0.0 0.0 -1.0",
                "fix 3 all nve/sphere"]
    # atoms of "half" are integrated twice (nve then nve/sphere), as LAMMPS would do
    ref, _ = lammps_frames(scene, commands, STEPS, tmp_path)
    ours = pylmp_frames(scene, ref, commands, STEPS)
    worst, step, where = worst_scaled_error(ref, ours)
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-12, (worst, step, where)


def test_gravity_disable_applies_no_force(tmp_path):
    scene = flight_scene(n=3)
    commands = ["fix 1 all nve/sphere", "fix 2 all gravity 9.8 vector 0 0 -1 disable"]
    ref, _ = lammps_frames(scene, commands, 10, tmp_path)
    ours = pylmp_frames(scene, ref, commands, 10)
    assert worst_scaled_error(ref, ours)[0] == 0.0
    assert np.all(ours[10]["f"] == 0.0)


def test_free_fall_is_the_closed_form(tmp_path, record_property):
    """Velocity Verlet integrates a constant force exactly: x = x0 + v0 t + g t^2 / 2."""
    scene = flight_scene(n=4)
    g = 9.81
    commands = ["fix 1 all nve/sphere", f"fix 2 all gravity {g} vector 0 0 -1"]
    ref, _ = lammps_frames(scene, commands, 0, tmp_path)
    ours = pylmp_frames(scene, ref, commands, STEPS)
    t = STEPS * scene.dt
    accel = np.array([0.0, 0.0, -g])
    expected_x = scene.x + scene.v * t + 0.5 * accel * t * t
    expected_v = scene.v + accel * t
    record_property("worst_error", float(np.abs(ours[STEPS]["x"] - expected_x).max()))
    assert np.allclose(ours[STEPS]["x"], expected_x, rtol=1e-13, atol=1e-13)
    assert np.allclose(ours[STEPS]["v"], expected_v, rtol=1e-13, atol=1e-13)
    assert np.array_equal(ours[STEPS]["omega"], scene.omega)   # no torque, spin is constant
