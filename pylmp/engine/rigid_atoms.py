"""Per-atom kernels of fix rigid and fix rigid/small (src/RIGID/fix_rigid.cpp,
fix_rigid_small.cpp): the sums over each body's atoms at setup and every step, and the atoms'
positions and velocities set from their body.

Conventions: ``atom2body`` holds each atom's body row (-1: in no body); ``xcmimage`` (n, 3) is
the atom's image relative to its body's (LAMMPS's xcmimage, true image minus the body's), so
``x + xcmimage * prd`` (Domain::unmap, orthogonal box) unwraps a body around its in-box centre
of mass; ``sphere`` marks the finite-size atoms of a body (LAMMPS's SPHERE, OMEGA and TORQUE
eflags: they add 2/5 m r^2 to the inertia, their spin to the angular momentum and their torque
to the body's, and take the body's omega); ``extended`` says whether any atom is one (without
it the spheres' passes are skipped). Per-body outputs are (nbody, k) arrays the caller owns.

Every sum runs over atoms in index order and adds term by term as LAMMPS writes it, each
atom into its body, as LAMMPS's loops over local atoms do on one process, so body totals agree
bit for bit.
"""

from __future__ import annotations

import numpy as np

from .jit import ieee_kernel
from .rigid_math import body_from_space, space_from_body

SINERTIA = 0.4   # moment of inertia prefactor of a sphere


@ieee_kernel
def _unwrapped(x, xcmimage, prd, i):
    """Domain::unmap of atom i with its xcmimage (orthogonal box)."""
    return (x[i, 0] + xcmimage[i, 0] * prd[0], x[i, 1] + xcmimage[i, 1] * prd[1],
            x[i, 2] + xcmimage[i, 2] * prd[2])


@ieee_kernel
def _offset(x, xcmimage, prd, xcm, i, b):
    """Atom i's unwrapped position less its body b's centre of mass."""
    u0, u1, u2 = _unwrapped(x, xcmimage, prd, i)
    return u0 - xcm[b, 0], u1 - xcm[b, 1], u2 - xcm[b, 2]


@ieee_kernel
def mass_and_com(x, xcmimage, prd, rmass, atom2body, mass, xcm):
    """Body masses and centres of mass from their atoms' unwrapped coordinates."""
    nbody = mass.shape[0]
    for b in range(nbody):
        mass[b] = 0.0
    _zero(xcm)
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        u0, u1, u2 = _unwrapped(x, xcmimage, prd, i)
        massone = rmass[i]
        xcm[b, 0] += u0 * massone
        xcm[b, 1] += u1 * massone
        xcm[b, 2] += u2 * massone
        mass[b] += massone
    for b in range(nbody):
        for k in range(3):
            xcm[b, k] /= mass[b]


@ieee_kernel
def _zero(rows):
    for b in range(rows.shape[0]):
        for k in range(rows.shape[1]):
            rows[b, k] = 0.0


@ieee_kernel
def _add_point_inertia(itensor, b, massone, d0, d1, d2):
    """A point mass at offset d in Voigt order (xx yy zz yz xz xy)."""
    itensor[b, 0] += massone * (d1 * d1 + d2 * d2)
    itensor[b, 1] += massone * (d0 * d0 + d2 * d2)
    itensor[b, 2] += massone * (d0 * d0 + d1 * d1)
    itensor[b, 3] -= massone * d1 * d2
    itensor[b, 4] -= massone * d0 * d2
    itensor[b, 5] -= massone * d0 * d1


@ieee_kernel
def _add_sphere_inertia(rmass, radius, sphere, atom2body, itensor):
    for i in range(rmass.shape[0]):
        b = atom2body[i]
        if b < 0 or not sphere[i]:
            continue
        term = SINERTIA * rmass[i] * radius[i] * radius[i]
        itensor[b, 0] += term
        itensor[b, 1] += term
        itensor[b, 2] += term


@ieee_kernel
def _add_sphere_terms(sums, atom2body, sphere, values, rmass, radius):
    """The finite-size atoms' own terms, a pass after the point terms: sums[b] += values[i]
    (a sphere's torque; ``rmass`` and ``radius`` None, a branch numba compiles away), else
    += 2/5 m r^2 values[i] (its spin's angular momentum)."""
    for i in range(values.shape[0]):
        b = atom2body[i]
        if b < 0 or not sphere[i]:
            continue
        if rmass is None:
            for k in range(3):
                sums[b, k] += values[i, k]
        else:
            weight = SINERTIA * rmass[i] * radius[i] * radius[i]
            for k in range(3):
                sums[b, k] += weight * values[i, k]


@ieee_kernel
def space_inertia(x, xcmimage, prd, rmass, radius, sphere, atom2body, extended, xcm, itensor):
    """The space-frame inertia tensors (Voigt xx yy zz yz xz xy) about the centres of mass:
    point terms of every atom first, then the spheres' own 2/5 m r^2."""
    _zero(itensor)
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        d0, d1, d2 = _offset(x, xcmimage, prd, xcm, i, b)
        _add_point_inertia(itensor, b, rmass[i], d0, d1, d2)
    if extended:
        _add_sphere_inertia(rmass, radius, sphere, atom2body, itensor)


@ieee_kernel
def body_displacements(x, xcmimage, prd, atom2body, xcm, ex, ey, ez, displace):
    """Each atom's offset from its body's centre of mass in the body frame (0 outside)."""
    delta = np.empty(3)
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            displace[i, 0] = displace[i, 1] = displace[i, 2] = 0.0
            continue
        d0, d1, d2 = _offset(x, xcmimage, prd, xcm, i, b)
        delta[0] = d0
        delta[1] = d1
        delta[2] = d2
        body_from_space(ex[b], ey[b], ez[b], delta, displace[i])


