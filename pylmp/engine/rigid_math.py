"""Rigid-body math shared by fix rigid/small and fix rigid (src/math_extra.h, src/math_extra.cpp,
src/math_eigen.cpp, src/math_eigen_impl.h).

Small numba functions over 1-D float64 arrays: quaternions are (w, i, j, k); a body's
orientation is held twice, as its quaternion and as the space-frame principal axes ex, ey, ez
(the columns of the rotation matrix P from body to space frame). Every function writes its
result into an output array the caller owns (no allocation on the per-step path) and keeps
LAMMPS's expressions term by term, so results are bit-identical to MathExtra's.

The functions are ``ieee_kernel``s: callable from Python (for tests and set-up) and from other
kernels (inlined by LLVM).

API (stable; fix rigid reuses it):

* quaternions: ``qnormalize``, ``qconjugate``, ``vecquat``, ``quatvec``, ``quatquat``,
  ``quat_to_mat``, ``q_to_exyz``, ``exyz_to_q``
* frames: ``space_from_body`` (x = P d), ``body_from_space`` (d = P^T x)
* angular momentum: ``angmom_to_omega``, ``omega_to_angmom``, ``mq_to_omega``
* time step: ``richardson``
* principal axes: ``jacobi3`` (MathEigen::jacobi3), ``principal_frame`` (the diagonalisation
  block of FixRigidSmall::setup_bodies_static), in two steps ``principal_axes`` (jacobi3) and
  ``orient_frame`` (zeroing of tiny moments, right-handed axes, initial quaternion)
"""

from __future__ import annotations

import math

import numpy as np

from .jit import ieee_kernel

# FixRigid/FixRigidSmall (src/RIGID/rigid_const.h): principal moments below EPSILON times the
# largest are zero; the re-computed tensor must match the diagonalised one within TOLERANCE
EPSILON = 1.0e-7
TOLERANCE = 1.0e-6
# MathEigen::Jacobi::Diagonalize's default sweep limit
MAX_JACOBI_SWEEPS = 50
# MathEigen's sort orders of jacobi3's eigenvalues
SORT_DECREASING_EVALS = -1
DO_NOT_SORT = 0
SORT_INCREASING_EVALS = 1


@ieee_kernel
def qnormalize(q):
    """q /= |q| (MathExtra::qnormalize: one reciprocal square root, four products)."""
    norm = 1.0 / math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    q[0] *= norm
    q[1] *= norm
    q[2] *= norm
    q[3] *= norm


@ieee_kernel
def qconjugate(q, qc):
    qc[0] = q[0]
    qc[1] = -q[1]
    qc[2] = -q[2]
    qc[3] = -q[3]


@ieee_kernel
def _wq(w, q0, q1, q2, q3):
    """(0, w) * q, q given as four scalars."""
    return (-w[0] * q1 - w[1] * q2 - w[2] * q3,
            q0 * w[0] + w[1] * q3 - w[2] * q2,
            q0 * w[1] + w[2] * q1 - w[0] * q3,
            q0 * w[2] + w[0] * q2 - w[1] * q1)


@ieee_kernel
def vecquat(a, b, c):
    """c = (0, a) * b for a 3-vector a and quaternion b."""
    c[0], c[1], c[2], c[3] = _wq(a, b[0], b[1], b[2], b[3])


@ieee_kernel
def quatvec(a, b, c):
    """c = a * (0, b) for a quaternion a and 3-vector b."""
    c[0] = -a[1] * b[0] - a[2] * b[1] - a[3] * b[2]
    c[1] = a[0] * b[0] + a[2] * b[2] - a[3] * b[1]
    c[2] = a[0] * b[1] + a[3] * b[0] - a[1] * b[2]
    c[3] = a[0] * b[2] + a[1] * b[1] - a[2] * b[0]


@ieee_kernel
def quatquat(a, b, c):
    """c = a * b (Hamilton product)."""
    c[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3]
    c[1] = a[0] * b[1] + b[0] * a[1] + a[2] * b[3] - a[3] * b[2]
    c[2] = a[0] * b[2] + b[0] * a[2] + a[3] * b[1] - a[1] * b[3]
    c[3] = a[0] * b[3] + b[0] * a[3] + a[1] * b[2] - a[2] * b[1]


