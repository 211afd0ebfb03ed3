"""Granular pair kernels: gran/hooke, gran/hooke/history, gran/hertz/history (numba).

The loops of src/GRANULAR/pair_gran_hooke.cpp, pair_gran_hooke_history.cpp and
pair_gran_hertz_history.cpp around the contact law of pylmp.engine.law (its pair form), in
their order of operations (a*b*c is (a*b)*c, 1/r and 1/r^2 computed once), so each pair's
force is LAMMPS's to the last bit. Rows are owned atoms then ghosts (pylmp.engine.neighbor_kernels);
forces on ghost rows are kept only with newton on and added to their owners afterwards.

The per-atom virial (Pair::ev_tally_xyz with vflag_atom, for compute stress/atom) is a
specialisation of ``pair_forces`` (its scatter pass): passed ``vatom=None`` numba prunes the
tally at compile time, so the steps and scenes that need no per-atom virial run the kernel they
always ran.

``pair_single`` is the styles' single(): the normal force factor and the 10 extra
per-contact values compute pair/local reports (tangential force on I and its magnitude, normal
and tangential relative velocity), without touching the shear history.
"""

from __future__ import annotations

import math

import numpy as np

from . import law
from .jit import dense_kernel, ieee_kernel, kernel, prange, serial_variant, sqrt


@kernel
def _virial_terms(fx, fy, fz, delx, dely, delz):
    """One pair's virial xx yy zz xy xz yz (Pair::ev_tally_xyz)."""
    return delx * fx, dely * fy, delz * fz, delx * fy, delx * fz, dely * fz


@kernel
def _tally_atom(vatom, newton, i, j, nlocal, terms):
    """Pair::ev_tally_xyz, per-atom virial: half of the pair's to each of i and j that is
    owned, or to both (ghost rows too) with newton on."""
    for row in (i, j):
        if newton or row < nlocal:
            for q in range(6):
                vatom[row, q] += 0.5 * terms[q]


@kernel
def virial_fdotr(xall, fall, virial):
    """Pair::virial_fdotr_compute: sum of f.x over owned and ghost atoms (before the ghost
    forces go back to their owners)."""
    for i in range(xall.shape[0]):
        virial[0] += fall[i, 0] * xall[i, 0]
        virial[1] += fall[i, 1] * xall[i, 1]
        virial[2] += fall[i, 2] * xall[i, 2]
        virial[3] += fall[i, 1] * xall[i, 0]
        virial[4] += fall[i, 2] * xall[i, 0]
        virial[5] += fall[i, 2] * xall[i, 1]


# The pair kernel runs in passes so that the work of each runs in a loop shaped for it:
# (1) _separations tests every list entry's distance in a dense loop LLVM vectorises (the
# entries' rows i come from ``irow``, made once per list); (2) _compact lists the touching
# entries, atom by atom, and forgets the history of the others; (3) _contact_forces gathers
# each listed pair's values and applies the law (independent iterations:
# pylmp.engine.jit.dense_kernel); (4) _scatter adds the forces to the atoms in list order, the
# order LAMMPS's loop adds them in, holding atom i's sums in registers over its contacts as
# LAMMPS's fxtmp does (the same additions in the same order: the same bits); (5) only when the
# virial is tallied, tally_pass sums it in list order, from the separations pass 3 keeps: so
# the pair style can defer the sum until a compute reads the virial (most steps none does).
# Pass 3 recomputes the separation from the positions with pass 1's expressions (the same
# bits).
# rows of ``results``: pass 3's (TOR: the torque's part both atoms' radii scale)
(FX, FY, FZ, TOR1, TOR2, TOR3, NEW_SHEAR0, NEW_SHEAR1, NEW_SHEAR2, DELX, DELY,
 DELZ) = range(12)
NRESULTS = 12
# pass 1's flag per list entry: bit 0 touching, bit 1 touching with a zero distance or mass sum
TOUCHING = 1
DIVIDES_BY_ZERO = 2