@ieee_kernel
def body_frame_inertia(displace, rmass, radius, sphere, atom2body, extended, itensor):
    """The inertia tensors again, from the body-frame offsets: the diagonal must give the
    principal moments and the off-diagonal vanish (the check of setup_bodies_static)."""
    _zero(itensor)
    for i in range(displace.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        _add_point_inertia(itensor, b, rmass[i], displace[i, 0], displace[i, 1],
                           displace[i, 2])
    if extended:
        _add_sphere_inertia(rmass, radius, sphere, atom2body, itensor)


@ieee_kernel
def _sums_and_moments(x, xcmimage, prd, values, sphere_values, rmass, radius, sphere,
                      atom2body, extended, xcm, total, moment):
    """Per body, the sum of w a over its atoms and of the moments (x - xcm) x w a about its
    centre of mass, a = ``values``, w the atom's mass (``rmass`` given) or 1 (``rmass``
    None, a branch numba compiles away); then the spheres' own terms of the moment
    (``sphere_values``, _add_sphere_terms) in a second pass."""
    _zero(total)
    _zero(moment)
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        if rmass is None:
            w = 1.0
        else:
            w = rmass[i]
        for k in range(3):
            total[b, k] += values[i, k] * w
        dx, dy, dz = _offset(x, xcmimage, prd, xcm, i, b)
        moment[b, 0] += dy * w * values[i, 2] - dz * w * values[i, 1]
        moment[b, 1] += dz * w * values[i, 0] - dx * w * values[i, 2]
        moment[b, 2] += dx * w * values[i, 1] - dy * w * values[i, 0]
    if extended:
        _add_sphere_terms(moment, atom2body, sphere, sphere_values, rmass, radius)


@ieee_kernel
def momenta(x, v, omega_atom, xcmimage, prd, rmass, radius, sphere, atom2body, extended, mass,
            xcm, vcm, angmom):
    """Centre-of-mass velocities and angular momenta about the centres of mass from the atoms
    (setup_bodies_dynamic), the spheres' spin included."""
    _sums_and_moments(x, xcmimage, prd, v, omega_atom, rmass, radius, sphere, atom2body,
                      extended, xcm, vcm, angmom)
    for b in range(mass.shape[0]):
        for k in range(3):
            vcm[b, k] /= mass[b]


@ieee_kernel
def forces_and_torques(x, f, torque_atom, xcmimage, prd, sphere, atom2body, extended, xcm, fcm,
                       torque):
    """Total force and torque about the centre of mass on each body, the spheres' own torques
    included (compute_forces_and_torques)."""
    _sums_and_moments(x, xcmimage, prd, f, torque_atom, None, None, sphere, atom2body,
                      extended, xcm, fcm, torque)


@ieee_kernel
def follow_bodies(x, v, f, omega_atom, rmass, xcmimage, prd, sphere, atom2body, extended,
                  displace, xcm, vcm, omega, ex, ey, ez, move_x, two_d, dtf, evflag, virial,
                  vatom):
    """Atoms moved with their bodies: v = vcm + omega x P displace and, with ``move_x``, x =
    P displace + xcm mapped back into the periodic box by xcmimage (set_xv; else set_v);
    spheres take the body's omega. ``two_d`` (fix rigid's 2d model) keeps v and the offset in
    the plane. With ``evflag`` ``virial`` (6) gains the step's half of the constraint virial:
    the unwrapped position before the move times the implied constraint force
    m (v_new - v_old) / dtf - f; ``vatom`` (n, 6), unless it has no rows, each atom's
    share (Fix::v_tally, fraction 1)."""
    p = np.empty(3)
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        if evflag:
            x0, x1, x2 = _unwrapped(x, xcmimage, prd, i)
            v0 = v[i, 0]
            v1 = v[i, 1]
            v2 = v[i, 2]
        space_from_body(ex[b], ey[b], ez[b], displace[i], p)
        v[i, 0] = omega[b, 1] * p[2] - omega[b, 2] * p[1] + vcm[b, 0]
        v[i, 1] = omega[b, 2] * p[0] - omega[b, 0] * p[2] + vcm[b, 1]
        v[i, 2] = omega[b, 0] * p[1] - omega[b, 1] * p[0] + vcm[b, 2]
        if two_d:
            p[2] = 0.0
            v[i, 2] = 0.0
        if move_x:
            for k in range(3):
                x[i, k] = p[k] + (xcm[b, k] - xcmimage[i, k] * prd[k])
        if evflag:
            massone = rmass[i]
            fc0 = massone * (v[i, 0] - v0) / dtf - f[i, 0]
            fc1 = massone * (v[i, 1] - v1) / dtf - f[i, 1]
            fc2 = massone * (v[i, 2] - v2) / dtf - f[i, 2]
            vr = (0.5 * x0 * fc0, 0.5 * x1 * fc1, 0.5 * x2 * fc2, 0.5 * x0 * fc1,
                  0.5 * x0 * fc2, 0.5 * x1 * fc2)
            for k in range(6):
                virial[k] += vr[k]
            if vatom.shape[0] > 0:
                for k in range(6):
                    vatom[i, k] += vr[k]
    if extended:
        for i in range(omega_atom.shape[0]):
            b = atom2body[i]
            if b < 0 or not sphere[i]:
                continue
            for k in range(3):
                omega_atom[i, k] = omega[b, k]


@ieee_kernel
def image_shift(image, atom2body, body_image, xcmimage):
    """Each body atom's image relative to its body's (FixRigid::image_shift)."""
    for i in range(image.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        for k in range(3):
            xcmimage[i, k] = image[i, k] - body_image[b, k]
