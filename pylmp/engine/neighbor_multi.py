"""The half neighbor list of neighbor style multi (numba): LAMMPS's NBinMulti, NStencilMulti and
NPairMulti (src/nbin_multi.cpp, src/nstencil_multi.cpp, src/npair_multi.cpp, 2025).

Atoms are sorted into collections (by type, or by size interval); each collection has its own
bins, of half its own cutoff. Atom i looks for neighbors collection by collection, in
collection order, through the stencil of its collection and the other one: with newton on a
smaller collection looks into a larger one with a full stencil in the larger one's bins, a
larger one never looks into a smaller one, and collections of equal cutoff use a half stencil
(own bin first, then the upper half); with newton off every pair of collections uses a full
stencil in the other collection's bins and keeps j > i. The list's order decides the order
forces are summed, so it is LAMMPS's order exactly.

The grids, the binning, the stencil rows and the pair search are pylmp.engine.neighbor_kernels'
(neighbor bin is the case of one collection); comm mode multi's ghosts are its borders with a
cutoff per atom.
"""

from __future__ import annotations

import numpy as np

from .jit import kernel
from .neighbor_kernels import (
    _bin_distance,
    _excluded,
    _ghost_below,
    _scan_bins,
    _size_contact,
    bin_sort,
    grid_arrays,
    grid_setup,
    stencil_extent,
    stencil_rows,
)


@kernel
def build_half_size_multi(xall, radius, types, mask, collection, nlocal, skin, newton,
                          dimension, ex_type, ex1, ex2, boxlo, boxhi, bsublo, bsubhi,
                          cutcollsq, binsize_user, size_hint):
    """The half list of all pairs within radi + radj + skin in the order of LAMMPS's
    half/size/multi/newtoff (or /newton). collection[k]: the collection of row k (owned and
    ghost); cutcollsq: the collections' squared cutoffs; bsublo, bsubhi: the box and its
    ghosts. Returns (first, jlist, touching) as
    pylmp.engine.neighbor_kernels.build_half_size does."""
    nc = cutcollsq.shape[0]
    if nlocal == 0:
        return np.zeros(1, np.int32), np.empty(0, np.int32), np.empty(0, np.bool_)
    # NBinMulti::setup_bins: a grid per collection; neigh_modify binsize sizes the bins of
    # the collection with the smallest cutoff
    cmin = 0
    for c in range(nc):
        if cutcollsq[c, c] < cutcollsq[cmin, cmin]:
            cmin = c
    nbin, binsize, bininv, mbinlo, mbin, binbase = grid_arrays(nc)
    for c in range(nc):
        if c == cmin and binsize_user > 0.0:
            optimal = binsize_user
        else:
            optimal = 0.5 * np.sqrt(cutcollsq[c, c])
        binbase[c + 1] = binbase[c] + grid_setup(c, optimal, dimension, boxlo, boxhi, bsublo,
                                                 bsubhi, nbin, binsize, bininv, mbinlo, mbin)
    # NStencil::create_setup + NStencilMulti: which collection pairs have a stencil, in
    # whose bins, half or full: with newton on a smaller collection looks into a larger one
    # (full stencil), collections of equal cutoff use a half stencil in the first one's bins
    skip = np.ones((nc, nc), np.bool_)
    half = np.zeros((nc, nc), np.bool_)
    bincoll = np.zeros((nc, nc), np.int64)
    for a in range(nc):
        for b in range(nc):
            if newton and cutcollsq[a, a] > cutcollsq[b, b]:
                continue
            skip[a, b] = False
            bincoll[a, b] = b
            if newton and cutcollsq[a, a] == cutcollsq[b, b]:
                half[a, b] = True
                bincoll[a, b] = a
    sx = np.zeros((nc * nc, 3), np.int64)
    total = 0
    for a in range(nc):
        for b in range(nc):
            if not skip[a, b]:
                total += stencil_extent(np.sqrt(cutcollsq[a, b]), bincoll[a, b], dimension,
                                        binsize, bininv, sx[a * nc + b])
    rowoff = np.empty(total, np.int64)
    rowlen = np.empty(total, np.int64)
    rowown = np.empty(total, np.bool_)
    rowgrid = np.empty(total, np.int64)   # a row searches the bins of collection b
    rfirst = np.zeros(nc * nc + 1, np.int64)
    nrows = 0
    for a in range(nc):
        for b in range(nc):
            if not skip[a, b]:
                nrows = stencil_rows(sx[a * nc + b], bincoll[a, b], cutcollsq[a, b],
                                     half[a, b], dimension, binsize, mbin, rowoff, rowlen,
                                     rowown, nrows)
            rfirst[a * nc + b + 1] = nrows
            for r in range(rfirst[a * nc + b], nrows):
                rowgrid[r] = b
    first = np.zeros(nlocal + 1, np.int32)
    exclude = ex_type.shape[0] > 0 or ex1.shape[0] > 0
    binstart, binatoms, position, atom2bin = bin_sort(xall, collection, dimension, boxlo,
                                                      boxhi, bininv, nbin, mbinlo, mbin,
                                                      binbase)
    cap = size_hint if size_hint > 0 else max(64, 8 * nlocal)
    while True:
        jlist = np.empty(cap, np.int32)
        touching = np.empty(cap, np.bool_)
        n = _scan_bins(xall, radius, types, mask, collection, nlocal, skin, newton, dimension,
                       exclude, ex_type, ex1, ex2, boxlo, boxhi, bininv, nbin, mbinlo, mbin,
                       binbase, binstart, binatoms, position, atom2bin, rfirst, rowoff, rowlen,
                       rowown, rowgrid, first, jlist, touching)
        if n <= cap:
            return first, jlist[:n].copy(), touching[:n].copy()
        cap = n


