"""The group quantities LAMMPS's Group computes and both ``velocity`` and ``fix momentum`` use
(src/group.cpp: vcm, inertia, omega), with LAMMPS's order of summation, Domain::unmap, and the
removal of a group's rotation they share."""

from __future__ import annotations

import numpy as np

from . import domain
from .engine import sums, velocity_kernels

# below this determinant an inertia tensor is inverted through its principal axes (group.cpp)
EPSILON = 1.0e-6


def ordered_sum(values: np.ndarray) -> np.ndarray:
    """Column sums added row by row, as LAMMPS's loops over atoms add them."""
    if len(values) == 0:
        return np.zeros(values.shape[1:])
    return np.cumsum(values, axis=0)[-1]


def unmap(system, rows) -> np.ndarray:
    """Domain::unmap: coordinates with the periodic images they crossed added back."""
    box = system.box
    atoms = system.atoms
    if box.triclinic:
        return domain.unmap_triclinic(atoms.x[rows], atoms.image[rows], box)
    prd = box.hi - box.lo
    return atoms.x[rows] + atoms.image[rows] * prd


def group_vcm(atoms, rows, masstotal: float) -> np.ndarray:
    """Group::vcm: the mass-weighted mean velocity."""
    p = ordered_sum(atoms.v[rows] * atoms.rmass[rows][:, None])
    return p / masstotal if masstotal > 0.0 else p


def inertia_tensor(diag: np.ndarray, off: np.ndarray) -> np.ndarray:
    """The symmetric tensor of Group::inertia from its diagonal sums and the ordered sums of
    the xy, yz, xz products (LAMMPS subtracts each product from zero in turn: the negative
    of the ordered sum)."""
    off = -off
    i = np.empty((3, 3))
    i[0, 0], i[1, 1], i[2, 2] = diag
    i[0, 1] = i[1, 0] = off[0]
    i[1, 2] = i[2, 1] = off[1]
    i[0, 2] = i[2, 0] = off[2]
    return i


def group_omega(angmom: np.ndarray, inertia: np.ndarray) -> np.ndarray:
    """Group::omega: angular velocity from angular momentum and inertia. A well-conditioned
    tensor is inverted by cofactors as LAMMPS does (bitwise equal); a nearly singular one
    (determinant <= 1e-6) goes through its principal axes, zeroing moments below 1e-6 of the
    largest, as LAMMPS's Jacobi branch does (equal to round-off)."""
    m = inertia
    det = (m[0, 0] * m[1, 1] * m[2, 2] + m[0, 1] * m[1, 2] * m[2, 0]
           + m[0, 2] * m[1, 0] * m[2, 1] - m[0, 0] * m[1, 2] * m[2, 1]
           - m[0, 1] * m[1, 0] * m[2, 2] - m[2, 0] * m[1, 1] * m[0, 2])
    if det > EPSILON:
        inv = np.empty((3, 3))
        inv[0, 0] = m[1, 1] * m[2, 2] - m[1, 2] * m[2, 1]
        inv[0, 1] = -(m[0, 1] * m[2, 2] - m[0, 2] * m[2, 1])
        inv[0, 2] = m[0, 1] * m[1, 2] - m[0, 2] * m[1, 1]
        inv[1, 0] = -(m[1, 0] * m[2, 2] - m[1, 2] * m[2, 0])
        inv[1, 1] = m[0, 0] * m[2, 2] - m[0, 2] * m[2, 0]
        inv[1, 2] = -(m[0, 0] * m[1, 2] - m[0, 2] * m[1, 0])
        inv[2, 0] = m[1, 0] * m[2, 1] - m[1, 1] * m[2, 0]
        inv[2, 1] = -(m[0, 0] * m[2, 1] - m[0, 1] * m[2, 0])
        inv[2, 2] = m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]
        inv /= det
        return np.array([inv[k, 0] * angmom[0] + inv[k, 1] * angmom[1] + inv[k, 2] * angmom[2]
                         for k in range(3)])
    idiag, evectors = np.linalg.eigh(m)
    big = idiag.max()
    w = np.zeros(3)
    for k in range(3):
        if idiag[k] >= EPSILON * big and idiag[k] != 0.0:
            axis = evectors[:, k]
            w += (angmom @ axis) / idiag[k] * axis
    return w


def remove_rotation(system, groupbit: int, masstotal: float) -> None:
    """Velocity::zero_rotation, FixMomentum's angular part: subtract from the group's atoms
    the rigid rotation with the group's angular momentum about its centre of mass (unwrapped
    positions; Group::xcm, angmom, inertia, omega), in compiled passes in atom order."""
    atoms = system.atoms
    x, image, prd = domain.unwrap_operands(system)
    xcm = sums.group_xcm(x, image, prd, atoms.rmass, atoms.mask, groupbit, masstotal)
    angmom, diag, off = velocity_kernels.group_angmom_inertia(
        x, image, prd, atoms.v, atoms.rmass, atoms.mask, groupbit, xcm)
    w = group_omega(angmom, inertia_tensor(diag, off))
    velocity_kernels.subtract_rotation(x, image, prd, atoms.v, atoms.mask, groupbit, xcm, w)


def group_center_of_mass(system, groupbit: int, masstotal: float) -> np.ndarray:
    """Group::xcm: the mass-weighted mean unwrapped position of the group's atoms."""
    a = system.atoms
    n = a.n
    x, image, prd = domain.unwrap_operands(system)
    return sums.group_xcm(x, image, prd, a.rmass[:n], a.mask[:n], groupbit, masstotal)


def group_mass(system, groupbit: int) -> float:
    """Group::mass: the summed mass of the group's owned atoms, in atom order."""
    a = system.atoms
    return sums.group_mass(a.rmass[:a.n], a.mask[:a.n], groupbit)
