"""Box bookkeeping between steps, in Domain/Comm/Atom's order: periodic wrap with image flags,
shrink-wrapping, the removal of atoms that left a non-periodic boundary, and the spatial sort
of atoms (Atom::sort) that fixes the order pair forces are summed in."""

from __future__ import annotations

import numpy as np

from .engine.jit import kernel
from .errors import LammpsError
from .system import System

SMALL = 1.0e-4   # shrink-wrap margin as a fraction of the initial box length (domain.cpp)


def set_initial_box(system: System, expand: bool = True) -> None:
    """After the box is created or read (Domain::set_initial_box): the shrink margin, the 'm'
    minima, and with ``expand`` the 's' sides pushed out by the margin."""
    box = system.box
    box.small = SMALL * (box.hi - box.lo)
    if not expand:
        return
    for d in range(3):
        for side in (0, 1):
            kind = box.boundary[d][side]
            if kind == "s":
                if side == 0:
                    box.lo[d] -= box.small[d]
                else:
                    box.hi[d] += box.small[d]
            elif kind == "m":
                if side == 0:
                    box.minlo[d] = box.lo[d]
                else:
                    box.minhi[d] = box.hi[d]


def pbc(system: System) -> None:
    """Wrap periodic coordinates into [lo, hi) and count the crossings in image flags."""
    atoms = system.atoms
    if atoms.n == 0:
        return
    x = atoms.x
    if not np.isfinite(x).all():
        raise LammpsError("Non-numeric atom coords - simulation unstable")
    box = system.box
    deforming = (atoms.mask & box.deform_groupbit) != 0 if box.deform_vremap else None
    for d in range(3):
        if box.boundary[d][0] != "p":
            continue
        lo, hi = box.lo[d], box.hi[d]
        prd = hi - lo
        below = x[:, d] < lo
        if below.any():
            x[below, d] += prd
            atoms.image[below, d] -= 1
            if deforming is not None:
                _remap_velocity(atoms.v, below & deforming, box.h_rate, d, 1.0)
        above = x[:, d] >= hi
        if above.any():
            x[above, d] -= prd
            atoms.image[above, d] += 1
            x[above, d] = np.maximum(x[above, d], lo)
            if deforming is not None:
                _remap_velocity(atoms.v, above & deforming, box.h_rate, d, -1.0)


# the h_rate components a crossing in each dimension adds to vx, vy, vz (Domain::pbc)
_VREMAP = {0: ((0, 0),), 1: ((0, 5), (1, 1)), 2: ((0, 4), (1, 3), (2, 2))}


def _remap_velocity(v: np.ndarray, rows: np.ndarray, rate: np.ndarray, d: int,
                    sign: float) -> None:
    """fix deform remap v: an atom crossing a periodic boundary of dimension d takes the box's
    velocity difference, component by component in LAMMPS's order."""
    for component, k in _VREMAP[d]:
        if sign > 0:
            v[rows, component] += rate[k]
        else:
            v[rows, component] -= rate[k]


def shrink_wrapped(system: System) -> bool:
    return any(side in ("s", "m") for b in system.box.boundary for side in b)


def box_changes(system: System) -> bool:
    """Domain::box_change: the box may change size during a run, by shrink-wrapping or by a
    fix that deforms it."""
    return shrink_wrapped(system) or any(fix.box_change for fix in system.fixes)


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
    """Delete atoms outside the box, as LAMMPS does on one rank: past a non-periodic side, or
    still outside a periodic dimension after one wrap (moved more than a box length). Each
    removed atom's slot is filled by the last atom, dimension by dimension."""
    atoms = system.atoms
    box = system.box
    for d in range(3):
        if atoms.n == 0:
            break
        xd = atoms.x[:, d]
        out = (xd < box.lo[d]) | (xd >= box.hi[d])
        if not out.any():
            continue
        order, n = _exchange_order(out)
        atoms.permute(np.concatenate([order[:n], np.flatnonzero(out)]))
        system.natoms_lost += atoms.n - n
        atoms.n = n
    if atoms.first_group is not None:
        first_reorder(system)


def check_first_group(system: System) -> None:
    name = system.atoms.first_group
    if name is not None and system.groups.find(name) < 0:
        raise LammpsError(f"Could not find atom_modify first group ID {name}")


def first_reorder(system: System) -> None:
    """Atom::first_reorder: each atom of the first group found past the front block swaps
    places with the first atom not in the group."""
    atoms = system.atoms
    inside = (atoms.mask & system.groups.bit(atoms.first_group)) != 0
    atoms.permute(_first_order(inside))


@kernel
def _first_order(inside):
    n = inside.shape[0]
    order = np.arange(n)
    member = inside.copy()
    nfirst = 0
    while nfirst < n and member[nfirst]:
        nfirst += 1
    for i in range(n):
        if member[i] and i > nfirst:
            order[i], order[nfirst] = order[nfirst], order[i]
            member[i], member[nfirst] = member[nfirst], member[i]
            while nfirst < n and member[nfirst]:
                nfirst += 1
    return order


