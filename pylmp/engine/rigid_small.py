"""Per-atom and per-body kernels of fix rigid/small (src/RIGID/fix_rigid_small.cpp).

Bodies are rows of per-body arrays (mass (nb,), xcm vcm fcm torque angmom omega inertia ex ey
ez (nb, 3), quat (nb, 4), image (nb, 3)); atoms name their body by ``atom2body`` (-1: none).
Atoms are visited in their row order and each adds into its body, as LAMMPS's loops over local
atoms do on one process, so every sum has LAMMPS's order and the results its bits.

Unwrapped coordinates are ``x + xcmimage * prd`` (Domain::unmap): ``xcmimage`` is the atom's
image relative to its body's, so a body unwraps around its in-box centre of mass.

Extended particles: ``sphere[i]`` marks atoms of a body with a radius (LAMMPS's SPHERE, OMEGA
and TORQUE eflags): they add 2/5 m r^2 to the inertia, their spin to the angular momentum and
their torque to the body's, and take the body's omega.
"""

from __future__ import annotations

import numpy as np

from .jit import ieee_kernel
from .rigid_math import (
    angmom_to_omega,
    body_from_space,
    principal_frame,
    q_to_exyz,
    richardson,
    space_from_body,
)

SINERTIA = 0.4   # moment of inertia prefactor of a sphere


@ieee_kernel
def mass_and_com(x, xcmimage, prd, rmass, atom2body, mass, xcm):
    """Body masses and centres of mass from their atoms' unwrapped coordinates."""
    nbody = mass.shape[0]
    for b in range(nbody):
        mass[b] = 0.0
        xcm[b, 0] = 0.0
        xcm[b, 1] = 0.0
        xcm[b, 2] = 0.0
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        massone = rmass[i]
        for k in range(3):
            xcm[b, k] += (x[i, k] + xcmimage[i, k] * prd[k]) * massone
        mass[b] += massone
    for b in range(nbody):
        for k in range(3):
            xcm[b, k] /= mass[b]


@ieee_kernel
def space_inertia(x, xcmimage, prd, rmass, radius, sphere, atom2body, xcm, itensor):
    """The space-frame inertia tensors (Voigt xx yy zz yz xz xy) about the centres of mass:
    point terms of every atom first, then the spheres' own 2/5 m r^2."""
    for b in range(itensor.shape[0]):
        for k in range(6):
            itensor[b, k] = 0.0
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        dx = (x[i, 0] + xcmimage[i, 0] * prd[0]) - xcm[b, 0]
        dy = (x[i, 1] + xcmimage[i, 1] * prd[1]) - xcm[b, 1]
        dz = (x[i, 2] + xcmimage[i, 2] * prd[2]) - xcm[b, 2]
        massone = rmass[i]
        itensor[b, 0] += massone * (dy * dy + dz * dz)
        itensor[b, 1] += massone * (dx * dx + dz * dz)
        itensor[b, 2] += massone * (dx * dx + dy * dy)
        itensor[b, 3] -= massone * dy * dz
        itensor[b, 4] -= massone * dx * dz
        itensor[b, 5] -= massone * dx * dy
    _sphere_inertia(rmass, radius, sphere, atom2body, itensor)


@ieee_kernel
def _sphere_inertia(rmass, radius, sphere, atom2body, itensor):
    for i in range(rmass.shape[0]):
        b = atom2body[i]
        if b < 0 or not sphere[i]:
            continue
        term = SINERTIA * rmass[i] * radius[i] * radius[i]
        itensor[b, 0] += term
        itensor[b, 1] += term
        itensor[b, 2] += term


@ieee_kernel
def principal_frames(itensor, inertia, ex, ey, ez, quat, skip):
    """principal_frame for every body not marked in ``skip``; returns the number of bodies
    whose Jacobi rotations did not converge."""
    failures = 0
    for b in range(itensor.shape[0]):
        if skip[b]:
            continue
        failures += principal_frame(itensor[b], inertia[b], ex[b], ey[b], ez[b], quat[b])
    return failures


