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
"""

from __future__ import annotations

import numpy as np

from .jit import kernel
from .neighbor_kernels import BIN_SMALL, _bin_distance, _excluded, _grow1, _grow2


@kernel
def _coord2bin(xi, c, dimension, boxlo, boxhi, bininv, nbin, mbinlo, mbin):
    """NBinMulti::coord2bin_multi: the bin of point xi in collection c's grid."""
    index = 0
    for d in range(2, -1, -1):
        k = 0
        if d < dimension:
            x = xi[d]
            if x >= boxhi[d]:
                k = int((x - boxhi[d]) * bininv[c, d]) + nbin[c, d]
            elif x >= boxlo[d]:
                k = min(int((x - boxlo[d]) * bininv[c, d]), nbin[c, d] - 1)
            else:
                k = int((x - boxlo[d]) * bininv[c, d]) - 1
        index = index * mbin[c, d] + (k - mbinlo[c, d])
    return index


@kernel
def _scan(xall, radius, types, mask, collection, nlocal, skin, newton, dimension, exclude,
          ex_type, ex1, ex2, boxlo, boxhi, bininv, nbin, mbinlo, mbin, binbase, binhead, bins,
          atom2bin, sfirst, stencil, same, first, jlist, touching):
    cap = jlist.shape[0]
    nc = binbase.shape[0] - 1
    n = 0
    for i in range(nlocal):
        first[i] = n
        xi = xall[i, 0]
        yi = xall[i, 1]
        zi = xall[i, 2]
        ri = radius[i]
        ti = types[i]
        mi = mask[i]
        ic = collection[i]
        ibin = atom2bin[i]
        for jc in range(nc):
            if ic == jc:
                jbin = ibin
            else:
                jbin = _coord2bin(xall[i], jc, dimension, boxlo, boxhi, bininv, nbin,
                                  mbinlo, mbin)
            s0 = sfirst[ic * nc + jc]
            for k in range(sfirst[ic * nc + jc + 1] - s0):
                j = binhead[binbase[jc] + jbin + stencil[s0 + k]]
                if newton and k == 0 and ic == jc:
                    j = bins[i]
                while j >= 0:
                    jnext = bins[j]
                    if not newton:
                        if j <= i:
                            j = jnext
                            continue
                    elif k == 0 and same[ic, jc]:
                        if ic != jc and j < i:
                            j = jnext
                            continue
                        if j >= nlocal:
                            zj = xall[j, 2]
                            if zj < zi or (zj == zi and (
                                    xall[j, 1] < yi or (xall[j, 1] == yi and xall[j, 0] < xi))):
                                j = jnext
                                continue
                    if exclude and _excluded(ti, types[j], mi, mask[j], ex_type, ex1, ex2):
                        j = jnext
                        continue
                    delx = xi - xall[j, 0]
                    dely = yi - xall[j, 1]
                    delz = zi - xall[j, 2]
                    rsq = delx * delx + dely * dely + delz * delz
                    radsum = ri + radius[j]
                    cut = radsum + skin
                    if rsq <= cut * cut:
                        if n < cap:
                            jlist[n] = j
                            touching[n] = rsq < radsum * radsum
                        n += 1
                    j = jnext
    first[nlocal] = n
    return n