@kernel
def build_half_size_multi_old(xall, radius, types, mask, nlocal, skin, newton, dimension,
                              ex_type, ex1, ex2, boxlo, boxhi, bsublo, bsubhi, cutneighmax,
                              cutneighmin, cutneighsq, binsize_user, size_hint):
    """The half list of neighbor style multi/old (src/npair_multi_old.cpp,
    src/nstencil_multi_old.cpp): NBinStandard's bins of half the smallest type-pair cutoff,
    one stencil per type i (the bins nearer than i's largest cutoff, each with its
    distance), and a stencil bin skipped for atom j when it is farther than the i-j cutoff.
    As LAMMPS's 2025 stencil, the distance of a bin ignores its z offset, and the own bin of
    a half stencil has distance 0."""
    ntypes = cutneighsq.shape[0] - 1
    first = np.zeros(nlocal + 1, np.int32)
    exclude = ex_type.shape[0] > 0 or ex1.shape[0] > 0
    if nlocal == 0:
        return first, np.empty(0, np.int32), np.empty(0, np.bool_)
    nbin, binsize, bininv, mbinlo, mbin, binbase = grid_arrays(1)
    optimal = binsize_user if binsize_user > 0.0 else 0.5 * cutneighmin
    binbase[1] = grid_setup(0, optimal, dimension, boxlo, boxhi, bsublo, bsubhi, nbin, binsize,
                            bininv, mbinlo, mbin)
    binstart, binatoms, position, atom2bin = bin_sort(
        xall, np.zeros(xall.shape[0], np.int64), dimension, boxlo, boxhi, bininv, nbin,
        mbinlo, mbin, binbase)
    sx = np.zeros(3, np.int64)
    size = stencil_extent(cutneighmax, 0, dimension, binsize, bininv, sx)
    size = (2 * sx[0] + 1) * (size - 1) + 1
    stencil = np.zeros((ntypes + 1, size), np.int64)
    distsq = np.zeros((ntypes + 1, size))
    nstencil = np.zeros(ntypes + 1, np.int64)
    zmin = 0 if (newton and dimension == 3) else -sx[2]
    ymin = 0 if (newton and dimension == 2) else -sx[1]
    for t in range(1, ntypes + 1):
        typesq = 0.0
        for u in range(1, ntypes + 1):
            typesq = max(typesq, cutneighsq[t, u])
        n = 0
        if newton:
            n = 1   # the own bin, at distance 0
        for k in range(zmin, sx[2] + 1):
            for j in range(ymin, sx[1] + 1):
                for i in range(-sx[0], sx[0] + 1):
                    if newton:
                        if dimension == 3 and not (k > 0 or j > 0 or (j == 0 and i > 0)):
                            continue
                        if dimension == 2 and not (j > 0 or (j == 0 and i > 0)):
                            continue
                    dx = _bin_distance(i, binsize[0, 0])
                    dy = _bin_distance(j, binsize[0, 1])
                    rsq = dx * dx + dy * dy
                    if rsq < typesq:
                        distsq[t, n] = rsq
                        stencil[t, n] = (k * mbin[0, 1] + j) * mbin[0, 0] + i
                        n += 1
        nstencil[t] = n
    cap = max(64, 8 * nlocal, size_hint)
    while True:
        jlist = np.empty(cap, np.int32)
        touching = np.empty(cap, np.bool_)
        n = _scan_multi_old(xall, radius, types, mask, nlocal, skin, newton, exclude, ex_type,
                            ex1, ex2, binstart, binatoms, position, atom2bin, stencil, distsq,
                            nstencil, cutneighsq, first, jlist, touching)
        if n <= cap:
            return first, jlist[:n].copy(), touching[:n].copy()
        cap = n


@kernel
def _scan_multi_old(xall, radius, types, mask, nlocal, skin, newton, exclude, ex_type, ex1,
                    ex2, binstart, binatoms, position, atom2bin, stencil, distsq, nstencil,
                    cutneighsq, first, jlist, touching):
    """The pair search of build_half_size_multi_old (as neighbor_kernels._scan_bins, a bin
    at a time: each has its own distance)."""
    cap = jlist.shape[0]
    n = 0
    for i in range(nlocal):
        first[i] = n
        xi = xall[i, 0]
        yi = xall[i, 1]
        zi = xall[i, 2]
        ri = radius[i]
        ti = types[i]
        mi = mask[i]
        ibin = atom2bin[i]
        for k in range(nstencil[ti]):
            b = ibin + stencil[ti, k]
            own = newton and k == 0
            for p in range(position[i] + 1 if own else binstart[b], binstart[b + 1]):
                j = binatoms[p]
                if not newton:
                    if j <= i:
                        continue
                elif own and j >= nlocal and _ghost_below(xall[j, 0], xall[j, 1], xall[j, 2],
                                                          xi, yi, zi):
                    continue
                tj = types[j]
                if cutneighsq[ti, tj] < distsq[ti, k] or (
                        exclude and _excluded(ti, tj, mi, mask[j], ex_type, ex1, ex2)):
                    continue
                found = _size_contact(xi - xall[j, 0], yi - xall[j, 1], zi - xall[j, 2],
                                      ri + radius[j], skin)
                if found:
                    if n < cap:
                        jlist[n] = j
                        touching[n] = found == 2
                    n += 1
    first[nlocal] = n
    return n
