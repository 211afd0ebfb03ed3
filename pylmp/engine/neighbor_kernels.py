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


@kernel
def borders(x, nlocal, lo, hi, prd, cutghost, maxneed):
    """Ghost atoms of the first nlocal rows of x.

    maxneed[d] = swaps per direction in dimension d (0 for non-periodic dims and z in 2d);
    cutghost[d] the ghost cutoff in dimension d (all equal for an orthogonal box; a triclinic
    box makes its ghosts in lamda coordinates, lo 0, hi 1, prd 1, with cutoffs per dimension).
    Returns (xall, src, swapdim, shift): xall holds owned then ghost coordinates; ghost g
    (row nlocal + g) is row src[g] (owned or an earlier ghost) shifted by shift[g] along
    swapdim[g]."""
    cap = max(16, nlocal // 2)
    while True:
        xall = np.empty((nlocal + cap, 3))
        src = np.empty(cap, np.int64)
        swapdim = np.empty(cap, np.int8)
        shift = np.empty(cap)
        n = _borders_into(x, nlocal, lo, hi, prd, cutghost, maxneed, xall, src, swapdim, shift)
        if n >= 0:
            ng = n - nlocal
            return xall[:n].copy(), src[:ng].copy(), swapdim[:ng].copy(), shift[:ng].copy()
        cap *= 2


@kernel
def _borders_into(x, nlocal, lo, hi, prd, cutghost, maxneed, xall, src, swapdim, shift):
    """The swaps of borders into fixed buffers: returns the row count, or -1 when the ghosts
    do not fit (borders retries with larger buffers; growing them inside this loop would cost
    the loop its speed: numba reloads a reassigned array at every access)."""
    for i in range(nlocal):
        for d in range(3):
            xall[i, d] = x[i, d]
    cap = src.shape[0]
    n = nlocal
    for dim in range(3):
        nfirst = 0
        nlast = 0
        for ineed in range(2 * maxneed[dim]):
            if ineed % 2 == 0:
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
                xi = xall[i, dim]
                if xi >= slablo and xi <= slabhi:
                    g = n - nlocal
                    if g == cap:
                        return -1
                    for d in range(3):
                        xall[n, d] = xall[i, d] + (dx if d == dim else 0.0)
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
def _scan_rows(xall, radius, types, mask, nlocal, skin, newton, exclude, ex_type, ex1, ex2,
               binstart, binatoms, position, atom2bin, rowoff, rowlen, first, jlist, touching,
               tri, tags, delta):
    """The pair search of build_half_size into fixed buffers: returns the number of pairs
    (more than the buffers hold means: scan again with buffers that large). Each stencil
    row is one range of the bin-sorted atoms (with newton on the first row, i's own bin,
    starts after i)."""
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
                    # NPairBin newton/tri: a full stencil; j after i, and a ghost j by the
                    # tag parity rule (an image of i itself: above, then right, beyond delta)
                    if j <= i or (j >= nlocal and _tri_skip(xall, i, j, tags, delta)):
                        continue
                elif r == 0 and j >= nlocal:
                    # a ghost in i's own bin: only those above and to the right of i
                    if xall[j, 2] < zi or (xall[j, 2] == zi and (
                            xall[j, 1] < yi or (xall[j, 1] == yi and xall[j, 0] < xi))):
                        continue
                if exclude and _excluded(ti, types[j], mi, mask[j], ex_type, ex1, ex2):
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
    nall = xall.shape[0]
    first = np.zeros(nlocal + 1, np.int32)
    exclude = ex_type.shape[0] > 0 or ex1.shape[0] > 0
    if nlocal == 0:
        return first, np.empty(0, np.int32), np.empty(0, np.bool_)
    # NBinStandard::setup_bins
    bbox = np.empty(3)
    for d in range(3):
        bbox[d] = boxhi[d] - boxlo[d]
    if binsize_user > 0.0:
        binsize_optimal = binsize_user
    else:
        binsize_optimal = 0.5 * cutneighmax
    if binsize_optimal == 0.0:
        binsize_optimal = bbox[0]
    binsizeinv = 1.0 / binsize_optimal
    nbin = np.ones(3, np.int64)
    binsize = np.empty(3)
    bininv = np.empty(3)
    mbinlo = np.zeros(3, np.int64)
    mbin = np.ones(3, np.int64)
    for d in range(3):
        if d < dimension:
            nbin[d] = max(int(bbox[d] * binsizeinv), 1)
        binsize[d] = bbox[d] / nbin[d]
        bininv[d] = 1.0 / binsize[d]
        if d < dimension:
            coord = bsublo[d] - BIN_SMALL * bbox[d]
            lo = int((coord - boxlo[d]) * bininv[d])
            if coord < boxlo[d]:
                lo -= 1
            coord = bsubhi[d] + BIN_SMALL * bbox[d]
            hi = int((coord - boxlo[d]) * bininv[d])
            mbinlo[d] = lo - 1
            mbin[d] = (hi + 1) - mbinlo[d] + 1
    mbins = mbin[0] * mbin[1] * mbin[2]
    # NBinStandard::bin_atoms lists each bin's atoms in index order (it bins in reverse):
    # here as one array sorted by bin (a stable counting sort), so the bins of a stencil row,
    # consecutive in x, are one range of it; ``position`` is each atom's place in it
    atom2bin = np.empty(nall, np.int64)
    binstart = np.zeros(mbins + 1, np.int64)
    for i in range(nall):
        c = 0
        for d in range(2, -1, -1):
            k = (_coord2bin(xall[i, d], boxlo[d], boxhi[d], bininv[d], nbin[d])
                 if d < dimension else 0)
            c = c * mbin[d] + (k - mbinlo[d])
        atom2bin[i] = c
        binstart[c + 1] += 1
    for c in range(mbins):
        binstart[c + 1] += binstart[c]
    fill = binstart[:mbins].copy()
    binatoms = np.empty(nall, np.int64)
    position = np.empty(nall, np.int64)
    for i in range(nall):
        c = atom2bin[i]
        binatoms[fill[c]] = i
        position[i] = fill[c]
        fill[c] += 1
    # NStencilBin: full for newton off, self bin then the upper half for newton on
    sx = np.zeros(3, np.int64)
    for d in range(dimension):
        sx[d] = int(cutneighmax * bininv[d])
        if sx[d] * binsize[d] < cutneighmax:
            sx[d] += 1
    cutneighmaxsq = cutneighmax * cutneighmax
    # the stencil as rows: bins (k, j, i0..i1) consecutive in x, in the stencil's order
    # (z, y, then x ascending); with newton on (not triclinic) the self bin comes first, a row
    # of its own
    maxrows = (2 * sx[1] + 1) * (2 * sx[2] + 1) + 1
    rowoff = np.empty(maxrows, np.int64)
    rowlen = np.empty(maxrows, np.int64)
    nrows = 0
    half = newton and not tri
    if half:
        rowoff[0] = 0
        rowlen[0] = 1
        nrows = 1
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
                dx = _bin_distance(i, binsize[0])
                dy = _bin_distance(j, binsize[1])
                dz = _bin_distance(k, binsize[2])
                if dx * dx + dy * dy + dz * dz < cutneighmaxsq:
                    if open_row:
                        rowlen[nrows - 1] += 1
                    else:
                        rowoff[nrows] = (k * mbin[1] + j) * mbin[0] + i
                        rowlen[nrows] = 1
                        nrows += 1
                        open_row = True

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
                elif xall[j, 2] < zi or (xall[j, 2] == zi and (
                        xall[j, 1] < yi or (xall[j, 1] == yi and xall[j, 0] < xi))):
                    continue
            if exclude and _excluded(ti, types[j], mi, mask[j], ex_type, ex1, ex2):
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
