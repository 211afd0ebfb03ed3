"""Per-body kernels of fix rigid and rigid/small (src/RIGID/fix_rigid.cpp, fix_rigid_small.cpp:
principal frames, velocity-Verlet on the center of mass, Richardson iteration for the
orientation) and of fix rigid/nve and rigid/nve/small
(src/RIGID/fix_rigid_nh.cpp, fix_rigid_nh_small.cpp without thermostat or barostat: the
symplectic NO_SQUISH integrator of Miller et al., J Chem Phys 116, 8649 (2002), on the
conjugate quaternion momentum, as Kamberaj et al., J Chem Phys 122, 224114 (2005) use it).

Bodies are rows of (nbody, k) float64 arrays: masstotal, xcm, vcm, fcm, angmom, omega, torque,
quat (w, i, j, k), ex/ey/ez (space-frame principal axes), inertia (principal moments), fflag
and tflag (1.0 or 0.0 per component; rigid/small, which has no such flags, passes ones: a
factor 1.0 leaves every product's bits alone), conjqm (the nve variants' quaternion momentum).
The quaternion algebra is pylmp.engine.rigid_math's.
"""

from __future__ import annotations

import math

import numpy as np

from .jit import ieee_kernel
from .rigid_math import (
    angmom_to_omega,
    body_from_space,
    principal_frame,
    q_to_exyz,
    quat_to_mat,
    quatvec,
    richardson,
)


@ieee_kernel
def principal_frames(itensor, inertia, ex, ey, ez, quat):
    """principal_frame of every body (setup_bodies_static); returns the number of bodies
    whose Jacobi rotations did not converge."""
    failures = 0
    for b in range(itensor.shape[0]):
        failures += principal_frame(itensor[b], inertia[b], ex[b], ey[b], ez[b], quat[b])
    return failures


@ieee_kernel
def _kick(b, masstotal, vcm, fcm, fflag, dtf):
    """vcm of body b a half step: vcm += dtf / M fcm fflag."""
    dtfm = dtf / masstotal[b]
    for k in range(3):
        vcm[b, k] += dtfm * fcm[b, k] * fflag[b, k]


@ieee_kernel
def verlet_initial(masstotal, xcm, vcm, fcm, angmom, omega, torque, quat, ex, ey, ez, inertia,
                   fflag, tflag, dtv, dtf, dtq):
    """FixRigid::initial_integrate's body part: vcm and angmom a half step, xcm a full step,
    omega at the half step, the quaternion a full step by Richardson iteration, new axes."""
    for b in range(masstotal.shape[0]):
        _kick(b, masstotal, vcm, fcm, fflag, dtf)
        for k in range(3):
            xcm[b, k] += dtv * vcm[b, k]
        for k in range(3):
            angmom[b, k] += dtf * torque[b, k] * tflag[b, k]
        angmom_to_omega(angmom[b], ex[b], ey[b], ez[b], inertia[b], omega[b])
        richardson(quat[b], angmom[b], omega[b], inertia[b], dtq)
        q_to_exyz(quat[b], ex[b], ey[b], ez[b])


@ieee_kernel
def verlet_final(masstotal, vcm, fcm, angmom, omega, torque, ex, ey, ez, inertia, fflag, tflag,
                 dtf):
    """FixRigid::final_integrate's body part: vcm and angmom the second half step, omega."""
    for b in range(masstotal.shape[0]):
        _kick(b, masstotal, vcm, fcm, fflag, dtf)
        for k in range(3):
            angmom[b, k] += dtf * torque[b, k] * tflag[b, k]
        angmom_to_omega(angmom[b], ex[b], ey[b], ez[b], inertia[b], omega[b])


@ieee_kernel
def omegas(angmom, ex, ey, ez, inertia, omega):
    """omega of every body from its angular momentum (FixRigid::setup)."""
    for b in range(angmom.shape[0]):
        angmom_to_omega(angmom[b], ex[b], ey[b], ez[b], inertia[b], omega[b])


@ieee_kernel
def invquatvec(a, b, c):
    """c = inv(a) * b for a quaternion a and 4-vector b, a 3-vector (MathExtra::invquatvec)."""
    c[0] = -a[1] * b[0] + a[0] * b[1] + a[3] * b[2] - a[2] * b[3]
    c[1] = -a[2] * b[0] - a[3] * b[1] + a[0] * b[2] + a[1] * b[3]
    c[2] = -a[3] * b[0] + a[2] * b[1] - a[1] * b[2] + a[0] * b[3]


