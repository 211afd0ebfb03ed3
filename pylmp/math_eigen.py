"""The 3x3 rigid-body linear algebra of LAMMPS, with its floating-point operations in its order
so principal axes and quaternions agree bit for bit, on lists for the setup code (molecule
templates, create_atoms): MathEigen::jacobi3, MathExtra::exyz_to_q and quat_to_mat through the
kernels of pylmp.engine.rigid_math, and MathExtra's small vector helpers in plain Python floats
(IEEE doubles, no fused multiply-add).
"""

from __future__ import annotations

import math

import numpy as np

from .engine import rigid_math
from .engine.rigid_math import SORT_DECREASING_EVALS


def jacobi3(mat, sort: int = SORT_DECREASING_EVALS):
    """MathEigen::jacobi3 of a symmetric 3x3 matrix (pylmp.engine.rigid_math.jacobi3 on
    lists): (eigenvalues, evectors, failed) with the eigenvectors as the COLUMNS of
    ``evectors`` (evectors[k][i] is component k of vector i), as LAMMPS returns them;
    ``failed`` when the rotations did not converge."""
    evals = np.empty(3)
    evectors = np.empty((3, 3))
    failed = rigid_math.jacobi3(np.asarray(mat, dtype=np.float64), evals, evectors, sort)
    return evals.tolist(), evectors.tolist(), bool(failed)


def exyz_to_q(ex, ey, ez) -> list:
    """MathExtra::exyz_to_q: the unit quaternion (w, x, y, z) of the rotation whose columns are
    ex, ey, ez."""
    q = np.empty(4)
    rigid_math.exyz_to_q(np.asarray(ex, dtype=np.float64), np.asarray(ey, dtype=np.float64),
                         np.asarray(ez, dtype=np.float64), q)
    return q.tolist()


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
    mat = np.empty((3, 3))
    rigid_math.quat_to_mat(np.asarray(q, dtype=np.float64), mat)
    return mat.tolist()


def matvec(m, v) -> list:
    """MathExtra::matvec: m v."""
    return [m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
            m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
            m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]]
