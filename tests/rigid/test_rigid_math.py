"""pylmp/engine/rigid_math.py against closed forms, and against principal moments and
orientations LAMMPS 22 Jul 2025 computed (compute rigid/local of fix rigid/small)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pylmp.engine import rigid_math as rm

RNG = np.random.default_rng(20251215)


def random_quat():
    q = RNG.normal(size=4)
    return q / np.linalg.norm(q)


def axes(q):
    ex, ey, ez = np.zeros(3), np.zeros(3), np.zeros(3)
    rm.q_to_exyz(q, ex, ey, ez)
    return ex, ey, ez


@pytest.mark.parametrize("k", range(20))
def test_quaternion_axes_round_trip(k):
    q = random_quat()
    ex, ey, ez = axes(q)
    p = np.column_stack([ex, ey, ez])
    assert np.allclose(p.T @ p, np.eye(3), atol=1e-14)
    assert np.linalg.det(p) == pytest.approx(1.0, abs=1e-14)
    mat = np.zeros((3, 3))
    rm.quat_to_mat(q, mat)
    assert np.allclose(mat, p, atol=1e-15)
    back = np.zeros(4)
    rm.exyz_to_q(ex, ey, ez, back)
    # the same rotation: q or -q
    assert min(np.abs(back - q).max(), np.abs(back + q).max()) < 1e-14


def test_quaternion_products():
    a, b = random_quat(), random_quat()
    c = np.zeros(4)
    rm.quatquat(a, b, c)
    ma, mb, mc = np.zeros((3, 3)), np.zeros((3, 3)), np.zeros((3, 3))
    rm.quat_to_mat(a, ma)
    rm.quat_to_mat(b, mb)
    rm.quat_to_mat(c, mc)
    assert np.allclose(mc, ma @ mb, atol=1e-14)
    v = RNG.normal(size=3)
    left, right = np.zeros(4), np.zeros(4)
    rm.vecquat(v, b, left)
    rm.quatquat(np.r_[0.0, v], b, right)
    assert np.allclose(left, right, atol=1e-15)
    rm.quatvec(b, v, left)
    rm.quatquat(b, np.r_[0.0, v], right)
    assert np.allclose(left, right, atol=1e-15)
    conj = np.zeros(4)
    rm.qconjugate(a, conj)
    rm.quatquat(a, conj, c)
    assert np.allclose(c, [1, 0, 0, 0], atol=1e-15)


def test_frames_and_angular_momentum():
    q = random_quat()
    ex, ey, ez = axes(q)
    p = np.column_stack([ex, ey, ez])
    d = RNG.normal(size=3)
    out = np.zeros(3)
    rm.space_from_body(ex, ey, ez, d, out)
    assert np.allclose(out, p @ d, atol=1e-15)
    back = np.zeros(3)
    rm.body_from_space(ex, ey, ez, out, back)
    assert np.allclose(back, d, atol=1e-14)
    idiag = np.array([0.5, 1.25, 2.0])
    w = RNG.normal(size=3)
    m = np.zeros(3)
    rm.omega_to_angmom(w, ex, ey, ez, idiag, m)
    assert np.allclose(m, p @ np.diag(idiag) @ p.T @ w, atol=1e-14)
    w2, w3 = np.zeros(3), np.zeros(3)
    rm.angmom_to_omega(m, ex, ey, ez, idiag, w2)
    rm.mq_to_omega(m, q, idiag, w3)
    assert np.allclose(w2, w, atol=1e-13)
    assert np.allclose(w3, w, atol=1e-13)
    # a zero moment: no spin about that axis
    rm.angmom_to_omega(m, ex, ey, ez, np.array([0.0, 1.25, 2.0]), w2)
    assert abs(w2 @ ex) < 1e-14


def test_richardson_spins_a_sphere_at_constant_rate():
    """Isotropic body, no torque: omega stays, the orientation turns by |w| t about w."""
    w0 = np.array([0.3, -1.1, 0.7])
    moments = np.array([2.0, 2.0, 2.0])
    q = np.array([1.0, 0.0, 0.0, 0.0])
    ex, ey, ez = axes(q)
    m = np.zeros(3)
    rm.omega_to_angmom(w0, ex, ey, ez, moments, m)
    dt, nsteps = 1e-3, 2000
    w = np.zeros(3)
    for _ in range(nsteps):
        ex, ey, ez = axes(q)
        rm.angmom_to_omega(m, ex, ey, ez, moments, w)
        rm.richardson(q, m, w, moments, 0.5 * dt)
    assert np.allclose(w, w0, atol=1e-12)
    angle = np.linalg.norm(w0) * dt * nsteps
    axis = w0 / np.linalg.norm(w0)
    exact = np.r_[math.cos(angle / 2), math.sin(angle / 2) * axis]
    assert np.abs(q - exact).max() < 1e-6


def test_richardson_conserves_energy_of_a_tumbling_body():
    """Torque-free asymmetric top: |L| is exact, the kinetic energy drifts only by the
    scheme's error."""
    moments = np.array([1.0, 2.0, 3.0])
    q = random_quat()
    m = np.array([0.2, 1.5, -0.4])
    w = np.zeros(3)

    def energy():
        ex, ey, ez = axes(q)
        wb = np.array([m @ ex, m @ ey, m @ ez]) / moments
        return 0.5 * np.sum(moments * wb * wb)

    e0 = energy()
    for _ in range(5000):
        ex, ey, ez = axes(q)
        rm.angmom_to_omega(m, ex, ey, ez, moments, w)
        rm.richardson(q, m, w, moments, 0.5e-3)
    assert abs(energy() - e0) < 1e-6 * e0


