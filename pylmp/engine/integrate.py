"""Velocity-Verlet kernels of fix nve and fix nve/sphere (src/fix_nve.cpp, src/fix_nve_sphere.cpp).

Each kernel updates the atoms of one group (``mask & groupbit``) in place, with LAMMPS's
expressions term by term so the two engines agree to the last bit.
"""

from __future__ import annotations

from .jit import dense_kernel, ieee_kernel, prange, serial_variant, sqrt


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
def _sphere_kick(i, v, f, omega, torque, radius, rmass, dtf, dtfrotate):
    """Half kick of atom i: v += dtf/m f, omega += dtf/(inertia r^2 m) torque."""
    dtfm = dtf / rmass[i]
    for k in range(3):
        v[i, k] += dtfm * f[i, k]
    dtirotate = dtfrotate / (radius[i] * radius[i] * rmass[i])
    for k in range(3):
        omega[i, k] += dtirotate * torque[i, k]


# fix nve/sphere's passes update each atom's own rows only: in parallel (prange) with threads,
# the same bits at any count; the serial variants run on one thread (pylmp.engine.jit)
@dense_kernel
def nve_sphere_initial(x, v, f, omega, torque, radius, rmass, mask, groupbit, dtv, dtf,
                       inertia):
    """nve plus the half spin kick (the drift uses the kicked velocity)."""
    dtfrotate = dtf / inertia
    for i in prange(x.shape[0]):
        if mask[i] & groupbit:
            _sphere_kick(i, v, f, omega, torque, radius, rmass, dtf, dtfrotate)
            for k in range(3):
                x[i, k] += dtv * v[i, k]


@dense_kernel
def nve_sphere_final(v, f, omega, torque, radius, rmass, mask, groupbit, dtf, inertia):
    dtfrotate = dtf / inertia
    for i in prange(v.shape[0]):
        if mask[i] & groupbit:
            _sphere_kick(i, v, f, omega, torque, radius, rmass, dtf, dtfrotate)


nve_sphere_initial_serial = serial_variant(nve_sphere_initial)
nve_sphere_final_serial = serial_variant(nve_sphere_final)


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
