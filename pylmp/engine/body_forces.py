"""Per-atom kernels of the fixes that set or add forces on a group: gravity, freeze, enforce2d
(src/fix_gravity.cpp, src/GRANULAR/fix_freeze.cpp, src/fix_enforce2d.cpp).

Sums run over atoms in index order, as LAMMPS's loops do, so reductions agree to round-off.
"""

from __future__ import annotations

import numpy as np

from .jit import ieee_kernel


@ieee_kernel
def add_gravity(x, f, rmass, mask, groupbit, xacc, yacc, zacc):
    """f += m g for the group; returns the group's potential energy -sum m g.x."""
    egrav = 0.0
    for i in range(x.shape[0]):
        if mask[i] & groupbit:
            massone = rmass[i]
            f[i, 0] += massone * xacc
            f[i, 1] += massone * yacc
            f[i, 2] += massone * zacc
            egrav -= massone * (xacc * x[i, 0] + yacc * x[i, 1] + zacc * x[i, 2])
    return egrav


@ieee_kernel
def freeze(f, torque, mask, groupbit):
    """Zero force and torque of the group; returns the summed force before zeroing."""
    total = np.zeros(3)
    for i in range(f.shape[0]):
        if mask[i] & groupbit:
            for k in range(3):
                total[k] += f[i, k]
                f[i, k] = 0.0
                torque[i, k] = 0.0
    return total


@ieee_kernel
def enforce2d(v, f, omega, torque, mask, groupbit):
    """Zero the out-of-plane components: z of v and f, x and y of omega and torque."""
    for i in range(v.shape[0]):
        if mask[i] & groupbit:
            v[i, 2] = 0.0
            f[i, 2] = 0.0
            omega[i, 0] = 0.0
            omega[i, 1] = 0.0
            torque[i, 0] = 0.0
            torque[i, 1] = 0.0


@ieee_kernel
def set_force(f, selected, values, set_component):
    """Overwrite the chosen force components of the selected atoms; returns the summed force
    of those atoms before overwriting."""
    total = np.zeros(3)
    for i in range(f.shape[0]):
        if selected[i]:
            for k in range(3):
                total[k] += f[i, k]
            for k in range(3):
                if set_component[k]:
                    f[i, k] = values[k]
    return total


@ieee_kernel
def add_force(x, f, image, prd, selected, values, separate_terms):
    """f += values for the selected atoms; returns (potential energy -sum value.x_unwrapped,
    summed force before adding). LAMMPS sums the energy in one expression for constant forces
    and term by term for variable ones (``separate_terms``)."""
    out = np.zeros(4)
    for i in range(f.shape[0]):
        if selected[i]:
            u0 = x[i, 0] + image[i, 0] * prd[0]
            u1 = x[i, 1] + image[i, 1] * prd[1]
            u2 = x[i, 2] + image[i, 2] * prd[2]
            if separate_terms:
                out[0] -= values[0] * u0
                out[0] -= values[1] * u1
                out[0] -= values[2] * u2
            else:
                out[0] -= values[0] * u0 + values[1] * u1 + values[2] * u2
            for k in range(3):
                out[k + 1] += f[i, k]
            for k in range(3):
                f[i, k] += values[k]
    return out



@ieee_kernel
def sum_selected_force(f, selected):
    """The selected atoms' summed force and their count (fix aveforce's foriginal)."""
    total = np.zeros(4)
    for i in range(f.shape[0]):
        if selected[i]:
            for k in range(3):
                total[k] += f[i, k]
            total[3] += 1.0
    return total


@ieee_kernel
def set_mean_force(f, selected, total, extra, set_component):
    """fix aveforce: each selected atom's chosen components set to the mean of ``total``
    (sum_selected_force) plus ``extra``."""
    ncount = int(total[3])
    fave = np.empty(3)
    for k in range(3):
        fave[k] = total[k] / ncount + extra[k]
    for i in range(f.shape[0]):
        if selected[i]:
            for k in range(3):
                if set_component[k]:
                    f[i, k] = fave[k]


@ieee_kernel
def reflect(x, v, selected, dim, upper, coord):
    """fix wall/reflect: a selected atom beyond the wall at ``coord`` (below it, or above it
    for an ``upper`` wall) is mirrored back through it, its velocity component reversed."""
    for i in range(x.shape[0]):
        if selected[i]:
            if not upper:
                if x[i, dim] < coord:
                    x[i, dim] = coord + (coord - x[i, dim])
                    v[i, dim] = -v[i, dim]
            elif x[i, dim] > coord:
                x[i, dim] = coord - (x[i, dim] - coord)
                v[i, dim] = -v[i, dim]


@ieee_kernel
def tether_force(x, image, prd, f, selected, original, k, kper, use_kper, dims):
    """fix spring/self: pull each selected atom back to its original unwrapped position with
    stiffness ``k`` (or its own ``kper[i]``), only along ``dims`` (x, y, z flags); returns the
    stored energy, k |d|^2 / 2 summed in atom order."""
    energy = 0.0
    d = np.empty(3)
    for i in range(x.shape[0]):
        if selected[i]:
            ki = kper[i] if use_kper else k
            for c in range(3):
                d[c] = (x[i, c] + image[i, c] * prd[c]) - original[i, c]
                if not dims[c]:
                    d[c] = 0.0
            for c in range(3):
                f[i, c] -= ki * d[c]
            energy += ki * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
    return 0.5 * energy


@ieee_kernel
def project_force(f, selected, direction, onto_line):
    """fix lineforce (``onto_line``: keep only the force along the unit ``direction``) and
    fix planeforce (remove that component, keeping the force in the plane normal to it)."""
    for i in range(f.shape[0]):
        if selected[i]:
            dot = f[i, 0] * direction[0] + f[i, 1] * direction[1] + f[i, 2] * direction[2]
            for k in range(3):
                if onto_line:
                    f[i, k] = dot * direction[k]
                else:
                    f[i, k] -= dot * direction[k]


@ieee_kernel
def mass_weighted_force(f, rmass, adding, add_per_mass, taking, take_per_mass):
    """Forces on two groups' centers of mass shared out by mass, in one pass over the atoms
    as fix spring does: f += add_per_mass * m for the ``adding`` atoms, then
    f -= take_per_mass * m for the ``taking`` ones (an atom may be in both)."""
    for i in range(f.shape[0]):
        m = rmass[i]
        if adding[i]:
            for k in range(3):
                f[i, k] += add_per_mass[k] * m
        if taking[i]:
            for k in range(3):
                f[i, k] -= take_per_mass[k] * m
