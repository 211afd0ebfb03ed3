"""The per-atom passes of the velocity command (src/velocity.cpp) and of the Group sums it
calls (src/group.cpp: mass, vcm, xcm, angmom, inertia), numba only: one loop over the group's
atoms each, in atom order with LAMMPS's operand order, so the sums are LAMMPS's bits.

Positions come unwrapped as ``x + image * prd`` (pylmp.domain.unwrap_operands: for a
triclinic box x is already unwrapped and the images are zero)."""

from __future__ import annotations

import math

import numpy as np

from .jit import kernel


@kernel
def assign_draws(v, rmass, mask, groupbit, draws, dimension):
    """Velocity::create: each group atom (in order) takes its draw triple / sqrt(mass);
    2d leaves vz zero."""
    k = 0
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            factor = 1.0 / math.sqrt(rmass[i])
            v[i, 0] = draws[k, 0] * factor
            v[i, 1] = draws[k, 1] * factor
            v[i, 2] = draws[k, 2] * factor if dimension == 3 else 0.0
            k += 1


@kernel
def assign_draws_by_id(v, rmass, mask, groupbit, draws, ids, dimension):
    """loop all: each group atom takes the triple drawn at its ID (draws[id - 1])."""
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            k = ids[i] - 1
            factor = 1.0 / math.sqrt(rmass[i])
            v[i, 0] = draws[k, 0] * factor
            v[i, 1] = draws[k, 1] * factor
            v[i, 2] = draws[k, 2] * factor if dimension == 3 else 0.0


@kernel
def add_held(v, vhold, mask, groupbit):
    """sum yes: the held velocities added back to the group's new ones."""
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            for d in range(3):
                v[i, d] += vhold[i, d]


@kernel
def scale_group(v, mask, groupbit, factor):
    """Velocity::rescale: v *= factor for the group."""
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            for d in range(3):
                v[i, d] *= factor


@kernel
def group_momentum(v, rmass, mask, groupbit):
    """Group::vcm's sum of m v over the group, before the division by the mass."""
    p = np.zeros(3)
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            massone = rmass[i]
            for d in range(3):
                p[d] += v[i, d] * massone
    return p


@kernel
def subtract_group(v, mask, groupbit, dv):
    """Velocity::zero_momentum: v -= vcm for the group."""
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            for d in range(3):
                v[i, d] -= dv[d]


@kernel
def group_angmom_inertia(x, image, prd, v, rmass, mask, groupbit, xcm):
    """Group::angmom and Group::inertia about ``xcm`` in one pass: (L, diagonal, off-diagonal
    xy yz xz); LAMMPS subtracts each off-diagonal product from zero in turn, which is the
    negative of their ordered sum, returned here as that sum."""
    angmom = np.zeros(3)
    diag = np.zeros(3)
    off = np.zeros(3)
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            dx = (x[i, 0] + image[i, 0] * prd[0]) - xcm[0]
            dy = (x[i, 1] + image[i, 1] * prd[1]) - xcm[1]
            dz = (x[i, 2] + image[i, 2] * prd[2]) - xcm[2]
            massone = rmass[i]
            angmom[0] += massone * (dy * v[i, 2] - dz * v[i, 1])
            angmom[1] += massone * (dz * v[i, 0] - dx * v[i, 2])
            angmom[2] += massone * (dx * v[i, 1] - dy * v[i, 0])
            diag[0] += massone * (dy * dy + dz * dz)
            diag[1] += massone * (dx * dx + dz * dz)
            diag[2] += massone * (dx * dx + dy * dy)
            off[0] += massone * dx * dy
            off[1] += massone * dy * dz
            off[2] += massone * dx * dz
    return angmom, diag, off


@kernel
def subtract_rotation(x, image, prd, v, mask, groupbit, xcm, w):
    """Velocity::zero_rotation: v -= omega x (unwrapped x - xcm) for the group."""
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            dx = (x[i, 0] + image[i, 0] * prd[0]) - xcm[0]
            dy = (x[i, 1] + image[i, 1] * prd[1]) - xcm[1]
            dz = (x[i, 2] + image[i, 2] * prd[2]) - xcm[2]
            v[i, 0] -= w[1] * dz - w[2] * dy
            v[i, 1] -= w[2] * dx - w[0] * dz
            v[i, 2] -= w[0] * dy - w[1] * dx
