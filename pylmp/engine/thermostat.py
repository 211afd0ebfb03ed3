"""Kernels of fix langevin (src/fix_langevin.cpp's post_force_templated without GJF, and
omega_thermostat): drag plus a uniform random force on each atom, in LAMMPS's expression
order, with the random numbers drawn beforehand in LAMMPS's order (three per atom)."""

from __future__ import annotations

import numpy as np

from .jit import ieee_kernel, sqrt


@ieee_kernel
def langevin_forces(v, f, rmass, ratio, tsqrt, selected, draws, t_period, dt, boltz,
                    mvv2e, ftm2v, gfactor, zero_zero_velocity, flangevin, zero):
    """f += -m/t_period v + sqrt(m) sqrt(gfactor boltz/t_period/dt/mvv2e) tsqrt (u - 1/2);
    ``ratio`` is each atom's scale, ``tsqrt`` its sqrt(T). With ``zero_zero_velocity`` (a
    biased temperature) a velocity component that is 0 gets no random force. The added
    forces are kept in ``flangevin`` (for tally); ``zero`` removes their random part's mean.
    Returns the random force sum (used for ``zero``)."""
    fsum = np.zeros(3)
    root = sqrt(gfactor * boltz / t_period / dt / mvv2e)
    m = 0
    count = 0
    for i in range(v.shape[0]):
        if selected[i]:
            count += 1
            gamma1 = -rmass[i] / t_period / ftm2v
            gamma2 = sqrt(rmass[i]) * root / ftm2v
            gamma1 *= 1.0 / ratio[i]
            gamma2 *= 1.0 / sqrt(ratio[i]) * tsqrt[i]
            for k in range(3):
                fran = gamma2 * (draws[m + k] - 0.5)
                fdrag = gamma1 * v[i, k]
                if zero_zero_velocity and v[i, k] == 0.0:
                    fran = 0.0
                f[i, k] += fdrag + fran
                fsum[k] += fran
                flangevin[i, k] = fdrag + fran
            m += 3
    if zero and count > 0:
        for k in range(3):
            fsum[k] /= count
        for i in range(v.shape[0]):
            if selected[i]:
                for k in range(3):
                    f[i, k] -= fsum[k]
                    flangevin[i, k] -= fsum[k]
    return fsum


@ieee_kernel
def langevin_torques(omega, torque, radius, rmass, ratio, tsqrt, selected, draws, t_period,
                     dt, boltz, mvv2e, ftm2v, inertia_factor):
    """omega_thermostat: drag and a random torque on each selected finite-size sphere, the
    prefactors scaled by 10/3 and sqrt(80) for the rotational diffusivity of spheres."""
    tendivthree = 10.0 / 3.0
    m = 0
    for i in range(omega.shape[0]):
        if selected[i] and radius[i] > 0.0:
            inertiaone = inertia_factor * radius[i] * radius[i] * rmass[i]
            gamma1 = -tendivthree * inertiaone / t_period / ftm2v
            gamma2 = sqrt(inertiaone) * sqrt(80.0 * boltz / t_period / dt / mvv2e) / ftm2v
            gamma1 *= 1.0 / ratio[i]
            gamma2 *= 1.0 / sqrt(ratio[i]) * tsqrt[i]
            for k in range(3):
                tran = gamma2 * (draws[m + k] - 0.5)
                torque[i, k] += gamma1 * omega[i, k] + tran
            m += 3


@ieee_kernel
def power(flangevin, v, selected):
    """sum over the selected atoms of flangevin . v, in atom order (the tally's energy rate)."""
    total = 0.0
    for i in range(v.shape[0]):
        if selected[i]:
            total += flangevin[i, 0] * v[i, 0] + flangevin[i, 1] * v[i, 1] + \
                flangevin[i, 2] * v[i, 2]
    return total