@ieee_kernel
def quat_to_mat(q, mat):
    """Rotation matrix (3x3 array) of the unit quaternion q."""
    w2 = q[0] * q[0]
    i2 = q[1] * q[1]
    j2 = q[2] * q[2]
    k2 = q[3] * q[3]
    twoij = 2.0 * q[1] * q[2]
    twoik = 2.0 * q[1] * q[3]
    twojk = 2.0 * q[2] * q[3]
    twoiw = 2.0 * q[1] * q[0]
    twojw = 2.0 * q[2] * q[0]
    twokw = 2.0 * q[3] * q[0]
    mat[0, 0] = w2 + i2 - j2 - k2
    mat[0, 1] = twoij - twokw
    mat[0, 2] = twojw + twoik
    mat[1, 0] = twoij + twokw
    mat[1, 1] = w2 - i2 + j2 - k2
    mat[1, 2] = twojk - twoiw
    mat[2, 0] = twoik - twojw
    mat[2, 1] = twojk + twoiw
    mat[2, 2] = w2 - i2 - j2 + k2


@ieee_kernel
def q_to_exyz(q, ex, ey, ez):
    """Space-frame principal axes of the quaternion q (MathExtra::q_to_exyz)."""
    ex[0] = q[0] * q[0] + q[1] * q[1] - q[2] * q[2] - q[3] * q[3]
    ex[1] = 2.0 * (q[1] * q[2] + q[0] * q[3])
    ex[2] = 2.0 * (q[1] * q[3] - q[0] * q[2])

    ey[0] = 2.0 * (q[1] * q[2] - q[0] * q[3])
    ey[1] = q[0] * q[0] - q[1] * q[1] + q[2] * q[2] - q[3] * q[3]
    ey[2] = 2.0 * (q[2] * q[3] + q[0] * q[1])

    ez[0] = 2.0 * (q[1] * q[3] + q[0] * q[2])
    ez[1] = 2.0 * (q[2] * q[3] - q[0] * q[1])
    ez[2] = q[0] * q[0] - q[1] * q[1] - q[2] * q[2] + q[3] * q[3]


@ieee_kernel
def exyz_to_q(ex, ey, ez, q):
    """Unit quaternion of the rotation whose columns are ex, ey, ez (MathExtra::exyz_to_q:
    the largest of the four squared components, which is >= 1/4, fixes the others)."""
    q0sq = 0.25 * (ex[0] + ey[1] + ez[2] + 1.0)
    q1sq = q0sq - 0.5 * (ey[1] + ez[2])
    q2sq = q0sq - 0.5 * (ex[0] + ez[2])
    q3sq = q0sq - 0.5 * (ex[0] + ey[1])
    if q0sq >= 0.25:
        q[0] = math.sqrt(q0sq)
        q[1] = (ey[2] - ez[1]) / (4.0 * q[0])
        q[2] = (ez[0] - ex[2]) / (4.0 * q[0])
        q[3] = (ex[1] - ey[0]) / (4.0 * q[0])
    elif q1sq >= 0.25:
        q[1] = math.sqrt(q1sq)
        q[0] = (ey[2] - ez[1]) / (4.0 * q[1])
        q[2] = (ey[0] + ex[1]) / (4.0 * q[1])
        q[3] = (ex[2] + ez[0]) / (4.0 * q[1])
    elif q2sq >= 0.25:
        q[2] = math.sqrt(q2sq)
        q[0] = (ez[0] - ex[2]) / (4.0 * q[2])
        q[1] = (ey[0] + ex[1]) / (4.0 * q[2])
        q[3] = (ez[1] + ey[2]) / (4.0 * q[2])
    elif q3sq >= 0.25:
        q[3] = math.sqrt(q3sq)
        q[0] = (ex[1] - ey[0]) / (4.0 * q[3])
        q[1] = (ez[0] + ex[2]) / (4.0 * q[3])
        q[2] = (ez[1] + ey[2]) / (4.0 * q[3])
    qnormalize(q)


@ieee_kernel
def space_from_body(ex, ey, ez, d, out):
    """out = P d: body-frame vector d in the space frame (MathExtra::matvec(ex,ey,ez,...))."""
    out[0] = ex[0] * d[0] + ey[0] * d[1] + ez[0] * d[2]
    out[1] = ex[1] * d[0] + ey[1] * d[1] + ez[1] * d[2]
    out[2] = ex[2] * d[0] + ey[2] * d[1] + ez[2] * d[2]


@ieee_kernel
def body_from_space(ex, ey, ez, v, out):
    """out = P^T v: space-frame vector v in the body frame (MathExtra::transpose_matvec)."""
    out[0] = ex[0] * v[0] + ex[1] * v[1] + ex[2] * v[2]
    out[1] = ey[0] * v[0] + ey[1] * v[1] + ey[2] * v[2]
    out[2] = ez[0] * v[0] + ez[1] * v[1] + ez[2] * v[2]