class ContactWork:
    """The pair kernel's work arrays, kept from step to step (grown as needed): the row of
    each list entry and, with threads, each row's entries as a j (per list), the entries'
    flags, the contacts' entries and results, each entry's contact, and where each atom's
    contacts begin."""

    def __init__(self):
        self.results = np.zeros((NRESULTS, 0))
        self.index = np.zeros(0, np.int32)
        self.flag = np.zeros(0, np.uint8)
        self.contact_of = np.zeros(0, np.int32)
        self.cfirst = np.zeros(1, np.int32)
        self.irow = np.zeros(0, np.int32)
        self._rows_of = None   # the ``first`` array irow was made from
        self.jfirst = np.zeros(1, np.int32)
        self.jentries = np.zeros(0, np.int32)
        self._jrows_of = None   # the ``jlist`` array jfirst, jentries were made from
        self.fall = np.zeros((0, 3))
        self.tall = np.zeros((0, 3))

    def ghosted_forces(self, f, torque, nghost: int):
        """(fall, tall): force and torque rows of the owned atoms (copies of ``f`` and
        ``torque``) then of ``nghost`` ghosts (zero), as newton on accumulates them."""
        nall = f.shape[0] + nghost
        if self.fall.shape[0] != nall:
            self.fall = np.empty((nall, 3))
            self.tall = np.empty((nall, 3))
        _owned_then_zero(self.fall, f)
        _owned_then_zero(self.tall, torque)
        return self.fall, self.tall

    def arrays(self, nlist, threaded=None):
        """(irow, flag, cfirst, results, index, contact_of, jfirst, jentries) for the list
        ``nlist``; the last two (the entries of each row as a j: threads gather by them) only
        with ``threaded``, else empty."""
        npairs = len(nlist.jlist)
        if self._rows_of is not nlist.first:
            self.irow = np.empty(npairs, np.int32)
            entry_rows(nlist.first, nlist.nlocal, self.irow)
            self._rows_of = nlist.first
        if threaded is not None and self._jrows_of is not nlist.jlist:
            self.jfirst = np.zeros(nlist.nlocal + nlist.nghost + 1, np.int32)
            self.jentries = np.empty(npairs, np.int32)
            entries_by_j(nlist.jlist, self.jfirst, self.jentries)
            self._jrows_of = nlist.jlist
        if self.index.shape[0] < npairs:
            capacity = max(npairs, int(1.25 * self.index.shape[0]))
            self.results = np.zeros((NRESULTS, capacity))
            self.index = np.zeros(capacity, np.int32)
            self.flag = np.zeros(capacity, np.uint8)
            self.contact_of = np.zeros(capacity, np.int32)
        if self.cfirst.shape[0] != nlist.nlocal + 1:
            self.cfirst = np.zeros(nlist.nlocal + 1, np.int32)
        jfirst, jentries = ((self.jfirst, self.jentries) if threaded is not None
                            else (self.cfirst[:1], self.index[:0]))
        return (self.irow, self.flag, self.cfirst, self.results, self.index, self.contact_of,
                jfirst, jentries)


@kernel
def _owned_then_zero(rows, owned):
    n = owned.shape[0]
    for i in range(n):
        for d in range(3):
            rows[i, d] = owned[i, d]
    for i in range(n, rows.shape[0]):
        for d in range(3):
            rows[i, d] = 0.0


@kernel
def entry_rows(first, nlocal, irow):
    """The atom row i of each list entry."""
    for i in range(nlocal):
        for k in range(first[i], first[i + 1]):
            irow[k] = i


@kernel
def entries_by_j(jlist, jfirst, jentries):
    """The list transposed: row a's entries as a j are jentries[jfirst[a]:jfirst[a + 1]], in
    list order (a count sort; jfirst starts zeroed, one longer than the rows)."""
    for k in range(jlist.shape[0]):
        jfirst[jlist[k] + 1] += 1
    for a in range(jfirst.shape[0] - 1):
        jfirst[a + 1] += jfirst[a]
    fill = jfirst[:-1].copy()
    for k in range(jlist.shape[0]):
        a = jlist[k]
        jentries[fill[a]] = k
        fill[a] += 1