@ieee_kernel
def _permute(k, a, out):
    """out = P_k a, the signed permutation of no_squish_rotate's axis k (1, 2, 3)."""
    if k == 1:
        out[0], out[1], out[2], out[3] = -a[1], a[0], a[3], -a[2]
    elif k == 2:
        out[0], out[1], out[2], out[3] = -a[2], -a[3], a[0], a[1]
    else:
        out[0], out[1], out[2], out[3] = -a[3], a[2], -a[1], a[0]


@ieee_kernel
def no_squish_rotate(k, p, q, inertia, dt):
    """Free rotation about principal axis k (1, 2, 3) for time dt of the quaternion q and its
    conjugate momentum p (MathExtra::no_squish_rotate; a zero moment does not rotate)."""
    kp = np.empty(4)
    kq = np.empty(4)
    _permute(k, q, kq)
    _permute(k, p, kp)
    phi = p[0] * kq[0] + p[1] * kq[1] + p[2] * kq[2] + p[3] * kq[3]
    if inertia[k - 1] == 0.0:
        phi = 0.0
    else:
        phi /= 4.0 * inertia[k - 1]
    c_phi = math.cos(dt * phi)
    s_phi = math.sin(dt * phi)
    for m in range(4):
        p[m] = c_phi * p[m] + s_phi * kp[m]
    for m in range(4):
        q[m] = c_phi * q[m] + s_phi * kq[m]


@ieee_kernel
def conjugate_momenta(angmom, quat, ex, ey, ez, conjqm):
    """conjqm = 2 q (0, P^T L) (FixRigidNH::setup)."""
    mbody = np.empty(3)
    for b in range(angmom.shape[0]):
        body_from_space(ex[b], ey[b], ez[b], angmom[b], mbody)
        quatvec(quat[b], mbody, conjqm[b])
        for m in range(4):
            conjqm[b, m] *= 2.0


@ieee_kernel
def _angmom_from_conjqm(b, quat, conjqm, ex, ey, ez, inertia, angmom, omega):
    """angmom = P inv(q) conjqm / 2 and omega from it."""
    mbody = np.empty(3)
    invquatvec(quat[b], conjqm[b], mbody)
    for k in range(3):
        angmom[b, k] = ex[b, k] * mbody[0] + ey[b, k] * mbody[1] + ez[b, k] * mbody[2]
    for k in range(3):
        angmom[b, k] *= 0.5
    angmom_to_omega(angmom[b], ex[b], ey[b], ez[b], inertia[b], omega[b])


@ieee_kernel
def _kick_conjqm(b, quat, torque, tflag, ex, ey, ez, conjqm, dtf2):
    """torque *= tflag; conjqm += 2 dtf q (0, P^T torque)."""
    tbody = np.empty(3)
    fquat = np.empty(4)
    for k in range(3):
        torque[b, k] *= tflag[b, k]
    body_from_space(ex[b], ey[b], ez[b], torque[b], tbody)
    quatvec(quat[b], tbody, fquat)
    for m in range(4):
        conjqm[b, m] += dtf2 * fquat[m]


@ieee_kernel
def nve_initial(masstotal, xcm, vcm, fcm, angmom, omega, torque, quat, conjqm, ex, ey, ez,
                inertia, fflag, tflag, dtv, dtf, dtq):
    """FixRigidNH::initial_integrate without thermostat or barostat: vcm a half step, xcm a
    full step, conjqm a half kick, then the NO_SQUISH sequence 3, 2, 1, 2, 3 of free
    rotations (half, half, full, half, half steps), new axes, angmom and omega."""
    dtf2 = dtf * 2.0
    for b in range(masstotal.shape[0]):
        _kick(b, masstotal, vcm, fcm, fflag, dtf)
        for k in range(3):
            xcm[b, k] += dtv * vcm[b, k]
        _kick_conjqm(b, quat, torque, tflag, ex, ey, ez, conjqm, dtf2)
        no_squish_rotate(3, conjqm[b], quat[b], inertia[b], dtq)
        no_squish_rotate(2, conjqm[b], quat[b], inertia[b], dtq)
        no_squish_rotate(1, conjqm[b], quat[b], inertia[b], dtv)
        no_squish_rotate(2, conjqm[b], quat[b], inertia[b], dtq)
        no_squish_rotate(3, conjqm[b], quat[b], inertia[b], dtq)
        q_to_exyz(quat[b], ex[b], ey[b], ez[b])
        _angmom_from_conjqm(b, quat, conjqm, ex, ey, ez, inertia, angmom, omega)