@ieee_kernel
def angmom_to_omega(m, ex, ey, ez, idiag, w):
    """Space-frame omega from space-frame angular momentum m and principal moments idiag;
    a zero moment gives no spin about its axis (MathExtra::angmom_to_omega)."""
    if idiag[0] == 0.0:
        wb0 = 0.0
    else:
        wb0 = (m[0] * ex[0] + m[1] * ex[1] + m[2] * ex[2]) / idiag[0]
    if idiag[1] == 0.0:
        wb1 = 0.0
    else:
        wb1 = (m[0] * ey[0] + m[1] * ey[1] + m[2] * ey[2]) / idiag[1]
    if idiag[2] == 0.0:
        wb2 = 0.0
    else:
        wb2 = (m[0] * ez[0] + m[1] * ez[1] + m[2] * ez[2]) / idiag[2]
    w[0] = wb0 * ex[0] + wb1 * ey[0] + wb2 * ez[0]
    w[1] = wb0 * ex[1] + wb1 * ey[1] + wb2 * ez[1]
    w[2] = wb0 * ex[2] + wb1 * ey[2] + wb2 * ez[2]


@ieee_kernel
def omega_to_angmom(w, ex, ey, ez, idiag, m):
    """Space-frame angular momentum from space-frame omega (MathExtra::omega_to_angmom)."""
    mb0 = (w[0] * ex[0] + w[1] * ex[1] + w[2] * ex[2]) * idiag[0]
    mb1 = (w[0] * ey[0] + w[1] * ey[1] + w[2] * ey[2]) * idiag[1]
    mb2 = (w[0] * ez[0] + w[1] * ez[1] + w[2] * ez[2]) * idiag[2]
    m[0] = mb0 * ex[0] + mb1 * ey[0] + mb2 * ez[0]
    m[1] = mb0 * ex[1] + mb1 * ey[1] + mb2 * ez[1]
    m[2] = mb0 * ex[2] + mb1 * ey[2] + mb2 * ez[2]


@ieee_kernel
def mq_to_omega(m, q, moments, w):
    """Space-frame omega from angular momentum m and quaternion q (MathExtra::mq_to_omega:
    through the rotation matrix of q rather than stored axes)."""
    _mq_to_omega4(m, q[0], q[1], q[2], q[3], moments, w)


@ieee_kernel
def _mq_to_omega4(m, qw, qi, qj, qk, moments, w):
    w2 = qw * qw
    i2 = qi * qi
    j2 = qj * qj
    k2 = qk * qk
    twoij = 2.0 * qi * qj
    twoik = 2.0 * qi * qk
    twojk = 2.0 * qj * qk
    twoiw = 2.0 * qi * qw
    twojw = 2.0 * qj * qw
    twokw = 2.0 * qk * qw
    r00 = w2 + i2 - j2 - k2
    r01 = twoij - twokw
    r02 = twojw + twoik
    r10 = twoij + twokw
    r11 = w2 - i2 + j2 - k2
    r12 = twojk - twoiw
    r20 = twoik - twojw
    r21 = twojk + twoiw
    r22 = w2 - i2 - j2 + k2
    wb0 = r00 * m[0] + r10 * m[1] + r20 * m[2]
    wb1 = r01 * m[0] + r11 * m[1] + r21 * m[2]
    wb2 = r02 * m[0] + r12 * m[1] + r22 * m[2]
    if moments[0] == 0.0:
        wb0 = 0.0
    else:
        wb0 /= moments[0]
    if moments[1] == 0.0:
        wb1 = 0.0
    else:
        wb1 /= moments[1]
    if moments[2] == 0.0:
        wb2 = 0.0
    else:
        wb2 /= moments[2]
    w[0] = r00 * wb0 + r01 * wb1 + r02 * wb2
    w[1] = r10 * wb0 + r11 * wb1 + r12 * wb2
    w[2] = r20 * wb0 + r21 * wb1 + r22 * wb2


@ieee_kernel
def _normalized(a, b, c, d):
    norm = 1.0 / math.sqrt(a * a + b * b + c * c + d * d)
    return a * norm, b * norm, c * norm, d * norm


