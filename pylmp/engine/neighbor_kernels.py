"""Ghost atoms and half neighbor lists with size-aware cutoffs (numba).

Periodic images are explicit ghost atoms made exactly as LAMMPS's CommBrick::borders makes them
on one rank: dimension by dimension, atoms within the ghost cutoff of a periodic side are copied
with the box length added (x + prd or x - prd, the same floating-point operation LAMMPS does),
and ghosts of earlier dimensions are copied again, so corner images exist and small boxes get
several images. Each step ``forward`` refreshes ghost positions and velocities from their
sources in creation order, as CommBrick::forward_comm does; ``reverse`` adds ghost forces back
to their sources in reverse order (newton on).

The half list holds pair (i, j) once per owned i: for newton off every owned-ghost pair is held
by both owners (as LAMMPS's half/size/bin/newtoff), for newton on once (half/size/bin/newton).
A pair is listed when rsq <= (radi + radj + skin)^2 (npair_bin.cpp and npair_nsq.cpp with
SIZE), in LAMMPS's order (its bins and stencils, or index order for nsq), so forces are summed
in LAMMPS's order; the list also records whether the pair touched (rsq < radsum^2) when built,
LAMMPS's history bit. The shear history of a pair moves from list to list by atom IDs
(FixNeighHistory), and compute pair/local selects its pairs here too.
"""

from __future__ import annotations

import numpy as np

from .jit import kernel

BIG = 1.0e20


@kernel
def _grow2(a, n):
    b = np.empty((n, a.shape[1]), a.dtype)
    for i in range(a.shape[0]):
        for k in range(a.shape[1]):
            b[i, k] = a[i, k]
    return b


@kernel
def _grow1(a, n):
    b = np.empty(n, a.dtype)
    for i in range(a.shape[0]):
        b[i] = a[i]
    return b


NO_ROW_CUTS = np.zeros(0)   # borders' cutrow when one ghost cutoff serves every atom