@ieee_kernel
def nve_final(masstotal, vcm, fcm, angmom, omega, torque, quat, conjqm, ex, ey, ez, inertia,
              fflag, tflag, dtf):
    """FixRigidNH::final_integrate without thermostat or barostat: vcm and conjqm the second
    half step, angmom and omega from conjqm."""
    dtf2 = dtf * 2.0
    for b in range(masstotal.shape[0]):
        _kick(b, masstotal, vcm, fcm, fflag, dtf)
        _kick_conjqm(b, quat, torque, tflag, ex, ey, ez, conjqm, dtf2)
        _angmom_from_conjqm(b, quat, conjqm, ex, ey, ez, inertia, angmom, omega)


@ieee_kernel
def _body_spin(b, angmom, quat, inertia, rot):
    """Body b's spin in its body frame, from angmom through quat's rotation matrix (``rot``,
    3x3 scratch), 0 about an axis of zero moment (as compute_scalar and
    extract_erotational compute it)."""
    quat_to_mat(quat[b], rot)
    w0 = rot[0, 0] * angmom[b, 0] + rot[1, 0] * angmom[b, 1] + rot[2, 0] * angmom[b, 2]
    w1 = rot[0, 1] * angmom[b, 0] + rot[1, 1] * angmom[b, 1] + rot[2, 1] * angmom[b, 2]
    w2 = rot[0, 2] * angmom[b, 0] + rot[1, 2] * angmom[b, 1] + rot[2, 2] * angmom[b, 2]
    w0 = 0.0 if inertia[b, 0] == 0.0 else w0 / inertia[b, 0]
    w1 = 0.0 if inertia[b, 1] == 0.0 else w1 / inertia[b, 1]
    w2 = 0.0 if inertia[b, 2] == 0.0 else w2 / inertia[b, 2]
    return w0, w1, w2


@ieee_kernel
def body_temperature_sum(masstotal, vcm, angmom, quat, inertia, fflag, tflag):
    """FixRigid::compute_scalar before the tfactor: sum of M fflag vcm^2 and of
    tflag I wbody^2, wbody the body-frame spin from angmom through quat's rotation matrix."""
    t = 0.0
    rot = np.empty((3, 3))
    for b in range(masstotal.shape[0]):
        t += masstotal[b] * (fflag[b, 0] * vcm[b, 0] * vcm[b, 0]
                             + fflag[b, 1] * vcm[b, 1] * vcm[b, 1]
                             + fflag[b, 2] * vcm[b, 2] * vcm[b, 2])
        w0, w1, w2 = _body_spin(b, angmom, quat, inertia, rot)
        t += (tflag[b, 0] * inertia[b, 0] * w0 * w0 + tflag[b, 1] * inertia[b, 1] * w1 * w1
              + tflag[b, 2] * inertia[b, 2] * w2 * w2)
    return t


@ieee_kernel
def translational_energy(masstotal, vcm):
    """Sum of 1/2 M vcm^2 over the bodies (FixRigid::extract_ke)."""
    ke = 0.0
    for b in range(masstotal.shape[0]):
        ke += masstotal[b] * (vcm[b, 0] * vcm[b, 0] + vcm[b, 1] * vcm[b, 1]
                              + vcm[b, 2] * vcm[b, 2])
    return 0.5 * ke


@ieee_kernel
def rotational_energy(angmom, quat, inertia):
    """Sum of 1/2 I wbody^2 over the bodies, wbody the body-frame spin from angmom through
    quat's rotation matrix (FixRigid::extract_erotational)."""
    erotate = 0.0
    rot = np.empty((3, 3))
    for b in range(angmom.shape[0]):
        w0, w1, w2 = _body_spin(b, angmom, quat, inertia, rot)
        erotate += (inertia[b, 0] * w0 * w0 + inertia[b, 1] * w1 * w1
                    + inertia[b, 2] * w2 * w2)
    return 0.5 * erotate