@ieee_kernel
def separation(xall, i, j):
    """(del = x_i - x_j, |del|^2), as LAMMPS's pair loops compute them."""
    delx = xall[i, 0] - xall[j, 0]
    dely = xall[i, 1] - xall[j, 1]
    delz = xall[i, 2] - xall[j, 2]
    return delx, dely, delz, delx * delx + dely * dely + delz * delz


@dense_kernel
def _separations(xall, radius, rmass, irow, jlist, npairs, flag):
    """Pass 1: each list entry's flag (TOUCHING, DIVIDES_BY_ZERO where the 1/r of LAMMPS's
    loop or the effective mass's division would divide by zero). A NaN distance counts as
    touching, as in C++."""
    for k in prange(npairs):
        i = irow[k]
        j = jlist[k]
        delx, dely, delz, rsq = separation(xall, i, j)
        radsum = radius[i] + radius[j]
        touching = not rsq >= radsum * radsum
        divides = touching & ((rsq == 0.0) | (rmass[i] + rmass[j] == 0.0))
        flag[k] = np.uint8(touching) + np.uint8(divides) * np.uint8(DIVIDES_BY_ZERO)


@dense_kernel
def _forget_apart(flag, shear, npairs):
    """History models: entries apart lose their shear history."""
    for k in prange(npairs):
        touching = flag[k] != 0
        shear[k, 0] = shear[k, 0] if touching else 0.0
        shear[k, 1] = shear[k, 1] if touching else 0.0
        shear[k, 2] = shear[k, 2] if touching else 0.0


@kernel
def _compact(history, flag, first, nlocal, touch, cfirst, index):
    """Pass 2: the touching entries in list order (returns how many); atom i's contacts are
    index[cfirst[i]:cfirst[i + 1]]. History models record each entry's touch bit. Raises
    where pass 1 found a division by zero."""
    n = 0
    flags = np.uint8(0)
    for i in range(nlocal):
        cfirst[i] = n
        for k in range(first[i], first[i + 1]):
            f = flag[k]
            flags |= f
            if history:
                touch[k] = f != 0
            index[n] = k
            n += f != 0
    cfirst[nlocal] = n
    if flags & DIVIDES_BY_ZERO:
        raise ZeroDivisionError("division by zero")
    return n


@dense_kernel
def _count_contacts(history, flag, first, nlocal, touch, cfirst):
    """Pass 2 with threads, first half: each atom's contact count in cfirst[i + 1] (the
    flags of its entries or'ed into cfirst's sign bit where one divides by zero)."""
    for i in prange(nlocal):
        count = 0
        flags = 0
        for k in range(first[i], first[i + 1]):
            f = flag[k]
            flags |= f
            if history:
                touch[k] = f != 0
            count += f != 0
        cfirst[i + 1] = -1 - count if flags & DIVIDES_BY_ZERO else count


@dense_kernel
def _list_contacts(flag, first, nlocal, cfirst, index, contact_of):
    """Pass 2 with threads, second half: atom i's contacts from cfirst[i] on, and each
    touching entry's contact."""
    for i in prange(nlocal):
        n = cfirst[i]
        for k in range(first[i], first[i + 1]):
            if flag[k] != 0:   # (writes past the atom's contacts would race its successor's)
                index[n] = k
                contact_of[k] = n
                n += 1


