"""Velocity-Verlet kernels of fix nve and fix nve/sphere (src/fix_nve.cpp, src/fix_nve_sphere.cpp).

Each kernel updates the atoms of one group (``mask & groupbit``) in place, with LAMMPS's
expressions term by term so the two engines agree to the last bit.
"""

from __future__ import annotations

from .jit import ieee_kernel, sqrt


@ieee_kernel
def nve_initial(x, v, f, rmass, mask, groupbit, dtv, dtf):
    """Half kick then drift: v += dtf/m f; x += dtv v."""
    for i in range(x.shape[0]):
        if mask[i] & groupbit:
            dtfm = dtf / rmass[i]
            for k in range(3):
                v[i, k] += dtfm * f[i, k]
            for k in range(3):
                x[i, k] += dtv * v[i, k]


@ieee_kernel
def nve_final(v, f, rmass, mask, groupbit, dtf):
    """Second half kick: v += dtf/m f."""
    for i in range(v.shape[0]):
        if mask[i] & groupbit:
            dtfm = dtf / rmass[i]
            for k in range(3):
                v[i, k] += dtfm * f[i, k]


@ieee_kernel
def nve_sphere_initial(x, v, f, omega, torque, radius, rmass, mask, groupbit, dtv, dtf,
                       inertia):
    """nve plus the half spin kick omega += dtf/(inertia r^2 m) torque."""
    dtfrotate = dtf / inertia
    for i in range(x.shape[0]):
        if mask[i] & groupbit:
            dtfm = dtf / rmass[i]
            for k in range(3):
                v[i, k] += dtfm * f[i, k]
            for k in range(3):
                x[i, k] += dtv * v[i, k]
            dtirotate = dtfrotate / (radius[i] * radius[i] * rmass[i])
            for k in range(3):
                omega[i, k] += dtirotate * torque[i, k]


@ieee_kernel
def nve_sphere_final(v, f, omega, torque, radius, rmass, mask, groupbit, dtf, inertia):
    dtfrotate = dtf / inertia
    for i in range(v.shape[0]):
        if mask[i] & groupbit:
            dtfm = dtf / rmass[i]
            for k in range(3):
                v[i, k] += dtfm * f[i, k]
            dtirotate = dtfrotate / (radius[i] * radius[i] * rmass[i])
            for k in range(3):
                omega[i, k] += dtirotate * torque[i, k]


@ieee_kernel
def nve_limit_kick(v, f, rmass, selected, dtf, vlimitsq):
    """fix nve/limit's half kick with the speed capped at sqrt(vlimitsq); returns how many
    atoms were capped."""
    ncount = 0
    for i in range(v.shape[0]):
        if selected[i]:
            dtfm = dtf / rmass[i]
            for k in range(3):
                v[i, k] += dtfm * f[i, k]
            vsq = v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1] + v[i, 2] * v[i, 2]
            if vsq > vlimitsq:
                ncount += 1
                scale = sqrt(vlimitsq / vsq)
                for k in range(3):
                    v[i, k] *= scale
    return ncount


@ieee_kernel
def drift(x, v, selected, dtv):
    """x += dtv v for the selected atoms."""
    for i in range(x.shape[0]):
        if selected[i]:
            for k in range(3):
                x[i, k] += dtv * v[i, k]
