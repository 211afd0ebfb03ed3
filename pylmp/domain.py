"""Box bookkeeping between steps, in Domain/Comm's order: periodic wrap with image flags,
shrink-wrapping, and the removal of atoms that left a non-periodic boundary."""

from __future__ import annotations

import numpy as np

from .errors import LammpsError
from .system import System

SMALL = 1.0e-4   # shrink-wrap margin as a fraction of the initial box length (domain.cpp)


def set_initial_box(system: System) -> None:
    """After the box is created or read: remember the 'm' minima and the shrink margin."""
    box = system.box
    box.minlo = box.lo.copy()
    box.minhi = box.hi.copy()
    box.small = SMALL * (box.hi - box.lo)


def pbc(system: System) -> None:
    """Wrap periodic coordinates into [lo, hi) and count the crossings in image flags."""
    atoms = system.atoms
    if atoms.n == 0:
        return
    x = atoms.x
    if not np.isfinite(x).all():
        raise LammpsError("Non-numeric atom coords - simulation unstable")
    box = system.box
    for d in range(3):
        if box.boundary[d][0] != "p":
            continue
        lo, hi = box.lo[d], box.hi[d]
        prd = hi - lo
        below = x[:, d] < lo
        if below.any():
            x[below, d] += prd
            atoms.image[below, d] -= 1
        above = x[:, d] >= hi
        if above.any():
            x[above, d] -= prd
            atoms.image[above, d] += 1
            x[above, d] = np.maximum(x[above, d], lo)


def shrink_wrapped(system: System) -> bool:
    return any(side in ("s", "m") for b in system.box.boundary for side in b)


def reset_box(system: System) -> None:
    """Shrink-wrap 's' and 'm' sides to the atoms' extent ('m' never inside its minimum)."""
    atoms = system.atoms
    if atoms.n == 0 or not shrink_wrapped(system):
        return
    box = system.box
    x = atoms.x
    small = getattr(box, "small", SMALL * (box.hi - box.lo))
    for d in range(3):
        lo_kind, hi_kind = box.boundary[d]
        if lo_kind == "p":
            continue
        xmin, xmax = float(x[:, d].min()), float(x[:, d].max())
        if lo_kind == "s":
            box.lo[d] = xmin - small[d]
        elif lo_kind == "m":
            box.lo[d] = min(xmin - small[d], box.minlo[d])
        if hi_kind == "s":
            box.hi[d] = xmax + small[d]
        elif hi_kind == "m":
            box.hi[d] = max(xmax + small[d], box.minhi[d])
        if box.lo[d] > box.hi[d]:
            raise LammpsError("Illegal simulation box")


def exchange(system: System) -> None:
    """Delete atoms outside a non-periodic dimension of the box. As LAMMPS does on one rank,
    each removed atom's slot is filled by the last atom, dimension by dimension."""
    atoms = system.atoms
    box = system.box
    for d in range(3):
        if box.boundary[d][0] == "p" or atoms.n == 0:
            continue
        xd = atoms.x[:, d]
        out = (xd < box.lo[d]) | (xd >= box.hi[d])
        if not out.any():
            continue
        order = np.arange(atoms.n)
        n = atoms.n
        i = 0
        while i < n:
            if out[order[i]]:
                order[i] = order[n - 1]
                n -= 1
            else:
                i += 1
        atoms.permute(np.concatenate([order[:n], np.flatnonzero(out)]))
        atoms.n = n