@kernel
def _compact_threaded(history, flag, first, nlocal, touch, cfirst, index, contact_of):
    """_compact in three passes, the two over the atoms in parallel."""
    _count_contacts(history, flag, first, nlocal, touch, cfirst)
    cfirst[0] = 0
    divides = False
    for i in range(nlocal):
        count = cfirst[i + 1]
        if count < 0:
            divides = True
            count = -1 - count
        cfirst[i + 1] = cfirst[i] + count
    if divides:
        raise ZeroDivisionError("division by zero")
    _list_contacts(flag, first, nlocal, cfirst, index, contact_of)
    return cfirst[nlocal]


# The law's helpers return nested tuples; the dense kernel calls them through these flat
# adapters: a tuple-valued variable in a parfor body counts as a possible alias, and numba
# then withholds the arrays' noalias attribute that lets LLVM vectorise the loop.
@ieee_kernel
def _flat_velocity(vr1, vr2, vr3, spin1, spin2, spin3, delx, dely, delz, rinv, rsqinv):
    vnnr, _, _, vtr = law.relative_velocity_of((vr1, vr2, vr3), (spin1, spin2, spin3), delx,
                                               dely, delz, rinv, rsqinv)
    return vnnr, vtr[0], vtr[1], vtr[2]


@ieee_kernel
def _flat_spring(model, s0, s1, s2, vtr1, vtr2, vtr3, meff, ccel, r, rsqinv, delx, dely, delz,
                 polyhertz, dt, update):
    fs1, fs2, fs3, _, sh = law.spring_tangential(model, (s0, s1, s2), (vtr1, vtr2, vtr3), meff,
                                                 ccel, r, rsqinv, delx, dely, delz, polyhertz,
                                                 dt, update)
    return fs1, fs2, fs3, sh[0], sh[1], sh[2]


@ieee_kernel
def _flat_damping(model, vtr1, vtr2, vtr3, meff, ccel, r):
    return law.damping_tangential(model, (vtr1, vtr2, vtr3), meff, ccel, r)


@dense_kernel
def _contact_forces(model, xall, vall, omegaall, radius, rmass, mask, freeze_bit, shear, irow,
                    jlist, index, n, dt, shearupdate, fx, fy, fz, tor1, tor2, tor3, shear0,
                    shear1, shear2, dx, dy, dz):
    """Pass 3: the law on each listed contact: the force on i, the torque before the radii
    of i and j scale it (pass 4 does: the same products), the new shear (history models;
    ``shear`` is only read here), the separation. Each result has an array of its own (rows
    of one array could overlap as far as LLVM knows)."""
    for m in prange(n):
        k = index[m]
        i = irow[k]
        j = jlist[k]
        delx, dely, delz, rsq = separation(xall, i, j)
        radi = radius[i]
        radj = radius[j]
        meff = law.effective_mass(rmass, mask, i, j, freeze_bit)
        r = sqrt(rsq)
        rinv = 1.0 / r
        rsqinv = 1.0 / rsq
        vnnr, vtr1, vtr2, vtr3 = _flat_velocity(
            vall[i, 0] - vall[j, 0], vall[i, 1] - vall[j, 1], vall[i, 2] - vall[j, 2],
            radi * omegaall[i, 0] + radj * omegaall[j, 0],
            radi * omegaall[i, 1] + radj * omegaall[j, 1],
            radi * omegaall[i, 2] + radj * omegaall[j, 2], delx, dely, delz, rinv, rsqinv)
        ccel, polyhertz = law.normal_force(model, r, rinv, rsqinv, radi, radj, radi + radj,
                                           vnnr, meff)
        if model.history:
            fs1, fs2, fs3, s0, s1, s2 = _flat_spring(
                model, shear[k, 0], shear[k, 1], shear[k, 2], vtr1, vtr2, vtr3, meff, ccel, r,
                rsqinv, delx, dely, delz, polyhertz, dt, shearupdate)
            shear0[m] = s0
            shear1[m] = s1
            shear2[m] = s2
        else:
            fs1, fs2, fs3 = _flat_damping(model, vtr1, vtr2, vtr3, meff, ccel, r)
        fx[m] = delx * ccel + fs1
        fy[m] = dely * ccel + fs2
        fz[m] = delz * ccel + fs3
        tor1[m] = rinv * (dely * fs3 - delz * fs2)
        tor2[m] = rinv * (delz * fs1 - delx * fs3)
        tor3[m] = rinv * (delx * fs2 - dely * fs1)
        dx[m] = delx
        dy[m] = dely
        dz[m] = delz


