"""The 3x3 rigid-body linear algebra of LAMMPS, with its floating-point operations in its order
so principal axes and quaternions agree bit for bit: MathEigen::jacobi3 (src/math_eigen.cpp and
the cyclic-pivot Jacobi class of src/math_eigen_impl.h, by Andrew Jewett) and MathExtra's
exyz_to_q, qnormalize and transpose_matvec (src/math_extra.cpp/.h).

Plain Python floats (IEEE doubles, no fused multiply-add): these run once per template or body
at setup, never per step.
"""

from __future__ import annotations

import math

SORT_DECREASING_EVALS = -1
DO_NOT_SORT = 0
SORT_INCREASING_EVALS = 1
MAX_NUM_SWEEPS = 50


class _Jacobi3:
    """Jacobi<double, ...> for n = 3: the state its Diagonalize keeps between rotations."""

    n = 3

    def __init__(self, mat):
        self.M = [[float(mat[i][j]) if j >= i else 0.0 for j in range(3)] for i in range(3)]
        self.max_idx_row = [0, 0, 0]
        self.c = self.s = self.t = 0.0

    def max_entry_row(self, i: int) -> int:
        M = self.M
        j_max = i + 1
        for j in range(i + 2, self.n):
            if abs(M[i][j]) > abs(M[i][j_max]):
                j_max = j
        return j_max

    def max_entry(self) -> tuple[int, int]:
        M = self.M
        i_max = 0
        j_max = self.max_idx_row[0]
        max_entry = abs(M[i_max][j_max])
        for i in range(1, self.n - 1):
            j = self.max_idx_row[i]
            if abs(M[i][j]) > max_entry:
                max_entry = abs(M[i][j])
                i_max, j_max = i, j
        return i_max, j_max

    def calc_rot(self, i: int, j: int) -> None:
        M = self.M
        t = 1.0
        m_jj_ii = M[j][j] - M[i][i]
        if m_jj_ii != 0.0:
            kappa = m_jj_ii
            t = 0.0
            m_ij = M[i][j]
            if m_ij != 0.0:
                kappa /= 2.0 * m_ij
                t = 1.0 / (math.sqrt(1 + kappa * kappa) + abs(kappa))
                if kappa < 0.0:
                    t = -t
        self.t = t
        self.c = 1.0 / math.sqrt(1 + t * t)
        self.s = self.c * t

    def apply_rot(self, i: int, j: int) -> None:
        M, c, s, t, n = self.M, self.c, self.s, self.t, self.n
        idx = self.max_idx_row
        M[i][i] -= t * M[i][j]
        M[j][j] += t * M[i][j]
        M[i][j] = 0.0
        for w in range(0, i):
            M[i][w] = M[w][i]
            M[w][i] = c * M[w][i] - s * M[w][j]
            if i == idx[w]:
                idx[w] = self.max_entry_row(w)
            elif abs(M[w][i]) > abs(M[w][idx[w]]):
                idx[w] = i
        for w in range(i + 1, j):
            M[w][i] = M[i][w]
            M[i][w] = c * M[i][w] - s * M[w][j]
        for w in range(j + 1, n):
            M[w][i] = M[i][w]
            M[i][w] = c * M[i][w] - s * M[j][w]
        idx[i] = self.max_entry_row(i)
        for w in range(0, i):
            M[w][j] = s * M[i][w] + c * M[w][j]
            if j == idx[w]:
                idx[w] = self.max_entry_row(w)
            elif abs(M[w][j]) > abs(M[w][idx[w]]):
                idx[w] = j
        for w in range(i + 1, j):
            M[w][j] = s * M[w][i] + c * M[w][j]
            if j == idx[w]:
                idx[w] = self.max_entry_row(w)
            elif abs(M[w][j]) > abs(M[w][idx[w]]):
                idx[w] = j
        for w in range(j + 1, n):
            M[j][w] = s * M[w][i] + c * M[j][w]
        idx[j] = self.max_entry_row(j)

    def apply_rot_left(self, E, i: int, j: int) -> None:
        c, s = self.c, self.s
        for v in range(self.n):
            eiv = E[i][v]
            E[i][v] = c * E[i][v] - s * E[j][v]
            E[j][v] = s * eiv + c * E[j][v]

    def diagonalize(self, sort: int):
        M, n = self.M, self.n
        evec = [[1.0 if i == j else 0.0 for j in range(n)] for i in range(n)]
        for i in range(n - 1):
            self.max_idx_row[i] = self.max_entry_row(i)
        max_num_iters = MAX_NUM_SWEEPS * n * (n - 1) // 2
        n_iters = 0
        while n_iters < max_num_iters:
            i, j = self.max_entry()
            if M[i][i] + M[i][j] == M[i][i] and M[j][j] + M[i][j] == M[j][j]:
                M[i][j] = 0.0
                self.max_idx_row[i] = self.max_entry_row(i)
            if M[i][j] == 0.0:
                break
            self.calc_rot(i, j)
            self.apply_rot(i, j)
            self.apply_rot_left(evec, i, j)
            n_iters += 1
        evals = [M[i][i] for i in range(n)]
        if sort != DO_NOT_SORT:
            for i in range(n - 1):
                i_max = i
                for j in range(i + 1, n):
                    if sort == SORT_DECREASING_EVALS and evals[j] > evals[i_max]:
                        i_max = j
                    elif sort == SORT_INCREASING_EVALS and evals[j] < evals[i_max]:
                        i_max = j
                evals[i], evals[i_max] = evals[i_max], evals[i]
                evec[i], evec[i_max] = evec[i_max], evec[i]
        return evals, evec, n_iters == max_num_iters