@kernel
def build_half_size_multi(xall, radius, types, mask, collection, nlocal, skin, newton,
                          dimension, ex_type, ex1, ex2, boxlo, boxhi, cutghost, cutcollsq,
                          binsize_user, size_hint):
    """The half list of all pairs within radi + radj + skin in the order of LAMMPS's
    half/size/multi/newtoff (or /newton). collection[k]: the collection of row k (owned and
    ghost); cutcollsq: the collections' squared cutoffs. Returns (first, jlist, touching)
    as pylmp.engine.neighbor_kernels.build_half_size does."""
    nall = xall.shape[0]
    nc = cutcollsq.shape[0]
    first = np.zeros(nlocal + 1, np.int64)
    exclude = ex_type.shape[0] > 0 or ex1.shape[0] > 0
    if nlocal == 0:
        return first, np.empty(0, np.int64), np.empty(0, np.bool_)
    bbox = np.empty(3)
    for d in range(3):
        bbox[d] = boxhi[d] - boxlo[d]
    # NBinMulti::setup_bins: a grid per collection; neigh_modify binsize sizes the bins of
    # the collection with the smallest cutoff
    cmin = 0
    for c in range(nc):
        if cutcollsq[c, c] < cutcollsq[cmin, cmin]:
            cmin = c
    nbin = np.ones((nc, 3), np.int64)
    binsize = np.empty((nc, 3))
    bininv = np.empty((nc, 3))
    mbinlo = np.zeros((nc, 3), np.int64)
    mbin = np.ones((nc, 3), np.int64)
    binbase = np.zeros(nc + 1, np.int64)
    for c in range(nc):
        if c == cmin and binsize_user > 0.0:
            optimal = binsize_user
        else:
            optimal = 0.5 * np.sqrt(cutcollsq[c, c])
        if optimal == 0.0:
            optimal = bbox[0]
        inv = 1.0 / optimal
        for d in range(3):
            if d < dimension:
                nbin[c, d] = max(int(bbox[d] * inv), 1)
            binsize[c, d] = bbox[d] / nbin[c, d]
            bininv[c, d] = 1.0 / binsize[c, d]
            if d < dimension:
                coord = (boxlo[d] - cutghost) - BIN_SMALL * bbox[d]
                lo = int((coord - boxlo[d]) * bininv[c, d])
                if coord < boxlo[d]:
                    lo -= 1
                coord = (boxhi[d] + cutghost) + BIN_SMALL * bbox[d]
                hi = int((coord - boxlo[d]) * bininv[c, d])
                mbinlo[c, d] = lo - 1
                mbin[c, d] = (hi + 1) - mbinlo[c, d] + 1
        binbase[c + 1] = binbase[c] + mbin[c, 0] * mbin[c, 1] * mbin[c, 2] + 1
    # NBinMulti::bin_atoms: reverse order, so each bin's list runs forward, ghosts last
    binhead = np.full(binbase[nc], -1, np.int64)
    bins = np.empty(nall, np.int64)
    atom2bin = np.empty(nall, np.int64)
    for i in range(nall - 1, -1, -1):
        c = collection[i]
        b = _coord2bin(xall[i], c, dimension, boxlo, boxhi, bininv, nbin, mbinlo, mbin)
        atom2bin[i] = b
        bins[i] = binhead[binbase[c] + b]
        binhead[binbase[c] + b] = i
    # NStencil::create_setup + NStencilMulti: which collection pairs have a stencil, in
    # whose bins, half or full
    skip = np.ones((nc, nc), np.bool_)
    half = np.zeros((nc, nc), np.bool_)
    same = np.zeros((nc, nc), np.bool_)
    bincoll = np.zeros((nc, nc), np.int64)
    for a in range(nc):
        for b in range(nc):
            if newton and cutcollsq[a, a] > cutcollsq[b, b]:
                continue
            skip[a, b] = False
            bincoll[a, b] = b
            if newton and cutcollsq[a, a] == cutcollsq[b, b]:
                half[a, b] = True
                same[a, b] = True
                bincoll[a, b] = a
    total = 0
    sx = np.zeros((nc, nc, 3), np.int64)
    for a in range(nc):
        for b in range(nc):
            if skip[a, b]:
                continue
            c = bincoll[a, b]
            reach = np.sqrt(cutcollsq[a, b])
            for d in range(dimension):
                s = int(reach * bininv[c, d])
                if s * binsize[c, d] < reach:
                    s += 1
                sx[a, b, d] = s
            total += (2 * sx[a, b, 0] + 1) * (2 * sx[a, b, 1] + 1) * (2 * sx[a, b, 2] + 1) + 1
    stencil = np.empty(total, np.int64)
    sfirst = np.zeros(nc * nc + 1, np.int64)
    ns = 0
    for a in range(nc):
        for b in range(nc):
            sfirst[a * nc + b] = ns
            sfirst[a * nc + b + 1] = ns
            if skip[a, b]:
                continue
            c = bincoll[a, b]
            cutsq = cutcollsq[a, b]
            if half[a, b]:
                stencil[ns] = 0
                ns += 1
            zmin = 0 if (half[a, b] and dimension == 3) else -sx[a, b, 2]
            ymin = 0 if (half[a, b] and dimension == 2) else -sx[a, b, 1]
            for k in range(zmin, sx[a, b, 2] + 1):
                for j in range(ymin, sx[a, b, 1] + 1):
                    for i in range(-sx[a, b, 0], sx[a, b, 0] + 1):
                        if half[a, b]:
                            if dimension == 3 and not (k > 0 or j > 0 or (j == 0 and i > 0)):
                                continue
                            if dimension == 2 and not (j > 0 or (j == 0 and i > 0)):
                                continue
                        dx = _bin_distance(i, binsize[c, 0])
                        dy = _bin_distance(j, binsize[c, 1])
                        dz = _bin_distance(k, binsize[c, 2])
                        if dx * dx + dy * dy + dz * dz < cutsq:
                            stencil[ns] = (k * mbin[c, 1] + j) * mbin[c, 0] + i
                            ns += 1
            sfirst[a * nc + b + 1] = ns
    stencil = stencil[:ns].copy()
    cap = max(64, 8 * nlocal, size_hint)
    while True:
        jlist = np.empty(cap, np.int64)
        touching = np.empty(cap, np.bool_)
        n = _scan(xall, radius, types, mask, collection, nlocal, skin, newton, dimension,
                  exclude, ex_type, ex1, ex2, boxlo, boxhi, bininv, nbin, mbinlo, mbin,
                  binbase, binhead, bins, atom2bin, sfirst, stencil, same, first, jlist,
                  touching)
        if n <= cap:
            return first, jlist[:n].copy(), touching[:n].copy()
        cap = n