@pytest.mark.parametrize("k", range(25))
def test_jacobi3_eigen_pairs_in_increasing_order(k):
    a = RNG.normal(size=(3, 3))
    mat = a @ a.T + np.diag(RNG.uniform(0, 2, 3))
    evals, evecs = np.zeros(3), np.zeros((3, 3))
    assert rm.jacobi3(mat, evals, evecs, rm.SORT_INCREASING_EVALS) == 0
    assert np.all(np.diff(evals) >= 0.0)
    assert np.allclose(evals, np.linalg.eigvalsh(mat), rtol=1e-13, atol=1e-13)
    for j in range(3):
        assert np.allclose(mat @ evecs[:, j], evals[j] * evecs[:, j], atol=1e-12)
    assert np.allclose(evecs.T @ evecs, np.eye(3), atol=1e-13)


def test_jacobi3_diagonal_and_degenerate():
    evals, evecs = np.zeros(3), np.zeros((3, 3))
    assert rm.jacobi3(np.diag([3.0, 1.0, 2.0]), evals, evecs, rm.SORT_INCREASING_EVALS) == 0
    assert list(evals) == [1.0, 2.0, 3.0]
    assert np.array_equal(np.abs(evecs), np.eye(3)[:, [1, 2, 0]])
    assert rm.jacobi3(np.eye(3) * 4.0, evals, evecs, rm.SORT_INCREASING_EVALS) == 0
    assert list(evals) == [4.0, 4.0, 4.0]


def test_principal_frame_is_right_handed_and_zeroes_tiny_moments():
    # a rod along (1,1,0): one vanishing moment
    d = np.array([1.0, 1.0, 0.0]) / math.sqrt(2.0)
    pts = np.array([-d, d])
    itensor = np.zeros(6)
    for x in pts:
        itensor[0] += x[1] ** 2 + x[2] ** 2
        itensor[1] += x[0] ** 2 + x[2] ** 2
        itensor[2] += x[0] ** 2 + x[1] ** 2
        itensor[3] -= x[1] * x[2]
        itensor[4] -= x[0] * x[2]
        itensor[5] -= x[0] * x[1]
    inertia, ex, ey, ez, q = np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(4)
    assert rm.principal_frame(itensor, inertia, ex, ey, ez, q) == 0
    assert inertia[0] == 0.0 and inertia[1:] == pytest.approx([2.0, 2.0], rel=1e-15)
    assert abs(abs(ex @ d) - 1.0) < 1e-14
    assert np.cross(ex, ey) @ ez > 0.0
    qx, qy, qz = axes(q)
    assert np.allclose(np.column_stack([qx, qy, qz]), np.column_stack([ex, ey, ez]),
                       atol=1e-14)


# Two clumps (atom_style sphere: 2/5 m r^2 per sphere added) and what LAMMPS's compute
# rigid/local printed for them with %.17g after fix rigid/small's setup (run 0); the atoms
# listed in LAMMPS's order after its spatial sort, the order its sums take them in
M1 = 4.0 * math.pi / 3.0 * 0.5 ** 3
M6 = 4.0 * math.pi / 3.0 * 0.45 ** 3 * 2.0
LAMMPS_BODIES = [
    ([(5, 5, 5), (5.1, 6.0, 4.6), (5.7, 5.3, 5.2), (4.5, 5.5, 5.9)], [M1] * 4,
     [0.5, 0.6, 0.4, 0.3],
     (0.65587038862348701, 0.96349822986057276, 1.167224065250088),
     (-0.39715645293681145, -0.20935456589877696, 0.85910047331965667,
      -0.24573114245029462)),
    ([(12, 12, 12), (12.8, 12.1, 11.7), (12.3, 12.9, 12.2)], [M1, M6, M1], [0.45] * 3,
     (0.3499383296878194, 0.50075035521498512, 0.70402971505527212),
     (-0.24407954678990262, 0.44947839538703005, 0.85741977918063228,
      0.056794975032763699)),
]


@pytest.mark.parametrize("xs, ms, rs, moments, quat", LAMMPS_BODIES)
def test_principal_frame_against_lammps(xs, ms, rs, moments, quat):
    xs = np.array(xs, float)
    xcm = np.zeros(3)
    mass = 0.0
    for x, m in zip(xs, ms):
        xcm += x * m
        mass += m
    xcm /= mass
    itensor = np.zeros(6)
    for x, m in zip(xs, ms):
        dx, dy, dz = x - xcm
        itensor[0] += m * (dy * dy + dz * dz)
        itensor[1] += m * (dx * dx + dz * dz)
        itensor[2] += m * (dx * dx + dy * dy)
        itensor[3] -= m * dy * dz
        itensor[4] -= m * dx * dz
        itensor[5] -= m * dx * dy
    for m, r in zip(ms, rs):
        itensor[:3] += 0.4 * m * r * r
    inertia, ex, ey, ez, q = np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(4)
    rm.principal_frame(itensor, inertia, ex, ey, ez, q)
    assert tuple(inertia) == moments
    assert tuple(q) == quat
