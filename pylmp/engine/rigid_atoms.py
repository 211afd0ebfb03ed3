"""Per-atom kernels of fix rigid and its /nve variant (src/RIGID/fix_rigid.cpp): the sums over a
body's atoms and the atoms' positions and velocities set from their body.

Conventions: ``body1`` holds each atom's body index plus one (0: in no body, so atoms added
later start outside every body); ``xcmimage`` (n, 3) is the atom's image relative to its body's
image (LAMMPS's xcmimage, true image minus imagebody); ``sphere`` marks finite-size atoms of a
body (eflags SPHERE: their omega follows the body, their torque adds to it, their own moment
of inertia adds to the body's). Every sum runs over atoms in index order, term by term as
LAMMPS writes it, so body totals agree bit for bit.
"""

from __future__ import annotations

import numpy as np

from .jit import ieee_kernel

SINERTIA = 0.4   # moment of inertia prefactor for a sphere


@ieee_kernel
def unwrapped(x, xcmimage, prd, i):
    """Domain::unmap of atom i with its xcmimage (orthogonal box)."""
    return (x[i, 0] + xcmimage[i, 0] * prd[0], x[i, 1] + xcmimage[i, 1] * prd[1],
            x[i, 2] + xcmimage[i, 2] * prd[2])


@ieee_kernel
def mass_centers(x, rmass, body1, xcmimage, prd, periodic, nbody):
    """Mass and mass-weighted unwrapped position sums per body (setup_bodies_static); the
    first atom with a non-zero image flag in a non-periodic dimension, else -1."""
    sums = np.zeros((nbody, 6))
    bad = -1
    for i in range(x.shape[0]):
        b = body1[i] - 1
        if b < 0:
            continue
        for d in range(3):
            if xcmimage[i, d] != 0 and not periodic[d] and bad < 0:
                bad = i
        massone = rmass[i]
        u0, u1, u2 = unwrapped(x, xcmimage, prd, i)
        sums[b, 0] += u0 * massone
        sums[b, 1] += u1 * massone
        sums[b, 2] += u2 * massone
        sums[b, 3] += massone
    return sums, bad


@ieee_kernel
def image_shift(image, imagebody, body1, xcmimage):
    """xcmimage = true image flags minus the body's (FixRigid::image_shift)."""
    for i in range(image.shape[0]):
        b = body1[i] - 1
        if b < 0:
            continue
        for d in range(3):
            xcmimage[i, d] = image[i, d] - imagebody[b, d]


@ieee_kernel
def inertia_tensors(x, rmass, radius, body1, sphere, xcmimage, xcm, prd, extended, nbody):
    """The 6 Cartesian inertia components per body about its center (xx yy zz yz xz xy, as
    LAMMPS's Voigt order), spheres adding 2/5 m r^2 afterwards."""
    sums = np.zeros((nbody, 6))
    for i in range(x.shape[0]):
        b = body1[i] - 1
        if b < 0:
            continue
        u0, u1, u2 = unwrapped(x, xcmimage, prd, i)
        dx = u0 - xcm[b, 0]
        dy = u1 - xcm[b, 1]
        dz = u2 - xcm[b, 2]
        massone = rmass[i]
        sums[b, 0] += massone * (dy * dy + dz * dz)
        sums[b, 1] += massone * (dx * dx + dz * dz)
        sums[b, 2] += massone * (dx * dx + dy * dy)
        sums[b, 3] -= massone * dy * dz
        sums[b, 4] -= massone * dx * dz
        sums[b, 5] -= massone * dx * dy
    if extended:
        _add_sphere_inertia(rmass, radius, body1, sphere, sums)
    return sums


@ieee_kernel
def _add_sphere_inertia(rmass, radius, body1, sphere, sums):
    for i in range(rmass.shape[0]):
        b = body1[i] - 1
        if b < 0 or not sphere[i]:
            continue
        one = SINERTIA * rmass[i] * radius[i] * radius[i]
        sums[b, 0] += one
        sums[b, 1] += one
        sums[b, 2] += one


@ieee_kernel
def displacements(x, body1, xcmimage, xcm, ex, ey, ez, prd, displace):
    """Each atom's offset from its body's center in the body's principal frame (zero for
    atoms in no body)."""
    for i in range(x.shape[0]):
        b = body1[i] - 1
        if b < 0:
            displace[i, 0] = displace[i, 1] = displace[i, 2] = 0.0
            continue
        u0, u1, u2 = unwrapped(x, xcmimage, prd, i)
        d0 = u0 - xcm[b, 0]
        d1 = u1 - xcm[b, 1]
        d2 = u2 - xcm[b, 2]
        displace[i, 0] = ex[b, 0] * d0 + ex[b, 1] * d1 + ex[b, 2] * d2
        displace[i, 1] = ey[b, 0] * d0 + ey[b, 1] * d1 + ey[b, 2] * d2
        displace[i, 2] = ez[b, 0] * d0 + ez[b, 1] * d1 + ez[b, 2] * d2


