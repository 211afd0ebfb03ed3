"""Kernels of the prescribed-motion and damping fixes: fix move (src/fix_move.cpp), fix viscous
(src/fix_viscous.cpp), with LAMMPS's expressions term by term so the engines agree to the bit.
"""

from __future__ import annotations

import numpy as np

from .jit import ieee_kernel, kernel

# per-component modes of fix move's initial integration
NVE = 0        # no prescription: fix nve's half kick and drift
SET = 1        # position from the origin plus a displacement, velocity set
SET_X = 2      # position from the origin plus a displacement, velocity left alone
SET_V = 3      # velocity set, position drifted with it


@kernel
def remap_near(xi, xold, prd, periodic):
    """Domain::remap_near for an orthogonal box: the periodic image of xi nearest xold."""
    for d in range(3):
        if not periodic[d]:
            continue
        period = prd[d]
        half = 0.5 * period
        if xi[d] - xold[d] > period:
            n = int((xi[d] - xold[d]) / period)
            xi[d] -= n * period
        while xi[d] - xold[d] > half:
            xi[d] -= period
        if xold[d] - xi[d] > period:
            n = int((xold[d] - xi[d]) / period)
            xi[d] += n * period
        while xold[d] - xi[d] > half:
            xi[d] += period


@ieee_kernel
def move_components(x, v, f, rmass, mask, groupbit, xorig, modes, disp, vel, dtv, dtf, prd,
                    periodic):
    """fix move linear/wiggle/variable: each component per its mode (NVE, SET, SET_X, SET_V)
    with the displacement disp[k] and velocity vel[k] of this step."""
    xold = np.empty(3)
    for i in range(x.shape[0]):
        if not (mask[i] & groupbit):
            continue
        for k in range(3):
            xold[k] = x[i, k]
        for k in range(3):
            mode = modes[k]
            if mode == SET:
                v[i, k] = vel[k]
                x[i, k] = xorig[i, k] + disp[k]
            elif mode == SET_X:
                x[i, k] = xorig[i, k] + disp[k]
            elif mode == SET_V:
                v[i, k] = vel[k]
                x[i, k] += dtv * v[i, k]
            else:
                dtfm = dtf / rmass[i]
                v[i, k] += dtfm * f[i, k]
                x[i, k] += dtv * v[i, k]
        remap_near(x[i], xold, prd, periodic)


@ieee_kernel
def move_rotate(x, v, omega, radius, mask, groupbit, xorig, point, runit, omega_rotate,
                cosine, sine, shift, vtrans, prd, periodic):
    """fix move rotate (and transrot, which adds ``shift`` to x and ``vtrans`` to v): rigid
    rotation of the original position about the axis runit through point; finite-size
    spheres spin with the rotation."""
    xold = np.empty(3)
    d = np.empty(3)
    c = np.empty(3)
    a = np.empty(3)
    b = np.empty(3)
    disp = np.empty(3)
    for i in range(x.shape[0]):
        if not (mask[i] & groupbit):
            continue
        for k in range(3):
            xold[k] = x[i, k]
            d[k] = xorig[i, k] - point[k]
        ddotr = d[0] * runit[0] + d[1] * runit[1] + d[2] * runit[2]
        for k in range(3):
            c[k] = ddotr * runit[k]
            a[k] = d[k] - c[k]
        b[0] = runit[1] * a[2] - runit[2] * a[1]
        b[1] = runit[2] * a[0] - runit[0] * a[2]
        b[2] = runit[0] * a[1] - runit[1] * a[0]
        for k in range(3):
            disp[k] = a[k] * cosine + b[k] * sine
        for k in range(3):
            x[i, k] = point[k] + c[k] + disp[k] + shift[k]
        v[i, 0] = omega_rotate * (runit[1] * disp[2] - runit[2] * disp[1]) + vtrans[0]
        v[i, 1] = omega_rotate * (runit[2] * disp[0] - runit[0] * disp[2]) + vtrans[1]
        v[i, 2] = omega_rotate * (runit[0] * disp[1] - runit[1] * disp[0]) + vtrans[2]
        if radius[i] > 0.0:
            for k in range(3):
                omega[i, k] = omega_rotate * runit[k]
        remap_near(x[i], xold, prd, periodic)


@ieee_kernel
def move_final(v, f, rmass, mask, groupbit, free):
    """fix move's second half kick on the components nothing prescribes (free[k] = dtf, else
    0: skipped)."""
    for i in range(v.shape[0]):
        if not (mask[i] & groupbit):
            continue
        for k in range(3):
            if free[k] != 0.0:
                dtfm = free[k] / rmass[i]
                v[i, k] += dtfm * f[i, k]


@kernel
def unmap(x, image, prd, out, mask, groupbit):
    """Domain::unmap into out for the group's atoms (others get 0)."""
    for i in range(x.shape[0]):
        if mask[i] & groupbit:
            for k in range(3):
                out[i, k] = x[i, k] + image[i, k] * prd[k]
        else:
            for k in range(3):
                out[i, k] = 0.0


@ieee_kernel
def viscous(v, f, mask, groupbit, gamma_of_type, atype):
    """fix viscous: f -= gamma(type) v."""
    for i in range(v.shape[0]):
        if mask[i] & groupbit:
            drag = gamma_of_type[atype[i]]
            f[i, 0] -= drag * v[i, 0]
            f[i, 1] -= drag * v[i, 1]
            f[i, 2] -= drag * v[i, 2]