@ieee_kernel
def richardson(q, m, w, moments, dtq):
    """Advance the quaternion q a full step dt = 2 dtq from dq/dt = w q / 2 by Richardson
    extrapolation of one full and two half steps; w is returned as the omega of the midpoint
    (MathExtra::richardson, its temporaries as scalars)."""
    wq0, wq1, wq2, wq3 = _wq(w, q[0], q[1], q[2], q[3])
    f0, f1, f2, f3 = _normalized(q[0] + dtq * wq0, q[1] + dtq * wq1, q[2] + dtq * wq2,
                                 q[3] + dtq * wq3)
    half = 0.5 * dtq
    h0, h1, h2, h3 = _normalized(q[0] + half * wq0, q[1] + half * wq1, q[2] + half * wq2,
                                 q[3] + half * wq3)
    _mq_to_omega4(m, h0, h1, h2, h3, moments, w)
    wq0, wq1, wq2, wq3 = _wq(w, h0, h1, h2, h3)
    h0, h1, h2, h3 = _normalized(h0 + half * wq0, h1 + half * wq1, h2 + half * wq2,
                                 h3 + half * wq3)
    q[0], q[1], q[2], q[3] = _normalized(2.0 * h0 - f0, 2.0 * h1 - f1, 2.0 * h2 - f2,
                                         2.0 * h3 - f3)


# --- MathEigen::Jacobi for n = 3 -----------------------------------------------------------


@ieee_kernel
def _max_entry_row(M, i):
    """Column (> i) of the largest |M[i][j]| in row i (Jacobi::MaxEntryRow)."""
    j_max = i + 1
    for j in range(i + 2, 3):
        if abs(M[i, j]) > abs(M[i, j_max]):
            j_max = j
    return j_max


@ieee_kernel
def jacobi3(mat, evals, evecs, sort):
    """Eigen-decomposition of the symmetric 3x3 ``mat`` as MathEigen::jacobi3 does it: cyclic
    Jacobi rotations on the largest off-diagonal entry (upper triangle only), eigenvalues
    sorted as ``sort`` says (the rigid fixes ask for increasing order, as LAMMPS 22 Jul 2025
    reports their principal moments; molecule templates for decreasing), eigenvectors stored
    as the COLUMNS of ``evecs`` (jacobi3 transposes the row-stored result).
    Returns 1 if 50 sweeps did not converge, else 0."""
    M = np.empty((3, 3))
    for i in range(3):
        for j in range(i, 3):
            M[i, j] = mat[i, j]
    E = np.zeros((3, 3))
    for i in range(3):
        E[i, i] = 1.0
    max_idx_row = np.empty(3, dtype=np.int64)
    for i in range(2):
        max_idx_row[i] = _max_entry_row(M, i)

    max_num_iters = MAX_JACOBI_SWEEPS * 3
    n_iters = 0
    while n_iters < max_num_iters:
        # MaxEntry: the largest |M[i][max_idx_row[i]]| over rows 0..n-2
        i = 0
        j = max_idx_row[0]
        max_entry = abs(M[i, j])
        jr = max_idx_row[1]
        if abs(M[1, jr]) > max_entry:
            i = 1
            j = jr
        if (M[i, i] + M[i, j] == M[i, i]) and (M[j, j] + M[i, j] == M[j, j]):
            M[i, j] = 0.0
            max_idx_row[i] = _max_entry_row(M, i)
        if M[i, j] == 0.0:
            break

        # CalcRot
        t = 1.0
        M_jj_ii = M[j, j] - M[i, i]
        if M_jj_ii != 0.0:
            kappa = M_jj_ii
            t = 0.0
            M_ij = M[i, j]
            if M_ij != 0.0:
                kappa /= 2.0 * M_ij
                t = 1.0 / (math.sqrt(1 + kappa * kappa) + abs(kappa))
                if kappa < 0.0:
                    t = -t
        c = 1.0 / math.sqrt(1 + t * t)
        s = c * t

        # ApplyRot (upper triangle; the old row-i values are kept below the diagonal)
        M[i, i] -= t * M[i, j]
        M[j, j] += t * M[i, j]
        M[i, j] = 0.0
        for w in range(0, i):
            M[i, w] = M[w, i]
            M[w, i] = c * M[w, i] - s * M[w, j]
            if i == max_idx_row[w]:
                max_idx_row[w] = _max_entry_row(M, w)
            elif abs(M[w, i]) > abs(M[w, max_idx_row[w]]):
                max_idx_row[w] = i
        for w in range(i + 1, j):
            M[w, i] = M[i, w]
            M[i, w] = c * M[i, w] - s * M[w, j]
        for w in range(j + 1, 3):
            M[w, i] = M[i, w]
            M[i, w] = c * M[i, w] - s * M[j, w]
        if i < 2:
            max_idx_row[i] = _max_entry_row(M, i)
        for w in range(0, i):
            M[w, j] = s * M[i, w] + c * M[w, j]
            if j == max_idx_row[w]:
                max_idx_row[w] = _max_entry_row(M, w)
            elif abs(M[w, j]) > abs(M[w, max_idx_row[w]]):
                max_idx_row[w] = j
        for w in range(i + 1, j):
            M[w, j] = s * M[w, i] + c * M[w, j]
            if j == max_idx_row[w]:
                max_idx_row[w] = _max_entry_row(M, w)
            elif abs(M[w, j]) > abs(M[w, max_idx_row[w]]):
                max_idx_row[w] = j
        for w in range(j + 1, 3):
            M[j, w] = s * M[w, i] + c * M[j, w]
        if j < 2:
            max_idx_row[j] = _max_entry_row(M, j)

        # ApplyRotLeft on the row-stored eigenvectors
        for v in range(3):
            Eiv = E[i, v]
            E[i, v] = c * E[i, v] - s * E[j, v]
            E[j, v] = s * Eiv + c * E[j, v]
        n_iters += 1

    for k in range(3):
        evals[k] = M[k, k]

    # SortRows: selection sort with swaps
    for k in range(2 if sort != DO_NOT_SORT else 0):
        k_max = k
        for m in range(k + 1, 3):
            if sort == SORT_INCREASING_EVALS and evals[m] < evals[k_max]:
                k_max = m
            elif sort == SORT_DECREASING_EVALS and evals[m] > evals[k_max]:
                k_max = m
        tmp = evals[k]
        evals[k] = evals[k_max]
        evals[k_max] = tmp
        for col in range(3):
            tmp = E[k, col]
            E[k, col] = E[k_max, col]
            E[k_max, col] = tmp

    for r in range(3):
        for col in range(3):
            evecs[r, col] = E[col, r]
    return 1 if n_iters == max_num_iters else 0


