"""Box bookkeeping between steps, in Domain/Comm/Atom's order: periodic wrap with image flags,
shrink-wrapping, the removal of atoms that left a non-periodic boundary, and the spatial sort
of atoms (Atom::sort) that fixes the order pair forces are summed in.

A triclinic box does this work in lamda coordinates (src/domain.cpp x2lamda/lamda2x with
h and h_inv): inside the Verlet loop the owned atoms go to lamda coordinates before pbc and
come back after the sort (the ghosts borders makes use the lamda coordinates kept then);
commands outside the loop convert around their sequence once (``lamda_frame``), so every
position takes exactly the rounding LAMMPS's round trips give it."""

from __future__ import annotations

import functools
import math
from contextlib import contextmanager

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


def _in_lamda_frame(operation):
    """For pbc and exchange, which work on a triclinic box's lamda coordinates: inside the
    Verlet loop the atoms are there already (``box.in_lamda``); anywhere else they go there and
    back around the call (lamda_frame), as LAMMPS's callers convert around it."""
    @functools.wraps(operation)
    def in_frame(system: System) -> None:
        with lamda_frame(system):
            operation(system)
    return in_frame


@_in_lamda_frame
def pbc(system: System) -> None:
    """Wrap periodic coordinates into [lo, hi) and count the crossings in image flags; a
    triclinic box wraps in lamda coordinates (Domain::pbc with boxlo/hi_lamda 0 and 1)."""
    box = system.box
    atoms = system.atoms
    if atoms.n == 0:
        return
    x = atoms.x
    if not np.isfinite(x).all():
        raise LammpsError("Non-numeric atom coords - simulation unstable")
    deforming = (atoms.mask & box.deform_groupbit) != 0 if box.deform_vremap else None
    for d in range(3):
        if box.boundary[d][0] != "p":
            continue
        if box.triclinic:
            lo, hi, prd = 0.0, 1.0, 1.0
        else:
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
    if box.triclinic:
        _reset_box_triclinic(system)
        return
    x = atoms.x
    small = getattr(box, "small", SMALL * (box.hi - box.lo))
    for d in range(3):
        if box.boundary[d][0] == "p":
            continue
        _shrink_wrap(box, d, float(x[:, d].min()), float(x[:, d].max()), small[d])


def _shrink_wrap(box, d: int, lo: float, hi: float, small: float) -> None:
    """Domain::reset_box for dimension d whose atoms span lo..hi: an s side sits ``small``
    beyond them, an m side as well but no nearer than the box's initial extent."""
    lo_kind, hi_kind = box.boundary[d]
    if lo_kind == "s":
        box.lo[d] = lo - small
    elif lo_kind == "m":
        box.lo[d] = min(lo - small, box.minlo[d])
    if hi_kind == "s":
        box.hi[d] = hi + small
    elif hi_kind == "m":
        box.hi[d] = max(hi + small, box.minhi[d])
    if box.lo[d] > box.hi[d]:
        raise LammpsError("Illegal simulation box")


def _reset_box_triclinic(system: System) -> None:
    """Domain::reset_box for a triclinic box: the atoms' extent in lamda coordinates, each
    shrink-wrapped side set from that extent converted to box coordinates along its own axis;
    the tilts stay. The atoms (in lamda coordinates if inside the Verlet loop) go to box
    coordinates and back into the new box's lamda coordinates, wrapped again."""
    box = system.box
    atoms = system.atoms
    inside = box.in_lamda
    if not inside:
        to_lamda(system)
    lamda = atoms.x
    small = getattr(box, "small", SMALL * (box.hi - box.lo))
    extent_lo = lamda.min(axis=0)
    extent_hi = lamda.max(axis=0)
    from_lamda(system)
    for d in range(3):
        if box.boundary[d][0] == "p":
            continue
        point = np.zeros((2, 3))
        point[0, d] = extent_lo[d]
        point[1, d] = extent_hi[d]
        lo, hi = lamda2x_box(point, box)[:, d]
        _shrink_wrap(box, d, lo, hi, small[d])
    to_lamda(system)
    pbc(system)
    if not inside:
        from_lamda(system)
        box.lamda_owned = None