@ieee_kernel
def body_displacements(x, xcmimage, prd, atom2body, xcm, ex, ey, ez, displace):
    """Each atom's offset from its body's centre of mass in the body frame (0 outside)."""
    delta = np.empty(3)
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            displace[i, 0] = 0.0
            displace[i, 1] = 0.0
            displace[i, 2] = 0.0
            continue
        for k in range(3):
            delta[k] = (x[i, k] + xcmimage[i, k] * prd[k]) - xcm[b, k]
        body_from_space(ex[b], ey[b], ez[b], delta, displace[i])


@ieee_kernel
def body_frame_inertia(displace, rmass, radius, sphere, atom2body, itensor):
    """The inertia tensors again, from the body-frame offsets: the diagonal must give the
    principal moments and the off-diagonal vanish (the check of setup_bodies_static)."""
    for b in range(itensor.shape[0]):
        for k in range(6):
            itensor[b, k] = 0.0
    for i in range(displace.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        massone = rmass[i]
        d0 = displace[i, 0]
        d1 = displace[i, 1]
        d2 = displace[i, 2]
        itensor[b, 0] += massone * (d1 * d1 + d2 * d2)
        itensor[b, 1] += massone * (d0 * d0 + d2 * d2)
        itensor[b, 2] += massone * (d0 * d0 + d1 * d1)
        itensor[b, 3] -= massone * d1 * d2
        itensor[b, 4] -= massone * d0 * d2
        itensor[b, 5] -= massone * d0 * d1
    _sphere_inertia(rmass, radius, sphere, atom2body, itensor)


@ieee_kernel
def momenta(x, v, omega_atom, xcmimage, prd, rmass, radius, sphere, atom2body, mass, xcm,
            vcm, angmom, skip):
    """Centre-of-mass velocities and angular momenta about the centres of mass from the atoms
    (setup_bodies_dynamic), the spheres' spin included; bodies marked in ``skip`` keep
    theirs."""
    nbody = mass.shape[0]
    sum_v = np.zeros((nbody, 3))
    sum_l = np.zeros((nbody, 3))
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        massone = rmass[i]
        sum_v[b, 0] += v[i, 0] * massone
        sum_v[b, 1] += v[i, 1] * massone
        sum_v[b, 2] += v[i, 2] * massone
        dx = (x[i, 0] + xcmimage[i, 0] * prd[0]) - xcm[b, 0]
        dy = (x[i, 1] + xcmimage[i, 1] * prd[1]) - xcm[b, 1]
        dz = (x[i, 2] + xcmimage[i, 2] * prd[2]) - xcm[b, 2]
        sum_l[b, 0] += dy * massone * v[i, 2] - dz * massone * v[i, 1]
        sum_l[b, 1] += dz * massone * v[i, 0] - dx * massone * v[i, 2]
        sum_l[b, 2] += dx * massone * v[i, 1] - dy * massone * v[i, 0]
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0 or not sphere[i]:
            continue
        radone = radius[i]
        for k in range(3):
            sum_l[b, k] += SINERTIA * rmass[i] * radone * radone * omega_atom[i, k]
    for b in range(nbody):
        if skip[b]:
            continue
        for k in range(3):
            vcm[b, k] = sum_v[b, k] / mass[b]
            angmom[b, k] = sum_l[b, k]


@ieee_kernel
def forces_and_torques(x, f, torque_atom, xcmimage, prd, sphere, atom2body, xcm, fcm,
                       torque):
    """Total force and torque about the centre of mass on each body (the spheres' own torques
    included), as setup and compute_forces_and_torques sum them."""
    for b in range(fcm.shape[0]):
        for k in range(3):
            fcm[b, k] = 0.0
            torque[b, k] = 0.0
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        fcm[b, 0] += f[i, 0]
        fcm[b, 1] += f[i, 1]
        fcm[b, 2] += f[i, 2]
        dx = (x[i, 0] + xcmimage[i, 0] * prd[0]) - xcm[b, 0]
        dy = (x[i, 1] + xcmimage[i, 1] * prd[1]) - xcm[b, 1]
        dz = (x[i, 2] + xcmimage[i, 2] * prd[2]) - xcm[b, 2]
        torque[b, 0] += dy * f[i, 2] - dz * f[i, 1]
        torque[b, 1] += dz * f[i, 0] - dx * f[i, 2]
        torque[b, 2] += dx * f[i, 1] - dy * f[i, 0]
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0 or not sphere[i]:
            continue
        torque[b, 0] += torque_atom[i, 0]
        torque[b, 1] += torque_atom[i, 1]
        torque[b, 2] += torque_atom[i, 2]


@ieee_kernel
def add_body_forces(mass, fcm, torque, langextra, gvec, langevin, gravity):
    """The thermostat's extra force and torque, then gravity on each centre of mass."""
    for b in range(mass.shape[0]):
        if langevin:
            fcm[b, 0] += langextra[b, 0]
            fcm[b, 1] += langextra[b, 1]
            fcm[b, 2] += langextra[b, 2]
            torque[b, 0] += langextra[b, 3]
            torque[b, 1] += langextra[b, 4]
            torque[b, 2] += langextra[b, 5]
        if gravity:
            massone = mass[b]
            fcm[b, 0] += gvec[0] * massone
            fcm[b, 1] += gvec[1] * massone
            fcm[b, 2] += gvec[2] * massone


@ieee_kernel
def initial_integrate(mass, xcm, vcm, fcm, angmom, torque, omega, inertia, quat, ex, ey, ez,
                      dtv, dtf, dtq):
    """Half kick of vcm and angmom, drift of xcm, Richardson update of the orientation."""
    for b in range(mass.shape[0]):
        dtfm = dtf / mass[b]
        vcm[b, 0] += dtfm * fcm[b, 0]
        vcm[b, 1] += dtfm * fcm[b, 1]
        vcm[b, 2] += dtfm * fcm[b, 2]
        xcm[b, 0] += dtv * vcm[b, 0]
        xcm[b, 1] += dtv * vcm[b, 1]
        xcm[b, 2] += dtv * vcm[b, 2]
        angmom[b, 0] += dtf * torque[b, 0]
        angmom[b, 1] += dtf * torque[b, 1]
        angmom[b, 2] += dtf * torque[b, 2]
        angmom_to_omega(angmom[b], ex[b], ey[b], ez[b], inertia[b], omega[b])
        richardson(quat[b], angmom[b], omega[b], inertia[b], dtq)
        q_to_exyz(quat[b], ex[b], ey[b], ez[b])


@ieee_kernel
def final_integrate(mass, vcm, fcm, angmom, torque, omega, inertia, ex, ey, ez, dtf):
    """Second half kick of vcm and angmom, omega from the new angmom."""
    for b in range(mass.shape[0]):
        dtfm = dtf / mass[b]
        vcm[b, 0] += dtfm * fcm[b, 0]
        vcm[b, 1] += dtfm * fcm[b, 1]
        vcm[b, 2] += dtfm * fcm[b, 2]
        angmom[b, 0] += dtf * torque[b, 0]
        angmom[b, 1] += dtf * torque[b, 1]
        angmom[b, 2] += dtf * torque[b, 2]
        angmom_to_omega(angmom[b], ex[b], ey[b], ez[b], inertia[b], omega[b])


@ieee_kernel
def angular_velocities(angmom, ex, ey, ez, inertia, omega):
    for b in range(angmom.shape[0]):
        angmom_to_omega(angmom[b], ex[b], ey[b], ez[b], inertia[b], omega[b])


@ieee_kernel
def _tally(virial, vatom, i, x0, x1, x2, fc0, fc1, fc2):
    """Fix::v_tally of one atom's half share (fraction 1) of x . f_constraint, into the
    global virial and, if ``vatom`` has rows, the atom's."""
    vr0 = 0.5 * x0 * fc0
    vr1 = 0.5 * x1 * fc1
    vr2 = 0.5 * x2 * fc2
    vr3 = 0.5 * x0 * fc1
    vr4 = 0.5 * x0 * fc2
    vr5 = 0.5 * x1 * fc2
    virial[0] += 1.0 * vr0
    virial[1] += 1.0 * vr1
    virial[2] += 1.0 * vr2
    virial[3] += 1.0 * vr3
    virial[4] += 1.0 * vr4
    virial[5] += 1.0 * vr5
    if vatom.shape[0] > 0:
        vatom[i, 0] += vr0
        vatom[i, 1] += vr1
        vatom[i, 2] += vr2
        vatom[i, 3] += vr3
        vatom[i, 4] += vr4
        vatom[i, 5] += vr5


@ieee_kernel
def set_xv(x, v, f, omega_atom, rmass, xcmimage, prd, sphere, atom2body, displace, xcm, vcm,
           omega, ex, ey, ez, dtf, evflag, virial):
    """set_xv_tally without a per-atom virial."""
    set_xv_tally(x, v, f, omega_atom, rmass, xcmimage, prd, sphere, atom2body, displace, xcm,
                 vcm, omega, ex, ey, ez, dtf, evflag, virial, np.zeros((0, 6)))


@ieee_kernel
def set_xv_tally(x, v, f, omega_atom, rmass, xcmimage, prd, sphere, atom2body, displace, xcm,
                 vcm, omega, ex, ey, ez, dtf, evflag, virial, vatom):
    """Atoms placed and moved with their bodies: x = P displace + xcm (mapped back into the
    periodic box by xcmimage), v = vcm + omega x (x - xcm); spheres take the body's omega.
    With ``evflag`` the constraint forces' virial is added to ``virial`` (and ``vatom``)."""
    d = np.empty(3)
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        xbox = xcmimage[i, 0]
        ybox = xcmimage[i, 1]
        zbox = xcmimage[i, 2]
        if evflag:
            x0 = x[i, 0] + xbox * prd[0]
            x1 = x[i, 1] + ybox * prd[1]
            x2 = x[i, 2] + zbox * prd[2]
            v0 = v[i, 0]
            v1 = v[i, 1]
            v2 = v[i, 2]
        space_from_body(ex[b], ey[b], ez[b], displace[i], d)
        x[i, 0] = d[0]
        x[i, 1] = d[1]
        x[i, 2] = d[2]
        v[i, 0] = omega[b, 1] * x[i, 2] - omega[b, 2] * x[i, 1] + vcm[b, 0]
        v[i, 1] = omega[b, 2] * x[i, 0] - omega[b, 0] * x[i, 2] + vcm[b, 1]
        v[i, 2] = omega[b, 0] * x[i, 1] - omega[b, 1] * x[i, 0] + vcm[b, 2]
        x[i, 0] += xcm[b, 0] - xbox * prd[0]
        x[i, 1] += xcm[b, 1] - ybox * prd[1]
        x[i, 2] += xcm[b, 2] - zbox * prd[2]
        if evflag:
            massone = rmass[i]
            fc0 = massone * (v[i, 0] - v0) / dtf - f[i, 0]
            fc1 = massone * (v[i, 1] - v1) / dtf - f[i, 1]
            fc2 = massone * (v[i, 2] - v2) / dtf - f[i, 2]
            _tally(virial, vatom, i, x0, x1, x2, fc0, fc1, fc2)
    _sphere_spin(omega_atom, sphere, atom2body, omega)


@ieee_kernel
def set_v(x, v, f, omega_atom, rmass, xcmimage, prd, sphere, atom2body, displace, vcm,
          omega, ex, ey, ez, dtf, evflag, virial):
    """set_v_tally without a per-atom virial."""
    set_v_tally(x, v, f, omega_atom, rmass, xcmimage, prd, sphere, atom2body, displace, vcm,
                omega, ex, ey, ez, dtf, evflag, virial, np.zeros((0, 6)))


@ieee_kernel
def set_v_tally(x, v, f, omega_atom, rmass, xcmimage, prd, sphere, atom2body, displace, vcm,
                omega, ex, ey, ez, dtf, evflag, virial, vatom):
    """Atom velocities from their bodies' (v = vcm + omega x P displace); spheres take the
    body's omega. With ``evflag`` the constraint forces' virial is added to ``virial``."""
    delta = np.empty(3)
    for i in range(x.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        space_from_body(ex[b], ey[b], ez[b], displace[i], delta)
        v0 = v[i, 0]
        v1 = v[i, 1]
        v2 = v[i, 2]
        v[i, 0] = omega[b, 1] * delta[2] - omega[b, 2] * delta[1] + vcm[b, 0]
        v[i, 1] = omega[b, 2] * delta[0] - omega[b, 0] * delta[2] + vcm[b, 1]
        v[i, 2] = omega[b, 0] * delta[1] - omega[b, 1] * delta[0] + vcm[b, 2]
        if evflag:
            massone = rmass[i]
            fc0 = massone * (v[i, 0] - v0) / dtf - f[i, 0]
            fc1 = massone * (v[i, 1] - v1) / dtf - f[i, 1]
            fc2 = massone * (v[i, 2] - v2) / dtf - f[i, 2]
            x0 = x[i, 0] + xcmimage[i, 0] * prd[0]
            x1 = x[i, 1] + xcmimage[i, 1] * prd[1]
            x2 = x[i, 2] + xcmimage[i, 2] * prd[2]
            _tally(virial, vatom, i, x0, x1, x2, fc0, fc1, fc2)
    _sphere_spin(omega_atom, sphere, atom2body, omega)


@ieee_kernel
def _sphere_spin(omega_atom, sphere, atom2body, omega):
    for i in range(omega_atom.shape[0]):
        b = atom2body[i]
        if b < 0 or not sphere[i]:
            continue
        omega_atom[i, 0] = omega[b, 0]
        omega_atom[i, 1] = omega[b, 1]
        omega_atom[i, 2] = omega[b, 2]


@ieee_kernel
def body_temperature_sum(mass, vcm, angmom, inertia, quat):
    """sum M vcm^2 + I wbody^2 over bodies (FixRigidSmall::compute_scalar before tfactor)."""
    t = 0.0
    rot = np.empty((3, 3))
    for b in range(mass.shape[0]):
        t += mass[b] * (vcm[b, 0] * vcm[b, 0] + vcm[b, 1] * vcm[b, 1] + vcm[b, 2] * vcm[b, 2])
        q = quat[b]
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
        rot[0, 0] = w2 + i2 - j2 - k2
        rot[0, 1] = twoij - twokw
        rot[0, 2] = twojw + twoik
        rot[1, 0] = twoij + twokw
        rot[1, 1] = w2 - i2 + j2 - k2
        rot[1, 2] = twojk - twoiw
        rot[2, 0] = twoik - twojw
        rot[2, 1] = twojk + twoiw
        rot[2, 2] = w2 - i2 - j2 + k2
        m = angmom[b]
        wb0 = rot[0, 0] * m[0] + rot[1, 0] * m[1] + rot[2, 0] * m[2]
        wb1 = rot[0, 1] * m[0] + rot[1, 1] * m[1] + rot[2, 1] * m[2]
        wb2 = rot[0, 2] * m[0] + rot[1, 2] * m[1] + rot[2, 2] * m[2]
        inr = inertia[b]
        wb0 = 0.0 if inr[0] == 0.0 else wb0 / inr[0]
        wb1 = 0.0 if inr[1] == 0.0 else wb1 / inr[1]
        wb2 = 0.0 if inr[2] == 0.0 else wb2 / inr[2]
        t += inr[0] * wb0 * wb0 + inr[1] * wb1 * wb1 + inr[2] * wb2 * wb2
    return t


@ieee_kernel
def image_shift(image, atom2body, body_image, xcmimage):
    """Each body atom's image relative to its body's (FixRigidSmall::image_shift)."""
    for i in range(image.shape[0]):
        b = atom2body[i]
        if b < 0:
            continue
        for k in range(3):
            xcmimage[i, k] = image[i, k] - body_image[b, k]