_contact_forces_serial = serial_variant(_contact_forces)
_separations_serial = serial_variant(_separations)
_forget_apart_serial = serial_variant(_forget_apart)


@kernel
def _scatter(history, results, jlist, index, cfirst, nlocal, newton, radius, fall, tall,
             shear):
    """Pass 4: each contact's force and torques added to its atoms in list order (ghost
    rows only with newton on), the shear history stored. Atom i's sums stay in registers
    over its contacts: no contact of i's writes to row i (j is never i)."""
    for i in range(nlocal):
        m0 = cfirst[i]
        m1 = cfirst[i + 1]
        if m0 == m1:
            continue
        radi = radius[i]
        fi0, fi1, fi2, ti0, ti1, ti2 = _row_sums(fall, tall, i)
        for m in range(m0, m1):
            k = index[m]
            j = jlist[k]
            fx = results[FX, m]
            fy = results[FY, m]
            fz = results[FZ, m]
            tor1 = results[TOR1, m]
            tor2 = results[TOR2, m]
            tor3 = results[TOR3, m]
            fi0 += fx
            fi1 += fy
            fi2 += fz
            ti0 -= radi * tor1
            ti1 -= radi * tor2
            ti2 -= radi * tor3
            if newton or j < nlocal:
                radj = radius[j]
                fall[j, 0] -= fx
                fall[j, 1] -= fy
                fall[j, 2] -= fz
                tall[j, 0] -= radj * tor1
                tall[j, 1] -= radj * tor2
                tall[j, 2] -= radj * tor3
            if history:
                shear[k, 0] = results[NEW_SHEAR0, m]
                shear[k, 1] = results[NEW_SHEAR1, m]
                shear[k, 2] = results[NEW_SHEAR2, m]
        _set_row_sums(fall, tall, i, fi0, fi1, fi2, ti0, ti1, ti2)


@dense_kernel
def _gather(history, results, irow, index, cfirst, flag, contact_of, jfirst, jentries, nrows,
            nlocal, radius, fall, tall, shear):
    """Pass 4 with threads: _scatter's sums, row by row in parallel. A row takes the same
    additions in the same order as _scatter makes them (the same bits at any thread count):
    as the j of an entry of a lower row, then as the i of its own contacts, then as the j of
    a higher row's entries (list order throughout: the list is in row order). A force on j
    is subtracted: adding the negated value is the same IEEE operation."""
    for a in prange(nrows):
        own = a < nlocal
        m = cfirst[a] if own else 0
        m1 = cfirst[a + 1] if own else 0
        p = jfirst[a]
        p1 = jfirst[a + 1]
        ra = radius[a]
        f0, f1, f2, t0, t1, t2 = _row_sums(fall, tall, a)
        while p < p1 or m < m1:
            if p < p1 and (m == m1 or irow[jentries[p]] < a):
                k = jentries[p]
                p += 1
                if flag[k] == 0:
                    continue
                c = contact_of[k]
                sign = -1.0
            else:
                c = m
                m += 1
                sign = 1.0
                if history:
                    k = index[c]
                    shear[k, 0] = results[NEW_SHEAR0, c]
                    shear[k, 1] = results[NEW_SHEAR1, c]
                    shear[k, 2] = results[NEW_SHEAR2, c]
            f0 += sign * results[FX, c]
            f1 += sign * results[FY, c]
            f2 += sign * results[FZ, c]
            t0 -= ra * results[TOR1, c]
            t1 -= ra * results[TOR2, c]
            t2 -= ra * results[TOR3, c]
        _set_row_sums(fall, tall, a, f0, f1, f2, t0, t1, t2)


