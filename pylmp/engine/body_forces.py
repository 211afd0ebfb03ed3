"""Per-atom kernels of the fixes that set or add forces on a group: gravity, freeze, enforce2d
(src/fix_gravity.cpp, src/GRANULAR/fix_freeze.cpp, src/fix_enforce2d.cpp).

Sums run over atoms in index order, as LAMMPS's loops do, so reductions agree to round-off.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy")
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


@njit(cache=True, error_model="numpy")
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


@njit(cache=True, error_model="numpy")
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


@njit(cache=True, error_model="numpy")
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
