"""numba kernels of the analysis computes: the full occasional neighbor list of compute
coord/atom (LAMMPS's npair full/bin/atomonly: every owned atom's neighbors, owned and ghost,
within the type-pair cutoff plus skin) and the per-atom tallies of contact/atom and coord/atom
over a list (src/GRANULAR/compute_contact_atom.cpp, src/compute_coord_atom.cpp)."""

from __future__ import annotations

import numpy as np

from .jit import kernel, sqrt
from .neighbor_kernels import _excluded


@kernel
def build_full(xall, types, mask, nlocal, cutneighsq, cutmax, ex_type, ex1, ex2):
    """(first, jlist): for each owned i, every j != i of xall with rsq <= cutneighsq[ti, tj],
    in bins of the largest cutoff laid over the atoms' extent. The order within a row is not
    LAMMPS's; the tallies made over it do not depend on order."""
    nall = xall.shape[0]
    first = np.zeros(nlocal + 1, np.int64)
    if nlocal == 0 or cutmax <= 0.0:
        return first, np.empty(0, np.int64)
    lo = np.empty(3)
    nbin = np.empty(3, np.int64)
    for d in range(3):
        lo[d] = xall[:, d].min()
        span = xall[:, d].max() - lo[d]
        nbin[d] = max(int(span / cutmax), 1)
    binsize = np.empty(3)
    for d in range(3):
        span = xall[:, d].max() - lo[d]
        binsize[d] = span / nbin[d] if span > 0.0 else 1.0
    atom_bin = np.empty((nall, 3), np.int64)
    flat = np.empty(nall, np.int64)
    for k in range(nall):
        for d in range(3):
            b = int((xall[k, d] - lo[d]) / binsize[d])
            atom_bin[k, d] = min(max(b, 0), nbin[d] - 1)
        flat[k] = (atom_bin[k, 2] * nbin[1] + atom_bin[k, 1]) * nbin[0] + atom_bin[k, 0]
    order = np.argsort(flat, kind="mergesort")
    nflat = nbin[0] * nbin[1] * nbin[2]
    start = np.zeros(nflat + 1, np.int64)
    for k in range(nall):
        start[flat[k] + 1] += 1
    for b in range(nflat):
        start[b + 1] += start[b]
    cap = max(16 * nlocal, 64)
    jlist = np.empty(cap, np.int64)
    m = 0
    ex_any = ex_type.shape[0] > 0 or ex1.shape[0] > 0
    for i in range(nlocal):
        ti = types[i]
        for bz in range(max(atom_bin[i, 2] - 1, 0), min(atom_bin[i, 2] + 2, nbin[2])):
            for by in range(max(atom_bin[i, 1] - 1, 0), min(atom_bin[i, 1] + 2, nbin[1])):
                for bx in range(max(atom_bin[i, 0] - 1, 0), min(atom_bin[i, 0] + 2, nbin[0])):
                    b = (bz * nbin[1] + by) * nbin[0] + bx
                    for s in range(start[b], start[b + 1]):
                        j = order[s]
                        if j == i:
                            continue
                        dx = xall[i, 0] - xall[j, 0]
                        dy = xall[i, 1] - xall[j, 1]
                        dz = xall[i, 2] - xall[j, 2]
                        rsq = dx * dx + dy * dy + dz * dz
                        if rsq > cutneighsq[ti, types[j]]:
                            continue
                        if ex_any and _excluded(ti, types[j], mask[i], mask[j], ex_type,
                                                ex1, ex2):
                            continue
                        if m == cap:
                            grown = np.empty(2 * cap, np.int64)
                            grown[:cap] = jlist
                            jlist = grown
                            cap *= 2
                        jlist[m] = j
                        m += 1
        first[i + 1] = m
    return first, jlist[:m].copy()