@kernel
def _exchange_order(out):
    """Comm::exchange's compaction: each atom found outside is replaced by the current last
    atom (checked in turn); the kept rows in their new order and how many there are."""
    order = np.arange(out.shape[0])
    n = out.shape[0]
    i = 0
    while i < n:
        if out[order[i]]:
            order[i] = order[n - 1]
            n -= 1
        else:
            i += 1
    return order, n


class SortBins:
    """Atom::setup_sort_bins: bins of half the neighbor cutoff (or atom_modify sort's size)
    over the box, one bin deep in z for 2d."""

    def __init__(self, system: System, binsize: float):
        box = system.box
        self.lo = box.lo.copy()
        extent = box.hi - box.lo
        bininv = 1.0 / binsize
        counts = [int(extent[d] * bininv) for d in range(3)]
        if system.dimension == 2:
            counts[2] = 1
        self.counts = np.array([max(c, 1) for c in counts], dtype=np.int64)
        self.bininv = np.array([self.counts[d] / extent[d] for d in range(3)])
        self.nbins = int(self.counts.prod())


def sort_binsize(system: System, cutneighmax: float) -> float:
    """The sort bin size; 0 disables sorting (LAMMPS warns at setup)."""
    atoms = system.atoms
    if atoms.sort_binsize > 0.0:
        return atoms.sort_binsize
    return 0.5 * cutneighmax if cutneighmax > 0.0 else 0.0


def setup_sort(lmp, cutneighmax: float) -> None:
    """Atom::setup at the start of a run: with no cutoff to size bins by, sorting stops."""
    atoms = lmp.system.atoms
    if atoms.sortfreq > 0 and sort_binsize(lmp.system, cutneighmax) == 0.0:
        atoms.sortfreq = 0
        lmp.out.warning("No pairwise cutoff or binsize set. Atom sorting therefore disabled.")


def sort_atoms(system: System, cutneighmax: float) -> None:
    """Atom::sort: reorder the atoms bin by bin (x fastest, then y, then z), keeping their
    order within a bin; the next sort is at the next multiple of the sort frequency."""
    atoms = system.atoms
    freq = atoms.sortfreq
    atoms.nextsort = (system.ntimestep // freq) * freq + freq
    bins = SortBins(system, sort_binsize(system, cutneighmax))
    if bins.nbins == 1 or atoms.n == 0:
        return
    order = _sort_order(atoms.x, bins.lo, bins.bininv, bins.counts)
    atoms.permute(order)


@kernel
def _sort_order(x, lo, bininv, counts):
    n = x.shape[0]
    ibin = np.empty(n, dtype=np.int64)
    for i in range(n):
        cell = np.empty(3, dtype=np.int64)
        for d in range(3):
            c = int((x[i, d] - lo[d]) * bininv[d])
            cell[d] = min(max(c, 0), counts[d] - 1)
        ibin[i] = (cell[2] * counts[1] + cell[1]) * counts[0] + cell[0]
    return np.argsort(ibin, kind="mergesort")


def remap_all(system: System) -> None:
    """Domain::remap of every atom (see remap_coords)."""
    remap_coords(system.atoms.x, system.atoms.image, system.box)


def remap_coords(x: np.ndarray, image: np.ndarray, box) -> None:
    """Domain::remap of each row of x (n, 3) in place: periodic coordinates wrapped into
    [lo, hi) one period at a time, however far they are, the crossings counted in ``image``."""
    _remap(x, image, box.lo.copy(), box.hi.copy(), box.periodic.astype(np.bool_))


@kernel
def _remap(x, image, lo, hi, periodic):
    for i in range(x.shape[0]):
        for d in range(3):
            if not periodic[d]:
                continue
            prd = hi[d] - lo[d]
            while x[i, d] < lo[d]:
                x[i, d] += prd
                image[i, d] -= 1
            while x[i, d] >= hi[d]:
                x[i, d] -= prd
                image[i, d] += 1
            x[i, d] = max(x[i, d], lo[d])


def x2lamda(x: np.ndarray, lo: np.ndarray, prd: np.ndarray) -> np.ndarray:
    """Domain::x2lamda of rows of x for an orthogonal box lo + prd, with LAMMPS's zero tilt
    terms (they set the signs of zeros): h_inv[3] and h_inv[5] are -0.0, h_inv[4] is 0.0."""
    delta = x - lo
    lamda = np.empty_like(delta)
    lamda[:, 0] = (1.0 / prd[0]) * delta[:, 0] + -0.0 * delta[:, 1] + 0.0 * delta[:, 2]
    lamda[:, 1] = (1.0 / prd[1]) * delta[:, 1] + -0.0 * delta[:, 2]
    lamda[:, 2] = (1.0 / prd[2]) * delta[:, 2]
    return lamda


def lamda2x(lamda: np.ndarray, lo: np.ndarray, prd: np.ndarray) -> np.ndarray:
    """Domain::lamda2x of rows of lamda for an orthogonal box lo + prd (zero tilts)."""
    x = np.empty_like(lamda)
    x[:, 0] = prd[0] * lamda[:, 0] + 0.0 * lamda[:, 1] + 0.0 * lamda[:, 2] + lo[0]
    x[:, 1] = prd[1] * lamda[:, 1] + 0.0 * lamda[:, 2] + lo[1]
    x[:, 2] = prd[2] * lamda[:, 2] + lo[2]
    return x