def jacobi3(mat, sort: int = SORT_DECREASING_EVALS):
    """MathEigen::jacobi3 of a symmetric 3x3 matrix: (eigenvalues, evectors, failed) with the
    eigenvectors as the COLUMNS of ``evectors`` (evectors[k][i] is component k of vector i),
    as LAMMPS returns them; ``failed`` when the rotations did not converge."""
    evals, rows, failed = _Jacobi3(mat).diagonalize(sort)
    evectors = [[rows[i][k] for i in range(3)] for k in range(3)]
    return evals, evectors, failed


def qnormalize(q: list) -> list:
    norm = 1.0 / math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    return [q[0] * norm, q[1] * norm, q[2] * norm, q[3] * norm]


def exyz_to_q(ex, ey, ez) -> list:
    """MathExtra::exyz_to_q: the unit quaternion (w, x, y, z) of the rotation whose columns are
    ex, ey, ez."""
    q = [0.0, 0.0, 0.0, 0.0]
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
    return qnormalize(q)


def transpose_matvec(ex, ey, ez, v) -> list:
    """MathExtra::transpose_matvec(ex, ey, ez, v): v in the frame whose axes are ex, ey, ez."""
    return [ex[0] * v[0] + ex[1] * v[1] + ex[2] * v[2],
            ey[0] * v[0] + ey[1] * v[1] + ey[2] * v[2],
            ez[0] * v[0] + ez[1] * v[1] + ez[2] * v[2]]


def norm3(v) -> list:
    """MathExtra::norm3."""
    scale = 1.0 / math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return [v[0] * scale, v[1] * scale, v[2] * scale]


def axisangle_to_quat(v, angle: float) -> list:
    """MathExtra::axisangle_to_quat: rotation by ``angle`` about unit vector ``v``."""
    halfa = 0.5 * angle
    sina = math.sin(halfa)
    return [math.cos(halfa), v[0] * sina, v[1] * sina, v[2] * sina]


def quat_to_mat(q) -> list:
    """MathExtra::quat_to_mat: the rotation matrix (rows) of unit quaternion q."""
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
    return [[w2 + i2 - j2 - k2, twoij - twokw, twojw + twoik],
            [twoij + twokw, w2 - i2 + j2 - k2, twojk - twoiw],
            [twoik - twojw, twojk + twoiw, w2 - i2 - j2 + k2]]


def matvec(m, v) -> list:
    """MathExtra::matvec: m v."""
    return [m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
            m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
            m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]]