@ieee_kernel
def principal_check_sums(rmass, radius, body1, sphere, displace, extended, nbody):
    """The inertia tensor again, from the displacements in the principal frame: its diagonal
    should be the principal moments, its off-diagonal zero (the Bad principal moments test)."""
    sums = np.zeros((nbody, 6))
    for i in range(rmass.shape[0]):
        b = body1[i] - 1
        if b < 0:
            continue
        massone = rmass[i]
        d0 = displace[i, 0]
        d1 = displace[i, 1]
        d2 = displace[i, 2]
        sums[b, 0] += massone * (d1 * d1 + d2 * d2)
        sums[b, 1] += massone * (d0 * d0 + d2 * d2)
        sums[b, 2] += massone * (d0 * d0 + d1 * d1)
        sums[b, 3] -= massone * d1 * d2
        sums[b, 4] -= massone * d0 * d2
        sums[b, 5] -= massone * d0 * d1
    if extended:
        _add_sphere_inertia(rmass, radius, body1, sphere, sums)
    return sums


@ieee_kernel
def momenta(x, v, rmass, radius, omega, body1, sphere, xcmimage, xcm, prd, extended, nbody):
    """Linear momentum and angular momentum about the center per body
    (setup_bodies_dynamic); spheres add their spin 2/5 m r^2 omega afterwards."""
    sums = np.zeros((nbody, 6))
    for i in range(x.shape[0]):
        b = body1[i] - 1
        if b < 0:
            continue
        massone = rmass[i]
        sums[b, 0] += v[i, 0] * massone
        sums[b, 1] += v[i, 1] * massone
        sums[b, 2] += v[i, 2] * massone
        u0, u1, u2 = unwrapped(x, xcmimage, prd, i)
        dx = u0 - xcm[b, 0]
        dy = u1 - xcm[b, 1]
        dz = u2 - xcm[b, 2]
        sums[b, 3] += dy * massone * v[i, 2] - dz * massone * v[i, 1]
        sums[b, 4] += dz * massone * v[i, 0] - dx * massone * v[i, 2]
        sums[b, 5] += dx * massone * v[i, 1] - dy * massone * v[i, 0]
    if extended:
        for i in range(x.shape[0]):
            b = body1[i] - 1
            if b < 0 or not sphere[i]:
                continue
            radone = radius[i]
            sums[b, 3] += SINERTIA * rmass[i] * radone * radone * omega[i, 0]
            sums[b, 4] += SINERTIA * rmass[i] * radone * radone * omega[i, 1]
            sums[b, 5] += SINERTIA * rmass[i] * radone * radone * omega[i, 2]
    return sums


@ieee_kernel
def forces_torques(x, f, torque, body1, sphere, xcmimage, xcm, prd, extended, nbody):
    """Total force and torque about the center per body (compute_forces_and_torques: the
    forces and their moments in one pass, the spheres' own torques in a second)."""
    sums = np.zeros((nbody, 6))
    for i in range(x.shape[0]):
        b = body1[i] - 1
        if b < 0:
            continue
        sums[b, 0] += f[i, 0]
        sums[b, 1] += f[i, 1]
        sums[b, 2] += f[i, 2]
        u0, u1, u2 = unwrapped(x, xcmimage, prd, i)
        dx = u0 - xcm[b, 0]
        dy = u1 - xcm[b, 1]
        dz = u2 - xcm[b, 2]
        sums[b, 3] += dy * f[i, 2] - dz * f[i, 1]
        sums[b, 4] += dz * f[i, 0] - dx * f[i, 2]
        sums[b, 5] += dx * f[i, 1] - dy * f[i, 0]
    if extended:
        for i in range(x.shape[0]):
            b = body1[i] - 1
            if b < 0 or not sphere[i]:
                continue
            sums[b, 3] += torque[i, 0]
            sums[b, 4] += torque[i, 1]
            sums[b, 5] += torque[i, 2]
    return sums