@_in_lamda_frame
def exchange(system: System) -> None:
    """Delete atoms outside the box, as LAMMPS does on one rank: past a non-periodic side, or
    still outside a periodic dimension after one wrap (moved more than a box length). Each
    removed atom's slot is filled by the last atom, dimension by dimension."""
    atoms = system.atoms
    box = system.box
    lo, hi = (np.zeros(3), np.ones(3)) if box.triclinic else (box.lo, box.hi)
    for d in range(3):
        if atoms.n == 0:
            break
        xd = atoms.x[:, d]
        out = (xd < lo[d]) | (xd >= hi[d])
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
        # triclinic: the bins span the tilted box's bounding box (Atom::setup_sort_bins)
        self.lo = box.bound_lo
        extent = box.bound_hi - self.lo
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
    # a triclinic box bins box coordinates: from lamda and back, as Atom::sort converts
    lamda = system.box.in_lamda
    if lamda:
        atoms.x[:] = lamda2x_box(atoms.x, system.box)
    order = _sort_order(atoms.x, bins.lo, bins.bininv, bins.counts)
    atoms.permute(order)
    if lamda:
        atoms.x[:] = x2lamda_box(atoms.x, system.box)


@kernel
def _sort_order(x, lo, bininv, counts):
    """Atom::sort's order: atoms by bin, in index order within a bin (a counting sort: stable,
    so the same order as a stable argsort of the bin indices)."""
    n = x.shape[0]
    ibin = np.empty(n, dtype=np.int64)
    for i in range(n):
        c0 = min(max(int((x[i, 0] - lo[0]) * bininv[0]), 0), counts[0] - 1)
        c1 = min(max(int((x[i, 1] - lo[1]) * bininv[1]), 0), counts[1] - 1)
        c2 = min(max(int((x[i, 2] - lo[2]) * bininv[2]), 0), counts[2] - 1)
        ibin[i] = (c2 * counts[1] + c1) * counts[0] + c0
    nbins = counts[0] * counts[1] * counts[2]
    start = np.zeros(nbins + 1, dtype=np.int64)
    for i in range(n):
        start[ibin[i] + 1] += 1
    for b in range(nbins):
        start[b + 1] += start[b]
    order = np.empty(n, dtype=np.int64)
    for i in range(n):
        order[start[ibin[i]]] = i
        start[ibin[i]] += 1
    return order


def remap_all(system: System) -> None:
    """Domain::remap of every atom (see remap_coords)."""
    remap_coords(system.atoms.x, system.atoms.image, system.box)


def remap_coords(x: np.ndarray, image: np.ndarray, box) -> None:
    """Domain::remap of each row of x (n, 3) in place: periodic coordinates wrapped into
    [lo, hi) one period at a time, however far they are, the crossings counted in ``image``.
    A triclinic box wraps lamda coordinates in [0, 1) and converts every row back."""
    if box.triclinic:
        lamda = x2lamda_box(x, box)
        _remap(lamda, image, np.zeros(3), np.ones(3), box.periodic.astype(np.bool_))
        x[:] = lamda2x_box(lamda, box)
        return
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


def x2lamda_box(x: np.ndarray, box) -> np.ndarray:
    """Domain::x2lamda of rows of x for a triclinic box (h_inv as set_global_box sets it)."""
    h_inv = box.h_inv
    delta = x - box.lo
    lamda = np.empty_like(delta)
    lamda[:, 0] = h_inv[0] * delta[:, 0] + h_inv[5] * delta[:, 1] + h_inv[4] * delta[:, 2]
    lamda[:, 1] = h_inv[1] * delta[:, 1] + h_inv[3] * delta[:, 2]
    lamda[:, 2] = h_inv[2] * delta[:, 2]
    return lamda


def lamda2x_box(lamda: np.ndarray, box) -> np.ndarray:
    """Domain::lamda2x of rows of lamda for a triclinic box."""
    h = box.h
    lo = box.lo
    x = np.empty_like(lamda)
    x[:, 0] = h[0] * lamda[:, 0] + h[5] * lamda[:, 1] + h[4] * lamda[:, 2] + lo[0]
    x[:, 1] = h[1] * lamda[:, 1] + h[3] * lamda[:, 2] + lo[1]
    x[:, 2] = h[2] * lamda[:, 2] + lo[2]
    return x


def to_lamda(system: System) -> None:
    """Domain::x2lamda(nlocal) of a triclinic box: the owned atoms into lamda coordinates
    (where pbc, reset_box, exchange, sort and borders work on them)."""
    box = system.box
    atoms = system.atoms
    if atoms.n:
        atoms.x[:] = x2lamda_box(atoms.x, box)
    box.in_lamda = True