@kernel
def within_size_cutoff(first, jlist, xall, radius, nlocal, skin):
    """The entries of a candidate list within radi + radj + skin at positions xall, in the
    candidates' order (npair half/size's acceptance test)."""
    kept_first = np.zeros(nlocal + 1, np.int64)
    kept = np.empty(jlist.shape[0], np.int64)
    m = 0
    for i in range(nlocal):
        for k in range(first[i], first[i + 1]):
            j = jlist[k]
            delx = xall[i, 0] - xall[j, 0]
            dely = xall[i, 1] - xall[j, 1]
            delz = xall[i, 2] - xall[j, 2]
            rsq = delx * delx + dely * dely + delz * delz
            cut = radius[i] + radius[j] + skin
            if rsq <= cut * cut:
                kept[m] = j
                m += 1
        kept_first[i + 1] = m
    return kept_first, kept[:m].copy()


@kernel
def count_contacts(first, jlist, xall, radius, mask, nlocal, groupbit, jgroupbit):
    """ComputeContactAtom::compute_peratom over a half list: per row of xall (owned and
    ghost), the touching partners (rsq <= (radi + radj)^2) in group2 of atoms in the group."""
    contact = np.zeros(xall.shape[0])
    for i in range(nlocal):
        if not (mask[i] & groupbit) and not (mask[i] & jgroupbit):
            continue
        radi = radius[i]
        for k in range(first[i], first[i + 1]):
            j = jlist[k]
            update_i = (mask[i] & groupbit) != 0 and (mask[j] & jgroupbit) != 0
            update_j = (mask[j] & groupbit) != 0 and (mask[i] & jgroupbit) != 0
            if not update_i and not update_j:
                continue
            delx = xall[i, 0] - xall[j, 0]
            dely = xall[i, 1] - xall[j, 1]
            delz = xall[i, 2] - xall[j, 2]
            rsq = delx * delx + dely * dely + delz * delz
            radsum = radi + radius[j]
            if rsq <= radsum * radsum:
                if update_i:
                    contact[i] += 1.0
                if update_j:
                    contact[j] += 1.0
    return contact


@kernel
def fold_ghosts(values, owner, nlocal):
    """reverse_comm: add each ghost row's tally to the atom it images."""
    for g in range(owner.shape[0]):
        values[owner[g]] += values[nlocal + g]


@kernel
def count_coordination(first, jlist, xall, types, mask, nlocal, groupbit, jgroupbit, cutsq,
                       typelo, typehi):
    """ComputeCoordAtom::compute_peratom, cutoff style: per owned atom of the group and per
    type range m, the neighbors in group2 with rsq < cutsq and typelo[m] <= type <= typehi[m]."""
    ncol = typelo.shape[0]
    count = np.zeros((nlocal, ncol))
    for i in range(nlocal):
        if not (mask[i] & groupbit):
            continue
        for k in range(first[i], first[i + 1]):
            j = jlist[k]
            if not (mask[j] & jgroupbit):
                continue
            delx = xall[i, 0] - xall[j, 0]
            dely = xall[i, 1] - xall[j, 1]
            delz = xall[i, 2] - xall[j, 2]
            rsq = delx * delx + dely * dely + delz * delz
            if rsq < cutsq:
                tj = types[j]
                for m in range(ncol):
                    if typelo[m] <= tj <= typehi[m]:
                        count[i, m] += 1.0
    return count


@kernel
def rdf_histogram(first, jlist, xall, types, mask, nlocal, groupbit, histo_of, nhisto_of,
                  delrinv, nbin, npairs):
    """compute rdf's pair counts: for each owned atom i of the group and each neighbor j of
    the group (a full list), one count in every histogram the type pair (ti, tj) belongs to,
    in the bin of their distance (bins past nbin dropped). A full list visits each pair from
    both ends, as LAMMPS's half-list tally does with its reverse count."""
    hist = np.zeros((npairs, nbin))
    for i in range(nlocal):
        if not mask[i] & groupbit:
            continue
        ti = types[i]
        for jj in range(first[i], first[i + 1]):
            j = jlist[jj]
            if not mask[j] & groupbit:
                continue
            tj = types[j]
            count = nhisto_of[ti, tj]
            if count == 0:
                continue
            dx = xall[i, 0] - xall[j, 0]
            dy = xall[i, 1] - xall[j, 1]
            dz = xall[i, 2] - xall[j, 2]
            r = sqrt(dx * dx + dy * dy + dz * dz)
            ibin = int(r * delrinv)
            if ibin >= nbin:
                continue
            for h in range(count):
                hist[histo_of[h, ti, tj], ibin] += 1.0
    return hist