@ieee_kernel
def set_xv(x, v, f, rmass, omega_atom, body1, sphere, xcmimage, displace, xcm, vcm, omega,
           ex, ey, ez, prd, dtf, two_d, extended, virial, vatom):
    """x = Q displace + Xcm mapped back into the box, v = Vcm + W x (x - Xcm)
    (FixRigid::set_xv); spheres take the body's omega. ``virial`` (6) gains half the
    constraint virial of the step: the unwrapped old position times the implied constraint
    force m (v_new - v_old) / dtf - f; ``vatom`` (n, 6), unless it has no rows, each atom's
    share."""
    for i in range(x.shape[0]):
        b = body1[i] - 1
        if b < 0:
            continue
        xbox = xcmimage[i, 0]
        ybox = xcmimage[i, 1]
        zbox = xcmimage[i, 2]
        x0 = x[i, 0] + xbox * prd[0]
        x1 = x[i, 1] + ybox * prd[1]
        x2 = x[i, 2] + zbox * prd[2]
        v0 = v[i, 0]
        v1 = v[i, 1]
        v2 = v[i, 2]
        d0 = displace[i, 0]
        d1 = displace[i, 1]
        d2 = displace[i, 2]
        p0 = ex[b, 0] * d0 + ey[b, 0] * d1 + ez[b, 0] * d2
        p1 = ex[b, 1] * d0 + ey[b, 1] * d1 + ez[b, 1] * d2
        p2 = ex[b, 2] * d0 + ey[b, 2] * d1 + ez[b, 2] * d2
        v[i, 0] = omega[b, 1] * p2 - omega[b, 2] * p1 + vcm[b, 0]
        v[i, 1] = omega[b, 2] * p0 - omega[b, 0] * p2 + vcm[b, 1]
        v[i, 2] = omega[b, 0] * p1 - omega[b, 1] * p0 + vcm[b, 2]
        if two_d:
            p2 = 0.0
            v[i, 2] = 0.0
        x[i, 0] = p0 + (xcm[b, 0] - xbox * prd[0])
        x[i, 1] = p1 + (xcm[b, 1] - ybox * prd[1])
        x[i, 2] = p2 + (xcm[b, 2] - zbox * prd[2])
        _tally(virial, vatom, rmass[i], v, f, i, v0, v1, v2, x0, x1, x2, dtf)
    if extended:
        _spin(omega_atom, body1, sphere, omega)


@ieee_kernel
def set_v(x, v, f, rmass, omega_atom, body1, sphere, xcmimage, displace, vcm, omega,
          ex, ey, ez, prd, dtf, two_d, extended, virial, vatom):
    """v = Vcm + W x (x - Xcm) (FixRigid::set_v); spheres take the body's omega; ``virial``
    gains the other half of the step's constraint virial, at the new unwrapped positions."""
    for i in range(x.shape[0]):
        b = body1[i] - 1
        if b < 0:
            continue
        d0 = displace[i, 0]
        d1 = displace[i, 1]
        d2 = displace[i, 2]
        p0 = ex[b, 0] * d0 + ey[b, 0] * d1 + ez[b, 0] * d2
        p1 = ex[b, 1] * d0 + ey[b, 1] * d1 + ez[b, 1] * d2
        p2 = ex[b, 2] * d0 + ey[b, 2] * d1 + ez[b, 2] * d2
        v0 = v[i, 0]
        v1 = v[i, 1]
        v2 = v[i, 2]
        v[i, 0] = omega[b, 1] * p2 - omega[b, 2] * p1 + vcm[b, 0]
        v[i, 1] = omega[b, 2] * p0 - omega[b, 0] * p2 + vcm[b, 1]
        v[i, 2] = omega[b, 0] * p1 - omega[b, 1] * p0 + vcm[b, 2]
        if two_d:
            v[i, 2] = 0.0
        x0 = x[i, 0] + xcmimage[i, 0] * prd[0]
        x1 = x[i, 1] + xcmimage[i, 1] * prd[1]
        x2 = x[i, 2] + xcmimage[i, 2] * prd[2]
        _tally(virial, vatom, rmass[i], v, f, i, v0, v1, v2, x0, x1, x2, dtf)
    if extended:
        _spin(omega_atom, body1, sphere, omega)


@ieee_kernel
def _tally(virial, vatom, massone, v, f, i, v0, v1, v2, x0, x1, x2, dtf):
    """Fix::v_tally of atom i's half share (fraction 1) of x . f_constraint."""
    fc0 = massone * (v[i, 0] - v0) / dtf - f[i, 0]
    fc1 = massone * (v[i, 1] - v1) / dtf - f[i, 1]
    fc2 = massone * (v[i, 2] - v2) / dtf - f[i, 2]
    vr = (0.5 * x0 * fc0, 0.5 * x1 * fc1, 0.5 * x2 * fc2, 0.5 * x0 * fc1, 0.5 * x0 * fc2,
          0.5 * x1 * fc2)
    for k in range(6):
        virial[k] += vr[k]
    if vatom.shape[0] > 0:
        for k in range(6):
            vatom[i, k] += vr[k]


@ieee_kernel
def _spin(omega_atom, body1, sphere, omega):
    for i in range(omega_atom.shape[0]):
        b = body1[i] - 1
        if b < 0 or not sphere[i]:
            continue
        omega_atom[i, 0] = omega[b, 0]
        omega_atom[i, 1] = omega[b, 1]
        omega_atom[i, 2] = omega[b, 2]