def from_lamda(system: System) -> None:
    """Domain::lamda2x(nlocal): back to box coordinates. The lamda coordinates are kept for
    the ghosts that the next neighbor build makes (CommBrick::borders works in lamda
    coordinates before LAMMPS converts owned and ghost atoms back)."""
    box = system.box
    atoms = system.atoms
    box.lamda_owned = atoms.x.copy()
    if atoms.n:
        atoms.x[:] = lamda2x_box(box.lamda_owned, box)
    box.in_lamda = False


def lamda_of_owned(system: System) -> np.ndarray:
    """The owned atoms' lamda coordinates for borders: those from_lamda kept if the atoms
    have not changed since, else converted now."""
    box = system.box
    atoms = system.atoms
    lamda = box.lamda_owned
    box.lamda_owned = None
    if lamda is not None and lamda.shape == atoms.x.shape:
        return lamda
    return x2lamda_box(atoms.x, box)


def box_corners(box) -> np.ndarray:
    """Domain::box_corners: the 8 corners of the box in LAMMPS's order."""
    lamda = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 0, 1], [1, 0, 1],
                      [0, 1, 1], [1, 1, 1]], dtype=np.float64)
    return lamda2x_box(lamda, box)


def bbox(box, lo, hi) -> tuple[np.ndarray, np.ndarray]:
    """Domain::bbox: the bounding box in box coordinates of the lamda box lo..hi."""
    corners = np.array([[lo[0], lo[1], lo[2]], [hi[0], lo[1], lo[2]], [lo[0], hi[1], lo[2]],
                        [hi[0], hi[1], lo[2]], [lo[0], lo[1], hi[2]], [hi[0], lo[1], hi[2]],
                        [lo[0], hi[1], hi[2]], [hi[0], hi[1], hi[2]]])
    x = lamda2x_box(corners, box)
    return x.min(axis=0), x.max(axis=0)


def cutghost_lamda(box, cut: float) -> np.ndarray:
    """CommBrick::setup for a triclinic box: the ghost cutoff per dimension in lamda units
    (cut times the lengths of h_inv's rows)."""
    h_inv = box.h_inv
    length0 = math.sqrt(h_inv[0] * h_inv[0] + h_inv[5] * h_inv[5] + h_inv[4] * h_inv[4])
    length1 = math.sqrt(h_inv[1] * h_inv[1] + h_inv[3] * h_inv[3])
    length2 = h_inv[2]
    return np.array([cut * length0, cut * length1, cut * length2])


def lamda_rows(x: np.ndarray, box) -> np.ndarray:
    """Domain::x2lamda of rows of x in either kind of box."""
    if box.triclinic:
        return x2lamda_box(x, box)
    return x2lamda(x, box.lo, box.prd)


def box_rows(lamda: np.ndarray, box) -> np.ndarray:
    """Domain::lamda2x of rows of lamda in either kind of box."""
    if box.triclinic:
        return lamda2x_box(lamda, box)
    return lamda2x(lamda, box.lo, box.prd)


@contextmanager
def lamda_frame(system: System):
    """A triclinic box's atoms in lamda coordinates for the commands in the block (pbc,
    reset_box, exchange then work there), converted back once at its end, as LAMMPS's
    commands convert around such a sequence; nothing for an orthogonal box."""
    box = system.box
    if not box.triclinic or box.in_lamda:
        yield
        return
    to_lamda(system)
    try:
        yield
    finally:
        from_lamda(system)
        box.lamda_owned = None


def unmap_triclinic(x: np.ndarray, image: np.ndarray, box) -> np.ndarray:
    """Domain::unmap of rows of x in a triclinic box: x + h * image."""
    h = box.h
    im = image.astype(np.float64)
    out = np.empty_like(x)
    out[:, 0] = x[:, 0] + h[0] * im[:, 0] + h[5] * im[:, 1] + h[4] * im[:, 2]
    out[:, 1] = x[:, 1] + h[1] * im[:, 1] + h[3] * im[:, 2]
    out[:, 2] = x[:, 2] + h[2] * im[:, 2]
    return out


def unwrap_operands(system: System):
    """(x, image as floats, prd) for the kernels that unwrap as x + image * prd: for a
    triclinic box the coordinates come already unwrapped by Domain::unmap's tilted form and
    the images are zero (adding 0.0 leaves every value as LAMMPS computes it)."""
    atoms = system.atoms
    box = system.box
    if box.triclinic:
        return (unmap_triclinic(atoms.x, atoms.image, box), np.zeros((atoms.n, 3)),
                box.prd)
    return atoms.x, atoms.image.astype(np.float64), box.prd
