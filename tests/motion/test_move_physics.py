"""Closed forms of fix move, pylmp alone: a wiggle follows X0 + A sin(omega t) with velocity
A omega cos(omega t); a rotation keeps each atom's distance to the axis and its height along
it, turns by omega t, and spins the spheres (not point particles) at omega about the axis; a
linear move is X0 + V t measured from the step the fix was defined on."""

import math

import numpy as np
from fix_harness import InProcess, Scene


def _lmp(x, diameter=1.0, dt=0.01):
    n = len(x)
    s = Scene(x, np.zeros((n, 3)), np.zeros((n, 3)), diameter, 1.0, lo=(-50, -50, -50),
              hi=(50, 50, 50), dt=dt)
    d = np.broadcast_to(np.asarray(diameter, float), (n,))
    return InProcess(s, np.ones(n), d / 2)


def test_wiggle_is_a_sine():
    x0 = np.array([[1.0, 2.0, 3.0], [-4.0, 0.5, 2.0]])
    lmp = _lmp(x0)
    lmp.command("fix 1 all move wiggle 0.7 NULL -0.3 1.7 units box")
    frames = lmp.run(200)
    omega = 2.0 * math.pi / 1.7
    for step in (1, 37, 113, 200):
        t = step * 0.01
        frame = frames[step]
        for k, amp in ((0, 0.7), (2, -0.3)):
            assert np.allclose(frame["x"][:, k], x0[:, k] + amp * math.sin(omega * t),
                               rtol=0, atol=1e-13)
            assert np.allclose(frame["v"][:, k], amp * omega * math.cos(omega * t), rtol=0,
                               atol=1e-13)
        # the NULL component has no force on it: it keeps its (zero) velocity
        assert np.array_equal(frame["x"][:, 1], x0[:, 1])


def test_rotation_keeps_distance_to_the_axis_and_spins_spheres():
    rng = np.random.default_rng(3)
    x0 = rng.uniform(-5, 5, (6, 3))
    point, axis = np.array([1.0, -2.0, 0.5]), np.array([0.3, 1.0, -0.4])
    unit = axis / np.linalg.norm(axis)
    diameter = np.array([1.0, 0.0, 1.2, 0.8, 0.0, 1.0])   # two point particles
    lmp = _lmp(x0, diameter)
    period = 3.3
    lmp.command("fix 1 all move rotate 1.0 -2.0 0.5 0.3 1.0 -0.4 3.3 units box")
    frames = lmp.run(150)

    def radial(x):
        d = x - point
        along = d @ unit
        return along, d - along[:, None] * unit

    along0, r0 = radial(x0)
    omega = 2.0 * math.pi / period
    for step in (1, 50, 150):
        frame = frames[step]
        along, r = radial(frame["x"])
        assert np.allclose(along, along0, atol=1e-12)
        assert np.allclose(np.linalg.norm(r, axis=1), np.linalg.norm(r0, axis=1), atol=1e-12)
        angle = omega * step * 0.01
        cos = np.einsum("ij,ij->i", r, r0) / np.einsum("ij,ij->i", r0, r0)
        assert np.allclose(cos, math.cos(angle), atol=1e-12)
        assert np.allclose(frame["v"], omega * np.cross(unit, r), atol=1e-12)
        spheres = diameter > 0
        assert np.allclose(frame["omega"][spheres], omega * unit, atol=1e-15)
        assert np.array_equal(frame["omega"][~spheres], np.zeros((2, 3)))


def test_linear_time_origin_is_the_fix_definition():
    x0 = np.array([[0.0, 0.0, 0.0]])
    lmp = _lmp(x0)
    lmp.command("fix 0 all nve")
    lmp.run(10)
    lmp.command("unfix 0")
    lmp.command("fix 1 all move linear 1.5 NULL -2.0 units box")
    frames = lmp.run(30)
    assert np.allclose(frames[40]["x"][0, [0, 2]], [1.5 * 0.3, -2.0 * 0.3], atol=1e-14)