@ieee_kernel
def principal_axes(itensor, inertia, ex, ey, ez):
    """Principal moments (increasing) and axes of a body from its space-frame inertia tensor
    in Voigt order (xx, yy, zz, yz, xz, xy), by jacobi3. Returns jacobi3's error flag."""
    tensor = np.empty((3, 3))
    tensor[0, 0] = itensor[0]
    tensor[1, 1] = itensor[1]
    tensor[2, 2] = itensor[2]
    tensor[1, 2] = itensor[3]
    tensor[2, 1] = itensor[3]
    tensor[0, 2] = itensor[4]
    tensor[2, 0] = itensor[4]
    tensor[0, 1] = itensor[5]
    tensor[1, 0] = itensor[5]
    evectors = np.empty((3, 3))
    ierror = jacobi3(tensor, inertia, evectors, SORT_INCREASING_EVALS)
    for k in range(3):
        ex[k] = evectors[k, 0]
        ey[k] = evectors[k, 1]
        ez[k] = evectors[k, 2]
    return ierror


@ieee_kernel
def orient_frame(inertia, ex, ey, ez, quat):
    """The principal frame finished: moments below EPSILON times the largest set to 0, ez
    flipped to make the axes right-handed, the quaternion from the axes."""
    biggest = max(inertia[0], inertia[1])
    biggest = max(biggest, inertia[2])
    for k in range(3):
        if inertia[k] < EPSILON * biggest:
            inertia[k] = 0.0

    c0 = ex[1] * ey[2] - ex[2] * ey[1]
    c1 = ex[2] * ey[0] - ex[0] * ey[2]
    c2 = ex[0] * ey[1] - ex[1] * ey[0]
    if c0 * ez[0] + c1 * ez[1] + c2 * ez[2] < 0.0:
        ez[0] = -ez[0]
        ez[1] = -ez[1]
        ez[2] = -ez[2]

    exyz_to_q(ex, ey, ez, quat)


@ieee_kernel
def principal_frame(itensor, inertia, ex, ey, ez, quat):
    """Principal moments, axes and quaternion of a body from its space-frame inertia tensor
    in Voigt order, as FixRigidSmall::setup_bodies_static: principal_axes, then orient_frame.
    Returns jacobi3's error flag."""
    ierror = principal_axes(itensor, inertia, ex, ey, ez)
    orient_frame(inertia, ex, ey, ez, quat)
    return ierror