@kernel
def _row_sums(fall, tall, i):
    """Row i's force and torque, to add to."""
    return fall[i, 0], fall[i, 1], fall[i, 2], tall[i, 0], tall[i, 1], tall[i, 2]


@kernel
def _set_row_sums(fall, tall, i, f0, f1, f2, t0, t1, t2):
    """Row i's force and torque sums stored (no branches: LLVM inlines it)."""
    fall[i, 0] = f0
    fall[i, 1] = f1
    fall[i, 2] = f2
    tall[i, 0] = t0
    tall[i, 1] = t1
    tall[i, 2] = t2


@kernel
def tally_pass(results, irow, jlist, index, n, nlocal, newton, virial, tally, vatom):
    """Pass 5: the virial of pair_forces' n contacts (its ``results``) in list order
    (Pair::ev_tally_xyz), into ``virial`` with ``tally`` (all of it with newton on, else half
    per owned atom: 1.0 * x is x) and per atom into ``vatom`` unless it is None."""
    total = virial.copy()
    scale = 1.0 if newton else 0.5
    for m in range(n):
        k = index[m]
        j = jlist[k]
        terms = _virial_terms(results[FX, m], results[FY, m], results[FZ, m],
                              results[DELX, m], results[DELY, m], results[DELZ, m])
        if tally:
            for _ in range(1 if newton or j >= nlocal else 2):
                for q in range(6):
                    total[q] += scale * terms[q]
        if vatom is not None:
            _tally_atom(vatom, newton, irow[k], j, nlocal, terms)
    for q in range(6):
        virial[q] = total[q]


@kernel
def _spring_divided_by_zero(results, n):
    """With kt = 0 a Coulomb-capped history divides by kt: non-finite shear where LAMMPS's
    loop would divide by zero (raised here as the raising error model does)."""
    for m in range(n):
        for row in (NEW_SHEAR0, NEW_SHEAR1, NEW_SHEAR2):
            if not math.isfinite(results[row, m]):
                raise ZeroDivisionError("division by zero")


@kernel
def pair_forces(model, xall, vall, omegaall, radius, rmass, mask, nlocal, first, jlist, shear,
                touch, fall, tall, dt, freeze_bit, newton, shearupdate, virial, tally, vatom,
                irow, flag, cfirst, results, index, contact_of, jfirst, jentries, threaded,
                threaded_sums):
    """PairGranHooke::compute (model without history), PairGranHookeHistory::compute and
    PairGranHertzHistory::compute: the normal force plus tangential damping capped by Coulomb
    (hooke) or a tangential spring on the shear history (shear[k], touch[k] of list entry k;
    (0, 3) and (0,) without history), rescaled to the Coulomb limit. shearupdate is off during
    setup, as LAMMPS's update->setupflag turns it off. With ``tally`` the pairs' virial is
    summed into ``virial`` (else LAMMPS uses f.r); ``vatom`` (rows as xall, or None: not
    compiled in) receives each pair's per-atom virial. ``fall`` and ``tall`` need ghost rows
    only with newton on. ``irow`` ... ``jentries`` are the work arrays (ContactWork.arrays).
    Returns the number of contacts (their results stay in the work arrays for tally_pass).
    ``threaded`` is pylmp.engine.jit.threaded(): None runs the dense passes serially (the
    parallel variants are then not compiled in); ``threaded_sums`` (jit.threaded_for the
    atoms: None for few) the compaction and the sums row by row in parallel, the same bits
    (its ``jfirst``, ``jentries`` made for it)."""
    history = model.history
    npairs = jlist.shape[0]
    if threaded is None:
        _separations_serial(xall, radius, rmass, irow, jlist, npairs, flag)
        if history:
            _forget_apart_serial(flag, shear, npairs)
    else:
        _separations(xall, radius, rmass, irow, jlist, npairs, flag)
        if history:
            _forget_apart(flag, shear, npairs)
    if threaded_sums is None:
        n = _compact(history, flag, first, nlocal, touch, cfirst, index)
    else:
        n = _compact_threaded(history, flag, first, nlocal, touch, cfirst, index, contact_of)
    if threaded is None:
        _contact_forces_serial(
            model, xall, vall, omegaall, radius, rmass, mask, freeze_bit, shear, irow, jlist,
            index, n, dt, shearupdate, results[FX], results[FY], results[FZ], results[TOR1],
            results[TOR2], results[TOR3], results[NEW_SHEAR0], results[NEW_SHEAR1],
            results[NEW_SHEAR2], results[DELX], results[DELY], results[DELZ])
    else:
        _contact_forces(
            model, xall, vall, omegaall, radius, rmass, mask, freeze_bit, shear, irow, jlist,
            index, n, dt, shearupdate, results[FX], results[FY], results[FZ], results[TOR1],
            results[TOR2], results[TOR3], results[NEW_SHEAR0], results[NEW_SHEAR1],
            results[NEW_SHEAR2], results[DELX], results[DELY], results[DELZ])
    if history and model.kt == 0.0:
        _spring_divided_by_zero(results, n)
    if threaded_sums is None:
        _scatter(history, results, jlist, index, cfirst, nlocal, newton, radius, fall, tall,
                 shear)
    else:
        _gather(history, results, irow, index, cfirst, flag, contact_of, jfirst, jentries,
                fall.shape[0] if newton else nlocal, nlocal, radius, fall, tall, shear)
    if tally or vatom is not None:
        tally_pass(results, irow, jlist, index, n, nlocal, newton, virial, tally, vatom)
    return n