@kernel
def borders(x, nlocal, lo, hi, prd, cutghost, cutrow, maxneed):
    """Ghost atoms of the first nlocal rows of x.

    maxneed[d] = swaps per direction in dimension d (0 for non-periodic dims and z in 2d);
    cutghost[d] the ghost cutoff in dimension d (all equal for an orthogonal box; a triclinic
    box makes its ghosts in lamda coordinates, lo 0, hi 1, prd 1, with cutoffs per dimension).
    cutrow: empty, or (comm mode multi) each owned row's own ghost cutoff, its collection's,
    in place of cutghost (a ghost has its source's).
    Returns (xall, src, swapdim, shift): xall holds owned then ghost coordinates; ghost g
    (row nlocal + g) is row src[g] (owned or an earlier ghost) shifted by shift[g] along
    swapdim[g]."""
    cap = max(16, nlocal // 2)
    while True:
        xall = np.empty((nlocal + cap, 3))
        cutall = np.empty(nlocal + cap if cutrow.shape[0] > 0 else 0)
        src = np.empty(cap, np.int64)
        swapdim = np.empty(cap, np.int8)
        shift = np.empty(cap)
        n = _borders_into(x, nlocal, lo, hi, prd, cutghost, cutrow, maxneed, xall, cutall, src,
                          swapdim, shift)
        if n >= 0:
            ng = n - nlocal
            return xall[:n].copy(), src[:ng].copy(), swapdim[:ng].copy(), shift[:ng].copy()
        cap *= 2


@kernel
def _borders_into(x, nlocal, lo, hi, prd, cutghost, cutrow, maxneed, xall, cutall, src,
                  swapdim, shift):
    """The swaps of borders into fixed buffers: returns the row count, or -1 when the ghosts
    do not fit (borders retries with larger buffers; growing them inside this loop would cost
    the loop its speed: numba reloads a reassigned array at every access)."""
    per_row = cutall.shape[0] > 0
    for i in range(nlocal):
        for d in range(3):
            xall[i, d] = x[i, d]
        if per_row:
            cutall[i] = cutrow[i]
    cap = src.shape[0]
    n = nlocal
    for dim in range(3):
        nfirst = 0
        nlast = 0
        for ineed in range(2 * maxneed[dim]):
            lower = ineed % 2 == 0
            if lower:
                nfirst = nlast
                nlast = n
                slablo = -BIG if ineed < 2 else 0.5 * (lo[dim] + hi[dim])
                slabhi = lo[dim] + cutghost[dim]
                sign = 1
            else:
                slablo = hi[dim] - cutghost[dim]
                slabhi = BIG if ineed < 2 else 0.5 * (lo[dim] + hi[dim])
                sign = -1
            dx = sign * prd[dim]
            for i in range(nfirst, nlast):
                if per_row:
                    if lower:
                        slabhi = lo[dim] + cutall[i]
                    else:
                        slablo = hi[dim] - cutall[i]
                xi = xall[i, dim]
                if xi >= slablo and xi <= slabhi:
                    g = n - nlocal
                    if g == cap:
                        return -1
                    for d in range(3):
                        xall[n, d] = xall[i, d] + (dx if d == dim else 0.0)
                    if per_row:
                        cutall[n] = cutall[i]
                    src[g] = i
                    swapdim[g] = dim
                    shift[g] = dx
                    n += 1
    return n


@kernel
def owners(src, nlocal):
    """The owned atom each ghost is an image of."""
    own = np.empty(src.shape[0], np.int64)
    for g in range(src.shape[0]):
        s = src[g]
        own[g] = s if s < nlocal else own[s - nlocal]
    return own


@kernel
def forward(xall, vall, omegaall, x, v, omega, nlocal, src, swapdim, shift):
    """Owned rows from x, v, omega; ghost rows from their sources (CommBrick::forward_comm)."""
    for i in range(nlocal):
        for d in range(3):
            xall[i, d] = x[i, d]
            vall[i, d] = v[i, d]
            omegaall[i, d] = omega[i, d]
    for g in range(src.shape[0]):
        k = nlocal + g
        s = src[g]
        dim = swapdim[g]
        for d in range(3):
            xall[k, d] = xall[s, d] + (shift[g] if d == dim else 0.0)
            vall[k, d] = vall[s, d]
            omegaall[k, d] = omegaall[s, d]


@kernel
def forward_tri(xall, vall, omegaall, x, v, omega, nlocal, src, shift):
    """forward for a triclinic box: ghost g is its source shifted by the vector shift[g]
    (AtomVec::pack_comm: pbc * (xprd + xy + xz, yprd + yz, zprd) by the swap's pbc flags)."""
    for i in range(nlocal):
        for d in range(3):
            xall[i, d] = x[i, d]
            vall[i, d] = v[i, d]
            omegaall[i, d] = omega[i, d]
    for g in range(src.shape[0]):
        k = nlocal + g
        s = src[g]
        for d in range(3):
            xall[k, d] = xall[s, d] + shift[g, d]
            vall[k, d] = vall[s, d]
            omegaall[k, d] = omegaall[s, d]


@kernel
def forward_tri_velocities(xall, vall, omegaall, x, v, omega, nlocal, src):
    """The first forward after a triclinic build: ghost positions stay as borders made them
    (lamda2x of the shifted lamda coordinates, which can differ from x + shift in the last
    bit); velocities come from the sources (AtomVec::pack_border_vel)."""
    for i in range(nlocal):
        for d in range(3):
            xall[i, d] = x[i, d]
            vall[i, d] = v[i, d]
            omegaall[i, d] = omega[i, d]
    for g in range(src.shape[0]):
        k = nlocal + g
        s = src[g]
        for d in range(3):
            vall[k, d] = vall[s, d]
            omegaall[k, d] = omegaall[s, d]


@kernel
def forward_tri_deforming(xall, vall, omegaall, x, v, omega, nlocal, src, shift, dv, moving):
    """forward_tri with fix deform remap v (as forward_deforming)."""
    forward_tri(xall, vall, omegaall, x, v, omega, nlocal, src, shift)
    deform_ghost_velocities(vall, nlocal, src, dv, moving)


@kernel
def deform_ghost_velocities(vall, nlocal, src, dv, moving):
    """Ghosts of atoms in the deforming group (remap v): their source velocity plus the box
    velocity difference across the boundary they were made through."""
    for g in range(src.shape[0]):
        if moving[g]:
            k = nlocal + g
            s = src[g]
            for d in range(3):
                vall[k, d] = vall[s, d] + dv[g, d]


@kernel
def forward_deforming(xall, vall, omegaall, x, v, omega, nlocal, src, swapdim, shift, dv, moving):
    """forward for a box that deforms with ``remap v``: a ghost of an atom in the deforming
    group also gets the box's velocity difference dv[g] across the boundary it was made
    through (AtomVec::pack_comm_vel with deform_vremap)."""
    forward(xall, vall, omegaall, x, v, omega, nlocal, src, swapdim, shift)
    for g in range(src.shape[0]):
        if moving[g]:
            k = nlocal + g
            s = src[g]
            for d in range(3):
                vall[k, d] = vall[s, d] + dv[g, d]


@kernel
def reverse(fall, tall, nlocal, src):
    """Add ghost forces and torques to their sources, last ghost first (reverse_comm)."""
    for g in range(src.shape[0] - 1, -1, -1):
        k = nlocal + g
        s = src[g]
        for d in range(3):
            fall[s, d] += fall[k, d]
            tall[s, d] += tall[k, d]


@kernel
def _excluded(ti, tj, mi, mj, ex_type, ex1, ex2):
    if ex_type.shape[0] > 0 and ex_type[ti, tj]:
        return True
    for m in range(ex1.shape[0]):
        if (mi & ex1[m]) and (mj & ex2[m]):
            return True
        if (mi & ex2[m]) and (mj & ex1[m]):
            return True
    return False


@kernel
def molecule_pairs_kept(first, jlist, mask, molecule, bits, intra):
    """Neighbor::exclusion's molecule part over a built list: False for a pair (i, j) both in
    an exclusion's group and in the same molecule (molecule/intra) or in different ones
    (molecule/inter)."""
    keep = np.ones(jlist.shape[0], np.bool_)
    for i in range(first.shape[0] - 1):
        for k in range(first[i], first[i + 1]):
            j = jlist[k]
            for m in range(bits.shape[0]):
                if (mask[i] & bits[m]) and (mask[j] & bits[m]) and \
                        (molecule[i] == molecule[j]) == intra[m]:
                    keep[k] = False
                    break
    return keep


def drop_molecule_pairs(first, jlist, touching, mask, molecule, bits, intra):
    """The list without the pairs the molecule exclusions remove, rows in their order
    (``touching`` may be empty for lists without it)."""
    keep = molecule_pairs_kept(first, jlist, mask, molecule, bits, intra)
    kept = np.concatenate([np.zeros(1, np.int64), np.cumsum(keep)])
    new_first = kept[first].astype(first.dtype)
    return new_first, jlist[keep], touching[keep] if touching.shape[0] else touching


BIN_SMALL = 1.0e-6   # round-off margin of the ghost bin range (nbin_standard.cpp)


@kernel
def _coord2bin(x, lo, hi, bininv, nbin):
    """NBin::coord2bin along one dimension of bounds lo, hi (global bin index, may lie
    outside [0, nbin)). Scalar arguments: a call taking arrays costs the binning loop ~25x."""
    if x >= hi:
        return int((x - hi) * bininv) + nbin
    if x >= lo:
        return min(int((x - lo) * bininv), nbin - 1)
    return int((x - lo) * bininv) - 1


@kernel
def _bin_distance(i, binsize):
    if i > 0:
        return (i - 1) * binsize
    if i == 0:
        return 0.0
    return (i + 1) * binsize


@kernel
def _ghost_below(xj, yj, zj, xi, yi, zi):
    """A ghost in i's own bin that a newton-on half list leaves out: below i, or level with it
    and behind or left of it (npair_bin.cpp's own-bin test)."""
    return zj < zi or (zj == zi and (yj < yi or (yj == yi and xj < xi)))


@kernel
def _size_contact(delx, dely, delz, radsum, skin):
    """npair half/size's test of a pair at separation del with radii summing to radsum: 0
    beyond radsum + skin, 1 within it, 2 touching (rsq < radsum^2, the history bit)."""
    rsq = delx * delx + dely * dely + delz * delz
    cut = radsum + skin
    if rsq <= cut * cut:
        return 2 if rsq < radsum * radsum else 1
    return 0


@kernel
def grid_arrays(ngrids):
    """The per-grid values grid_setup fills, for ngrids grids: (nbin, binsize, bininv, mbinlo,
    mbin, binbase), nbin and mbin at 1 and mbinlo at 0 for the dimensions a 2d box lacks;
    binbase[c] is grid c's first bin, binbase[ngrids] the bin count."""
    return (np.ones((ngrids, 3), np.int64), np.empty((ngrids, 3)), np.empty((ngrids, 3)),
            np.zeros((ngrids, 3), np.int64), np.ones((ngrids, 3), np.int64),
            np.zeros(ngrids + 1, np.int64))


@kernel
def grid_setup(c, optimal, dimension, boxlo, boxhi, bsublo, bsubhi, nbin, binsize, bininv,
               mbinlo, mbin):
    """NBinStandard::setup_bins for grid c (NBinMulti::setup_bins: one per collection): bins
    of about ``optimal`` (the box length if 0) over the box boxlo..boxhi, and the bins that
    cover bsublo..bsubhi (the box and its ghosts). Fills row c of the arrays (nbin and mbin
    start at 1, mbinlo at 0, for the dimensions a 2d box lacks); returns its bin count."""
    if optimal == 0.0:
        optimal = boxhi[0] - boxlo[0]
    inv = 1.0 / optimal
    for d in range(3):
        extent = boxhi[d] - boxlo[d]
        if d < dimension:
            nbin[c, d] = max(int(extent * inv), 1)
        binsize[c, d] = extent / nbin[c, d]
        bininv[c, d] = 1.0 / binsize[c, d]
        if d < dimension:
            coord = bsublo[d] - BIN_SMALL * extent
            lo = int((coord - boxlo[d]) * bininv[c, d])
            if coord < boxlo[d]:
                lo -= 1
            coord = bsubhi[d] + BIN_SMALL * extent
            hi = int((coord - boxlo[d]) * bininv[c, d])
            mbinlo[c, d] = lo - 1
            mbin[c, d] = (hi + 1) - mbinlo[c, d] + 1
    return mbin[c, 0] * mbin[c, 1] * mbin[c, 2]


@kernel
def bin_sort(xall, grid, dimension, boxlo, boxhi, bininv, nbin, mbinlo, mbin, binbase):
    """NBin::bin_atoms, every row of xall into the bins of its grid (grid[k]; grid c's bins
    are binbase[c] onwards). LAMMPS lists each bin's atoms in index order (it bins in
    reverse), ghosts last: here one array sorted by bin (a stable counting sort), so the bins
    of a stencil row, consecutive in x, are one range of it. Returns (binstart, binatoms,
    position, atom2bin): bin b holds binatoms[binstart[b]:binstart[b+1]]; position[k] is row
    k's place in binatoms, atom2bin[k] its bin in its own grid. The bins far outnumber the
    atoms of a sparse scene: two passes over the bins (32-bit counts), no more."""
    nall = xall.shape[0]
    nbins = binbase[binbase.shape[0] - 1]
    atom2bin = np.empty(nall, np.int64)
    # ends[b + 1]: the count of bin b, then (summed) its end, then (placing the atoms last
    # first) its start
    ends = np.zeros(nbins + 2, np.int32)
    # grid by grid, its values as scalars: the loop keeps them in registers
    for g in range(binbase.shape[0] - 1):
        lo0, lo1, lo2 = boxlo[0], boxlo[1], boxlo[2]
        hi0, hi1, hi2 = boxhi[0], boxhi[1], boxhi[2]
        inv0, inv1, inv2 = bininv[g, 0], bininv[g, 1], bininv[g, 2]
        nb0, nb1, nb2 = nbin[g, 0], nbin[g, 1], nbin[g, 2]
        m0, m1 = mbin[g, 0], mbin[g, 1]
        l0, l1, l2 = mbinlo[g, 0], mbinlo[g, 1], mbinlo[g, 2]
        base = binbase[g] + 1
        for i in range(nall):
            if grid[i] != g:
                continue
            k2 = _coord2bin(xall[i, 2], lo2, hi2, inv2, nb2) if dimension == 3 else 0
            k1 = _coord2bin(xall[i, 1], lo1, hi1, inv1, nb1)
            k0 = _coord2bin(xall[i, 0], lo0, hi0, inv0, nb0)
            b = ((k2 - l2) * m1 + (k1 - l1)) * m0 + (k0 - l0)
            atom2bin[i] = b
            ends[base + b] += 1
    for b in range(1, nbins + 1):
        ends[b] += ends[b - 1]
    ends[nbins + 1] = ends[nbins]
    binatoms = np.empty(nall, np.int64)
    position = np.empty(nall, np.int64)
    for i in range(nall - 1, -1, -1):
        b = binbase[grid[i]] + atom2bin[i] + 1
        ends[b] -= 1
        binatoms[ends[b]] = i
        position[i] = ends[b]
    return ends[1:], binatoms, position, atom2bin


@kernel
def stencil_extent(reach, c, dimension, binsize, bininv, sx):
    """NStencil::create_setup: the stencil's half-width in bins of grid c, per dimension, for
    a cutoff ``reach``; returns the most rows it can have (one per z, y, and the own bin)."""
    for d in range(3):
        sx[d] = 0
        if d < dimension:
            sx[d] = int(reach * bininv[c, d])
            if sx[d] * binsize[c, d] < reach:
                sx[d] += 1
    return (2 * sx[1] + 1) * (2 * sx[2] + 1) + 1


@kernel
def stencil_rows(sx, c, cutsq, half, dimension, binsize, mbin, rowoff, rowlen, rowown,
                 nrows):
    """NStencilBin (NStencilMulti for a pair of collections) in grid c as rows, appended from
    row nrows on: the bins nearer than sqrt(cutsq), full, or (half) the own bin as a row of its
    own first (rowown), then the upper half; a row is bins (k, j, i0..i1) consecutive in x, in
    the stencil's order (z, y, then x ascending). Returns the new row count."""
    if half:
        rowoff[nrows] = 0
        rowlen[nrows] = 1
        rowown[nrows] = True
        nrows += 1
    zmin = 0 if (half and dimension == 3) else -sx[2]
    ymin = 0 if (half and dimension == 2) else -sx[1]
    for k in range(zmin, sx[2] + 1):
        for j in range(ymin, sx[1] + 1):
            open_row = False
            for i in range(-sx[0], sx[0] + 1):
                if half:
                    if dimension == 3 and not (k > 0 or j > 0 or (j == 0 and i > 0)):
                        continue
                    if dimension == 2 and not (j > 0 or (j == 0 and i > 0)):
                        continue
                dx = _bin_distance(i, binsize[c, 0])
                dy = _bin_distance(j, binsize[c, 1])
                dz = _bin_distance(k, binsize[c, 2])
                if dx * dx + dy * dy + dz * dz < cutsq:
                    if open_row:
                        rowlen[nrows - 1] += 1
                    else:
                        rowoff[nrows] = (k * mbin[c, 1] + j) * mbin[c, 0] + i
                        rowlen[nrows] = 1
                        rowown[nrows] = False
                        nrows += 1
                        open_row = True
    return nrows


@kernel
def _scan_rows(xall, radius, types, mask, nlocal, skin, newton, exclude, ex_type, ex1, ex2,
               binstart, binatoms, position, atom2bin, rowoff, rowlen, first, jlist, touching,
               tri, tags, delta):
    """The pair search of build_half_size (one grid) into fixed buffers: as _scan_bins, whose
    bookkeeping of collections, even when there is one, costs this search ~8%. With newton on
    (not triclinic) the first row is i's own bin, from after i."""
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
        for r in range(rowoff.shape[0]):
            c0 = ibin + rowoff[r]
            lo = binstart[c0]
            if newton and r == 0 and not tri:
                lo = position[i] + 1
            for p in range(lo, binstart[c0 + rowlen[r]]):
                j = binatoms[p]
                if not newton:
                    if j <= i:
                        continue
                elif tri:
                    if j <= i or (j >= nlocal and _tri_skip(xall, i, j, tags, delta)):
                        continue
                elif r == 0 and j >= nlocal and _ghost_below(xall[j, 0], xall[j, 1],
                                                             xall[j, 2], xi, yi, zi):
                    continue
                if exclude and _excluded(ti, types[j], mi, mask[j], ex_type, ex1, ex2):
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


@kernel
def _scan_bins(xall, radius, types, mask, collection, nlocal, skin, newton, dimension,
               exclude, ex_type, ex1, ex2, boxlo, boxhi, bininv, nbin, mbinlo, mbin, binbase,
               binstart, binatoms, position, atom2bin, rfirst, rowoff, rowlen, rowown, rowgrid,
               first, jlist, touching):
    """The pair search of build_half_size_multi into fixed buffers: returns the number of
    pairs (more than the buffers hold means: scan again with buffers that large). Atom i
    searches collection by collection: the stencil rows of its collection ic with collection
    jc, rfirst[ic * nc + jc] onwards, each in the bins of grid rowgrid[r] around i; a row is
    one range of the bin-sorted atoms. A half stencil's own-bin row (rowown) starts after i
    in i's own collection and keeps j > i in another; with newton on it keeps a ghost only
    above and right of i."""
    cap = jlist.shape[0]
    nc = binbase.shape[0] - 1
    jbin = np.empty(nc, np.int64)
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
        # i's bin in every grid (its own: where it was binned)
        for jc in range(nc):
            b = atom2bin[i]
            if jc != ic:
                b = 0
                for d in range(2, -1, -1):
                    k = (_coord2bin(xall[i, d], boxlo[d], boxhi[d], bininv[jc, d],
                                    nbin[jc, d]) if d < dimension else 0)
                    b = b * mbin[jc, d] + (k - mbinlo[jc, d])
            jbin[jc] = binbase[jc] + b
        for r in range(rfirst[ic * nc], rfirst[ic * nc + nc]):
            ownrow = rowown[r]
            jc = rowgrid[r]
            c0 = jbin[jc] + rowoff[r]
            lo = position[i] + 1 if ownrow and jc == ic else binstart[c0]
            for p in range(lo, binstart[c0 + rowlen[r]]):
                j = binatoms[p]
                if not newton:
                    if j <= i:
                        continue
                elif ownrow:
                    if j < i or (j >= nlocal and _ghost_below(xall[j, 0], xall[j, 1],
                                                               xall[j, 2], xi, yi, zi)):
                        continue
                if exclude and _excluded(ti, types[j], mi, mask[j], ex_type, ex1, ex2):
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


@kernel
def _tri_skip(xall, i, j, tags, delta):
    itag = tags[i]
    jtag = tags[j]
    if itag > jtag:
        return (itag + jtag) % 2 == 0
    if itag < jtag:
        return (itag + jtag) % 2 == 1
    if abs(xall[j, 2] - xall[i, 2]) > delta:
        return xall[j, 2] < xall[i, 2]
    if abs(xall[j, 1] - xall[i, 1]) > delta:
        return xall[j, 1] < xall[i, 1]
    return xall[j, 0] < xall[i, 0]


@kernel
def build_half_size(xall, radius, types, mask, nlocal, skin, newton, dimension, ex_type, ex1,
                    ex2, boxlo, boxhi, bsublo, bsubhi, cutneighmax, binsize_user, size_hint,
                    tri, tags, delta):
    """Half list of all pairs within radi + radj + skin, i owned, j owned or ghost, in the
    order LAMMPS's half/size/bin/newtoff (or /newton) lists them: NBinStandard's bins of half
    the neighbor cutoff over the box, atoms binned in reverse so each bin lists them in index
    order, ghosts last; the full (newton off) or upper-half (newton on) stencil.

    boxlo, boxhi: the bins' frame (a triclinic box's bounding box); bsublo, bsubhi: the
    bounding box of the box and its ghosts (NBinStandard::setup_bins' bsubbox).
    tri: a triclinic box with newton on (NPairBin's newton/tri rule and NStencilBin's full
    stencil; tags are atom IDs, delta 0.01 Angstrom in the unit style).
    size_hint: the expected number of pairs (the buffers are sized for it).
    Returns (first, jlist, touching): the neighbors of i are jlist[first[i]:first[i+1]];
    touching[k] is rsq < radsum^2 at build time."""
    if nlocal == 0:
        return np.zeros(1, np.int32), np.empty(0, np.int32), np.empty(0, np.bool_)
    nbin, binsize, bininv, mbinlo, mbin, binbase = grid_arrays(1)
    optimal = binsize_user if binsize_user > 0.0 else 0.5 * cutneighmax
    binbase[1] = grid_setup(0, optimal, dimension, boxlo, boxhi, bsublo, bsubhi, nbin, binsize,
                            bininv, mbinlo, mbin)
    sx = np.zeros(3, np.int64)
    maxrows = stencil_extent(cutneighmax, 0, dimension, binsize, bininv, sx)
    rowoff = np.empty(maxrows, np.int64)
    rowlen = np.empty(maxrows, np.int64)
    rowown = np.empty(maxrows, np.bool_)
    nrows = stencil_rows(sx, 0, cutneighmax * cutneighmax, newton and not tri, dimension,
                         binsize, mbin, rowoff, rowlen, rowown, 0)
    first = np.zeros(nlocal + 1, np.int32)
    exclude = ex_type.shape[0] > 0 or ex1.shape[0] > 0
    binstart, binatoms, position, atom2bin = bin_sort(
        xall, np.zeros(xall.shape[0], np.int64), dimension, boxlo, boxhi, bininv, nbin, mbinlo,
        mbin, binbase)
    cap = size_hint if size_hint > 0 else max(64, 8 * nlocal)
    while True:
        jlist = np.empty(cap, np.int32)
        touching = np.empty(cap, np.bool_)
        n = _scan_rows(xall, radius, types, mask, nlocal, skin, newton, exclude, ex_type, ex1,
                       ex2, binstart, binatoms, position, atom2bin, rowoff[:nrows],
                       rowlen[:nrows], first, jlist, touching, tri, tags, delta)
        if n <= cap:
            return first, jlist[:n].copy(), touching[:n].copy()
        cap = n


@kernel
def build_half_size_nsq(xall, radius, types, tags, mask, nlocal, skin, newton, ex_type, ex1,
                        ex2, size_hint):
    """The same half list in the order of LAMMPS's half/size/nsq/newtoff (or /newton): for
    each owned i every later atom, owned then ghost; with newton on a ghost j is kept by the
    tag parity rule (or, for an image of i itself, when it lies above and right of i)."""
    first = np.zeros(nlocal + 1, np.int32)
    exclude = ex_type.shape[0] > 0 or ex1.shape[0] > 0
    cap = size_hint if size_hint > 0 else max(64, 8 * nlocal)
    while True:
        jlist = np.empty(cap, np.int32)
        touching = np.empty(cap, np.bool_)
        n = _scan_all(xall, radius, types, tags, mask, nlocal, skin, newton, exclude, ex_type,
                      ex1, ex2, first, jlist, touching)
        if n <= cap:
            return first, jlist[:n].copy(), touching[:n].copy()
        cap = n


@kernel
def _scan_all(xall, radius, types, tags, mask, nlocal, skin, newton, exclude, ex_type, ex1,
              ex2, first, jlist, touching):
    """The pair search of build_half_size_nsq into fixed buffers (as _scan_bins)."""
    nall = xall.shape[0]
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
        itag = tags[i]
        for j in range(i + 1, nall):
            if newton and j >= nlocal:
                jtag = tags[j]
                if itag > jtag:
                    if (itag + jtag) % 2 == 0:
                        continue
                elif itag < jtag:
                    if (itag + jtag) % 2 == 1:
                        continue
                elif _ghost_below(xall[j, 0], xall[j, 1], xall[j, 2], xi, yi, zi):
                    continue
            if exclude and _excluded(ti, types[j], mi, mask[j], ex_type, ex1, ex2):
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


@kernel
def max_displacement_exceeded(x, xhold, n, deltasq):
    """Neighbor::check_distance: some atom moved more than sqrt(deltasq) since the build."""
    for i in range(n):
        delx = x[i, 0] - xhold[i, 0]
        dely = x[i, 1] - xhold[i, 1]
        delz = x[i, 2] - xhold[i, 2]
        rsq = delx * delx + dely * dely + delz * delz
        if rsq > deltasq:
            return True
    return False


@kernel
def history_partners(first, jlist, touch, shear, tag, nlocal, newton, row_of_tag, nrows):
    """FixNeighHistory::pre_exchange: each atom's touching partners (atom IDs) and shears, in
    list order, filed under the atom's row in the new list (row_of_tag[ID], -1: gone): the
    shear under i, its opposite under j when j is owned (newton off) or always (newton on).
    Returns (pfirst, ptag, pvalue): atom a's partners are ptag[pfirst[a]:pfirst[a+1]]."""
    pfirst = np.zeros(nrows + 1, np.int64)
    for i in range(nlocal):
        for k in range(first[i], first[i + 1]):
            if touch[k]:
                j = jlist[k]
                a = row_of_tag[tag[i]]
                if a >= 0:
                    pfirst[a + 1] += 1
                if newton or j < nlocal:
                    b = row_of_tag[tag[j]]
                    if b >= 0:
                        pfirst[b + 1] += 1
    for a in range(nrows):
        pfirst[a + 1] += pfirst[a]
    fill = pfirst[:nrows].copy()
    ptag = np.empty(pfirst[nrows], np.int64)
    pvalue = np.empty((pfirst[nrows], shear.shape[1]))
    for i in range(nlocal):
        for k in range(first[i], first[i + 1]):
            if not touch[k]:
                continue
            j = jlist[k]
            a = row_of_tag[tag[i]]
            if a >= 0:
                m = fill[a]
                fill[a] += 1
                ptag[m] = tag[j]
                for q in range(shear.shape[1]):
                    pvalue[m, q] = shear[k, q]
            if newton or j < nlocal:
                b = row_of_tag[tag[j]]
                if b >= 0:
                    m = fill[b]
                    fill[b] += 1
                    ptag[m] = tag[i]
                    for q in range(shear.shape[1]):
                        pvalue[m, q] = -shear[k, q]
    return pfirst, ptag, pvalue


@kernel
def history_import(first, jlist, touching, tag, nlocal, pfirst, ptag, pvalue, shear, touch):
    """FixNeighHistory::post_neighbor: a pair touching at the build takes the shear of the
    first partner of i with j's ID; every other pair starts from zero."""
    for i in range(nlocal):
        for k in range(first[i], first[i + 1]):
            for q in range(shear.shape[1]):
                shear[k, q] = 0.0
            touch[k] = False
            if not touching[k]:
                continue
            jtag = tag[jlist[k]]
            for m in range(pfirst[i], pfirst[i + 1]):
                if ptag[m] == jtag:
                    touch[k] = True
                    for q in range(shear.shape[1]):
                        shear[k, q] = pvalue[m, q]
                    break


@kernel
def find_entries(first, jlist, pi, pj):
    """For each pair (pi[m], pj[m]) its entry in the list, -1 if absent."""
    found = np.full(pi.shape[0], -1, np.int64)
    for m in range(pi.shape[0]):
        for k in range(first[pi[m]], first[pi[m] + 1]):
            if jlist[k] == pj[m]:
                found[m] = k
                break
    return found


@kernel
def select_pairs(first, jlist, xall, radius, types, mask, tag, nlocal, groupbit, newton,
                 cutsq, by_radius):
    """ComputePairLocal::compute_pairs: the listed pairs with both atoms in the group, each
    owned-ghost pair once with newton off (LAMMPS's tag parity rule), within the type cutoff
    (or touching, by_radius). Returns (i, j, rsq, delx, dely, delz) per pair."""
    n = first[nlocal]
    pi = np.empty(n, np.int64)
    pj = np.empty(n, np.int64)
    rsqs = np.empty(n)
    dels = np.empty((n, 3))
    m = 0
    for i in range(nlocal):
        if not (mask[i] & groupbit):
            continue
        xtmp = xall[i, 0]
        ytmp = xall[i, 1]
        ztmp = xall[i, 2]
        itag = tag[i]
        for k in range(first[i], first[i + 1]):
            j = jlist[k]
            if not (mask[j] & groupbit):
                continue
            if not newton and j >= nlocal:
                jtag = tag[j]
                if itag > jtag:
                    if (itag + jtag) % 2 == 0:
                        continue
                elif itag < jtag:
                    if (itag + jtag) % 2 == 1:
                        continue
                else:
                    if xall[j, 2] < ztmp:
                        continue
                    if xall[j, 2] == ztmp:
                        if xall[j, 1] < ytmp:
                            continue
                        if xall[j, 1] == ytmp and xall[j, 0] < xtmp:
                            continue
            delx = xtmp - xall[j, 0]
            dely = ytmp - xall[j, 1]
            delz = ztmp - xall[j, 2]
            rsq = delx * delx + dely * dely + delz * delz
            if by_radius:
                radsum = radius[i] + radius[j]
                if rsq >= radsum * radsum:
                    continue
            elif rsq >= cutsq[types[i], types[j]]:
                continue
            pi[m] = i
            pj[m] = j
            rsqs[m] = rsq
            dels[m, 0] = delx
            dels[m, 1] = dely
            dels[m, 2] = delz
            m += 1
    return pi[:m].copy(), pj[:m].copy(), rsqs[:m].copy(), dels[:m].copy()


@kernel
def history_partners_stale(first, jlist, touch, shear, nlocal_neigh, newton, tag, src, nlocal):
    """FixNeighHistory::pre_exchange as write_restart calls it (src/fix_neigh_history.cpp):
    the list's row numbers as they were at its build, read against the atoms' rows now, whose
    ghosts ``src`` come from the borders write_restart just did. Entries go under rows i and
    j in list order, ``tag`` giving the IDs each row holds now (rows past the new ghosts keep
    the IDs of the old ones); with newton on, each ghost's entries are then appended to its
    source's, last ghost first (reverse_comm_variable), and entries of rows past the new
    ghosts are lost. Returns (pfirst, ptag, pvalue) for the nlocal owned rows and maxpartner,
    the largest count over the list's nlocal_neigh owned rows."""
    nghost = src.shape[0]
    size = max(tag.shape[0], nlocal + nghost)
    width = shear.shape[1]
    total = 0
    for i in range(nlocal_neigh):
        for k in range(first[i], first[i + 1]):
            if touch[k]:
                total += 2
    etag = np.empty(total, np.int64)
    evalue = np.empty((total, width))
    enext = np.full(total, -1, np.int64)
    head = np.full(size, -1, np.int64)
    tail = np.full(size, -1, np.int64)
    count = np.zeros(size, np.int64)
    m = 0
    for i in range(nlocal_neigh):
        for k in range(first[i], first[i + 1]):
            if not touch[k]:
                continue
            j = jlist[k]
            for side in range(2):
                row, other, sign = (i, j, 1.0) if side == 0 else (j, i, -1.0)
                if side == 1 and not (newton or j < nlocal_neigh):
                    continue
                etag[m] = tag[other]
                for q in range(width):
                    evalue[m, q] = sign * shear[k, q]
                if head[row] < 0:
                    head[row] = m
                else:
                    enext[tail[row]] = m
                tail[row] = m
                count[row] += 1
                m += 1
    if newton:
        for g in range(nghost - 1, -1, -1):
            row = nlocal + g
            if head[row] < 0:
                continue
            s = src[g]
            if head[s] < 0:
                head[s] = head[row]
            else:
                enext[tail[s]] = head[row]
            tail[s] = tail[row]
            count[s] += count[row]
    maxpartner = 0
    for i in range(nlocal_neigh):
        maxpartner = max(maxpartner, count[i])
    pfirst = np.zeros(nlocal + 1, np.int64)
    for a in range(nlocal):
        pfirst[a + 1] = pfirst[a] + count[a]
    ptag = np.empty(pfirst[nlocal], np.int64)
    pvalue = np.empty((pfirst[nlocal], width))
    for a in range(nlocal):
        e = head[a]
        for p in range(pfirst[a], pfirst[a + 1]):
            ptag[p] = etag[e]
            for q in range(width):
                pvalue[p, q] = evalue[e, q]
            e = enext[e]
    return pfirst, ptag, pvalue, maxpartner