@kernel
def borders_multi(x, nlocal, lo, hi, prd, cutghost_row, maxneed):
    """CommBrick::borders in comm mode multi: as pylmp.engine.neighbor_kernels.borders, but an
    atom is copied when it lies within its own collection's ghost cutoff of a periodic side
    (cutghost_row[k]: that cutoff for owned row k; a ghost has its source's)."""
    cap = max(16, nlocal // 2)
    xall = np.empty((nlocal + cap, 3))
    cutall = np.empty(nlocal + cap)
    for i in range(nlocal):
        for d in range(3):
            xall[i, d] = x[i, d]
        cutall[i] = cutghost_row[i]
    src = np.empty(cap, np.int64)
    swapdim = np.empty(cap, np.int8)
    shift = np.empty(cap)
    n = nlocal
    big = 1.0e20
    for dim in range(3):
        nfirst = 0
        nlast = 0
        for ineed in range(2 * maxneed[dim]):
            lower = ineed % 2 == 0
            if lower:
                nfirst = nlast
                nlast = n
            dx = prd[dim] if lower else -prd[dim]
            for i in range(nfirst, nlast):
                if lower:
                    slablo = -big if ineed < 2 else 0.5 * (lo[dim] + hi[dim])
                    slabhi = lo[dim] + cutall[i]
                else:
                    slablo = hi[dim] - cutall[i]
                    slabhi = big if ineed < 2 else 0.5 * (lo[dim] + hi[dim])
                xi = xall[i, dim]
                if xi >= slablo and xi <= slabhi:
                    g = n - nlocal
                    if g == src.shape[0]:
                        # the buffers are full (n = nlocal + g rows): twice the room
                        newcap = 2 * src.shape[0]
                        xall = _grow2(xall, nlocal + newcap)
                        cutall = _grow1(cutall, nlocal + newcap)
                        src = _grow1(src, newcap)
                        swapdim = _grow1(swapdim, newcap)
                        shift = _grow1(shift, newcap)
                    for d in range(3):
                        xall[n, d] = xall[i, d] + (dx if d == dim else 0.0)
                    cutall[n] = cutall[i]
                    src[g] = i
                    swapdim[g] = dim
                    shift[g] = dx
                    n += 1
    ng = n - nlocal
    return xall[:n].copy(), src[:ng].copy(), swapdim[:ng].copy(), shift[:ng].copy()


@kernel
def build_half_size_multi_old(xall, radius, types, mask, nlocal, skin, newton, dimension,
                              ex_type, ex1, ex2, boxlo, boxhi, cutneighmax, cutneighmin,
                              cutneighsq, cutghost, binsize_user, size_hint):
    """The half list of neighbor style multi/old (src/npair_multi_old.cpp,
    src/nstencil_multi_old.cpp): NBinStandard's bins of half the smallest type-pair cutoff,
    one stencil per type i (the bins nearer than i's largest cutoff, each with its
    distance), and a stencil bin skipped for atom j when it is farther than the i-j cutoff.
    As LAMMPS's 2025 stencil, the distance of a bin ignores its z offset, and the own bin of
    a half stencil has distance 0."""
    nall = xall.shape[0]
    ntypes = cutneighsq.shape[0] - 1
    first = np.zeros(nlocal + 1, np.int64)
    exclude = ex_type.shape[0] > 0 or ex1.shape[0] > 0
    if nlocal == 0:
        return first, np.empty(0, np.int64), np.empty(0, np.bool_)
    bbox = np.empty(3)
    for d in range(3):
        bbox[d] = boxhi[d] - boxlo[d]
    optimal = binsize_user if binsize_user > 0.0 else 0.5 * cutneighmin
    if optimal == 0.0:
        optimal = bbox[0]
    inv = 1.0 / optimal
    nbin = np.ones((1, 3), np.int64)
    binsize = np.empty((1, 3))
    bininv = np.empty((1, 3))
    mbinlo = np.zeros((1, 3), np.int64)
    mbin = np.ones((1, 3), np.int64)
    for d in range(3):
        if d < dimension:
            nbin[0, d] = max(int(bbox[d] * inv), 1)
        binsize[0, d] = bbox[d] / nbin[0, d]
        bininv[0, d] = 1.0 / binsize[0, d]
        if d < dimension:
            coord = (boxlo[d] - cutghost) - BIN_SMALL * bbox[d]
            lo = int((coord - boxlo[d]) * bininv[0, d])
            if coord < boxlo[d]:
                lo -= 1
            coord = (boxhi[d] + cutghost) + BIN_SMALL * bbox[d]
            hi = int((coord - boxlo[d]) * bininv[0, d])
            mbinlo[0, d] = lo - 1
            mbin[0, d] = (hi + 1) - mbinlo[0, d] + 1
    binhead = np.full(mbin[0, 0] * mbin[0, 1] * mbin[0, 2] + 1, -1, np.int64)
    bins = np.empty(nall, np.int64)
    atom2bin = np.empty(nall, np.int64)
    for i in range(nall - 1, -1, -1):
        b = _coord2bin(xall[i], 0, dimension, boxlo, boxhi, bininv, nbin, mbinlo, mbin)
        atom2bin[i] = b
        bins[i] = binhead[b]
        binhead[b] = i
    sx = np.zeros(3, np.int64)
    for d in range(dimension):
        sx[d] = int(cutneighmax * bininv[0, d])
        if sx[d] * binsize[0, d] < cutneighmax:
            sx[d] += 1
    size = (2 * sx[0] + 1) * (2 * sx[1] + 1) * (2 * sx[2] + 1) + 1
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
        jlist = np.empty(cap, np.int64)
        touching = np.empty(cap, np.bool_)
        n = _scan_multi_old(xall, radius, types, mask, nlocal, skin, newton, exclude, ex_type,
                            ex1, ex2, binhead, bins, atom2bin, stencil, distsq, nstencil,
                            cutneighsq, first, jlist, touching)
        if n <= cap:
            return first, jlist[:n].copy(), touching[:n].copy()
        cap = n


@kernel
def _scan_multi_old(xall, radius, types, mask, nlocal, skin, newton, exclude, ex_type, ex1,
                    ex2, binhead, bins, atom2bin, stencil, distsq, nstencil, cutneighsq,
                    first, jlist, touching):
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
            j = binhead[ibin + stencil[ti, k]]
            if newton and k == 0:
                j = bins[i]
            while j >= 0:
                jnext = bins[j]
                if not newton:
                    if j <= i:
                        j = jnext
                        continue
                elif k == 0 and j >= nlocal:
                    zj = xall[j, 2]
                    if zj < zi or (zj == zi and (
                            xall[j, 1] < yi or (xall[j, 1] == yi and xall[j, 0] < xi))):
                        j = jnext
                        continue
                tj = types[j]
                if cutneighsq[ti, tj] < distsq[ti, k]:
                    j = jnext
                    continue
                if exclude and _excluded(ti, tj, mi, mask[j], ex_type, ex1, ex2):
                    j = jnext
                    continue
                delx = xi - xall[j, 0]
                dely = yi - xall[j, 1]
                delz = zi - xall[j, 2]
                rsq = delx * delx + dely * dely + delz * delz
                radsum = ri + radius[j]
                cut = radsum + skin
                if rsq <= cut * cut:
                    if n < cap:
                        jlist[n] = j
                        touching[n] = rsq < radsum * radsum
                    n += 1
                j = jnext
    first[nlocal] = n
    return n
