"""Closed-form checks of the contact laws with pylmp alone: a head-on collision of two grains.

Hookean normal force kn*delta - meff*gamma_n*v_n is a damped oscillator in the overlap:
contact time t_c = pi / sqrt(kn/meff - gamma_n^2/4) and restitution e = exp(-gamma_n t_c / 2)
(LAMMPS's gamma_n multiplies meff); a frozen partner makes meff the moving grain's mass.
Hertzian (undamped) force kn sqrt(Reff) delta^(3/2): t_c = 2 (delta_max / v0) * I with
delta_max = (5 meff v0^2 / (4 k))^(2/5) and I = int_0^1 du / sqrt(1 - u^(5/2))."""

import math

import numpy as np
import pytest
from pair_harness import InProcess, Scene

RADIUS = 0.5
DENSITY = 1.5
SPEED = 0.5   # each grain's approach speed


def collision(style_args: str, dt: float, steps: int, frozen_target=False):
    """Two touching-to-be grains along x, approaching at 2*SPEED (or one onto a frozen one).
    Returns (relative normal speed after, contact time, meff)."""
    x = np.array([[4.0 - RADIUS - 1e-3, 5.0, 5.0], [4.0 + RADIUS + 1e-3, 5.0, 5.0]])
    scene = Scene(x, np.full(2, RADIUS), np.zeros(3), np.full(3, 10.0), boundary="f f f",
                  dt=dt, frozen=[2] if frozen_target else [])
    scene.v = np.array([[SPEED, 0, 0], [0.0 if frozen_target else -SPEED, 0, 0]])
    scene.omega = np.zeros((2, 3))
    mass = np.full(2, 4.0 / 3.0 * math.pi * RADIUS ** 3 * DENSITY)
    lmp = InProcess(scene, mass, scene.radius)
    for line in [style_args, "pair_coeff * *", "fix 1 all nve/sphere"] + \
            (["fix 2 frozen freeze"] if frozen_target else []):
        lmp.command(line)
    frames = lmp.run(steps)
    gap = np.array([np.linalg.norm(f["x"][1] - f["x"][0]) for f in frames.values()])
    touching = gap < 2 * RADIUS
    assert touching.any() and not touching[-1], "the grains must touch and separate"
    v = frames[steps]["v"]
    meff = mass[0] if frozen_target else mass[0] / 2
    return v[1, 0] - v[0, 0], touching.sum() * dt, meff


@pytest.mark.parametrize("style", ["gran/hooke", "gran/hooke/history"])
@pytest.mark.parametrize("frozen_target", [False, True])
def test_hookean_restitution_and_contact_time(style, frozen_target):
    kn, gamman, dt = 2000.0, 20.0, 2.0e-5
    approach = SPEED if frozen_target else 2 * SPEED
    vout, tcontact, meff = collision(f"pair_style {style} {kn} NULL {gamman} NULL 0.5 0", dt,
                                     9000, frozen_target)
    omega = math.sqrt(kn / meff - gamman ** 2 / 4.0)
    tc = math.pi / omega
    e = math.exp(-gamman * tc / 2.0)
    assert vout / approach == pytest.approx(e, rel=2e-3)
    assert tcontact == pytest.approx(tc, abs=2 * dt)


def test_hertzian_contact_time():
    kn, dt = 20000.0, 2.0e-5
    _, tcontact, meff = collision(f"pair_style gran/hertz/history {kn} NULL 0.0 NULL 0.5 0",
                                  dt, 9000)
    reff = RADIUS * RADIUS / (2 * RADIUS)
    k = kn * math.sqrt(reff)
    v0 = 2 * SPEED
    delta_max = (5.0 * meff * v0 ** 2 / (4.0 * k)) ** 0.4
    integral = 0.4 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)
    tc = 2.0 * delta_max / v0 * integral
    assert tcontact == pytest.approx(tc, abs=2 * dt)


def test_hertzian_collision_is_elastic_without_damping():
    vout, _, _ = collision("pair_style gran/hertz/history 20000.0 NULL 0.0 NULL 0.5 0",
                           2.0e-5, 9000)
    assert vout == pytest.approx(2 * SPEED, rel=1e-6)