@kernel
def pair_single(model, xall, vall, omegaall, radius, rmass, mask, pi, pj, rsqs, shears, fforce,
                svector, freeze_bit):
    """PairGranHooke::single, PairGranHookeHistory::single and PairGranHertzHistory::single
    for each (pi[m], pj[m]) at squared distance rsqs[m], with the pair's current shear
    displacement shears[m] (history models; not rotated, not updated)."""
    for m in range(pi.shape[0]):
        i = pi[m]
        j = pj[m]
        rsq = rsqs[m]
        radi = radius[i]
        radj = radius[j]
        radsum = radi + radj
        for q in range(10):
            svector[m, q] = 0.0
        fforce[m] = 0.0
        if rsq >= radsum * radsum:
            continue
        r = math.sqrt(rsq)
        rinv = 1.0 / r
        rsqinv = 1.0 / rsq
        delx, dely, delz, _ = separation(xall, i, j)
        vnnr, vn, vt, vtr = law.relative_velocity(vall, omegaall, i, j, radi, radj, delx, dely,
                                                  delz, rinv, rsqinv)
        meff = law.effective_mass(rmass, mask, i, j, freeze_bit)
        ccel, polyhertz = law.normal_force(model, r, rinv, rsqinv, radi, radj, radsum, vnnr,
                                           meff)
        fforce[m] = ccel
        if model.history:
            fs1, fs2, fs3, fs, _ = law.spring_tangential(
                model, (shears[m, 0], shears[m, 1], shears[m, 2]), vtr, meff, ccel, r, rsqinv,
                delx, dely, delz, polyhertz, 0.0, False)
        else:
            fs1, fs2, fs3 = law.damping_tangential(model, vtr, meff, ccel, r)
            fs = math.sqrt(fs1 * fs1 + fs2 * fs2 + fs3 * fs3)
        svector[m, 0] = fs1
        svector[m, 1] = fs2
        svector[m, 2] = fs3
        svector[m, 3] = fs
        svector[m, 4] = vn[0]
        svector[m, 5] = vn[1]
        svector[m, 6] = vn[2]
        svector[m, 7] = vt[0]
        svector[m, 8] = vt[1]
        svector[m, 9] = vt[2]
