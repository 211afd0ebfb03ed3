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
def _tally(virial, newton, j_owned, fx, fy, fz, delx, dely, delz):
    """Pair::ev_tally_xyz, global virial: all of it with newton on, else half per owned atom."""
    v0 = delx * fx
    v1 = dely * fy
    v2 = delz * fz
    v3 = delx * fy
    v4 = delx * fz
    v5 = dely * fz
    if newton:
        virial[0] += v0
        virial[1] += v1
        virial[2] += v2
        virial[3] += v3
        virial[4] += v4
        virial[5] += v5
    else:
        for _ in range(2 if j_owned else 1):
            virial[0] += 0.5 * v0
            virial[1] += 0.5 * v1
            virial[2] += 0.5 * v2
            virial[3] += 0.5 * v3
            virial[4] += 0.5 * v4
            virial[5] += 0.5 * v5


@kernel
def _tally_atom(vatom, newton, i, j, nlocal, fx, fy, fz, delx, dely, delz):
    """Pair::ev_tally_xyz, per-atom virial: half of the pair's to each of i and j that is
    owned, or to both (ghost rows too) with newton on."""
    v0 = delx * fx
    v1 = dely * fy
    v2 = delz * fz
    v3 = delx * fy
    v4 = delx * fz
    v5 = dely * fz
    if newton or i < nlocal:
        vatom[i, 0] += 0.5 * v0
        vatom[i, 1] += 0.5 * v1
        vatom[i, 2] += 0.5 * v2
        vatom[i, 3] += 0.5 * v3
        vatom[i, 4] += 0.5 * v4
        vatom[i, 5] += 0.5 * v5
    if newton or j < nlocal:
        vatom[j, 0] += 0.5 * v0
        vatom[j, 1] += 0.5 * v1
        vatom[j, 2] += 0.5 * v2
        vatom[j, 3] += 0.5 * v3
        vatom[j, 4] += 0.5 * v4
        vatom[j, 5] += 0.5 * v5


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


# The pair kernel runs in three passes so that the contact arithmetic, the bulk of the work,
# runs in a loop LLVM vectorises: (1) _touching tests each list entry's distance and lists the
# touching pairs (atom rows and list entry); (2) _contact_forces gathers each listed pair's
# values and applies the law (independent iterations: pylmp.engine.jit.dense_kernel); (3)
# _scatter adds the forces to the atoms in list order, the order LAMMPS's loop adds them in,
# so every sum is LAMMPS's to the last bit. Pass 2 recomputes the separation from the
# positions with pass 1's expressions (the same bits).
# rows of ``results``: pass 2's
FX, FY, FZ, TORI1, TORI2, TORI3, TORJ1, TORJ2, TORJ3, NEW_SHEAR0, NEW_SHEAR1, NEW_SHEAR2 = (
    range(12))
NRESULTS = 12
# rows of ``index``: atom rows i and j, list entry k
PAIR_I, PAIR_J, PAIR_K = range(3)


class ContactWork:
    """The pair kernel's contact arrays, kept from step to step (grown as needed)."""

    def __init__(self):
        self.results = np.zeros((NRESULTS, 0))
        self.index = np.zeros((3, 0), np.int64)

    def arrays(self, npairs: int):
        """(results, index) with room for ``npairs`` contacts."""
        if self.index.shape[1] < npairs:
            capacity = max(npairs, int(1.25 * self.index.shape[1]))
            self.results = np.zeros((NRESULTS, capacity))
            self.index = np.zeros((3, capacity), np.int64)
        return self.results, self.index


@kernel
def _touching(history, xall, radius, rmass, nlocal, first, jlist, shear, touch, index):
    """Pass 1: the list entries whose grains overlap, listed in ``index`` (returns how many);
    entries apart lose their shear history. A zero distance raises as the 1/r of LAMMPS's
    loop divides by zero, a zero mass sum as the effective mass's division would."""
    n = 0
    for i in range(nlocal):
        xtmp = xall[i, 0]
        ytmp = xall[i, 1]
        ztmp = xall[i, 2]
        radi = radius[i]
        for k in range(first[i], first[i + 1]):
            j = jlist[k]
            delx = xtmp - xall[j, 0]
            dely = ytmp - xall[j, 1]
            delz = ztmp - xall[j, 2]
            rsq = delx * delx + dely * dely + delz * delz
            radsum = radi + radius[j]
            # branch-free: about half the entries of a dense pack touch (a branch on it
            # mispredicts)
            touching = not rsq >= radsum * radsum   # a NaN distance counts as touching, as in C++
            if history:
                touch[k] = touching
                shear[k, 0] = shear[k, 0] if touching else 0.0
                shear[k, 1] = shear[k, 1] if touching else 0.0
                shear[k, 2] = shear[k, 2] if touching else 0.0
            if touching & ((rsq == 0.0) | (rmass[i] + rmass[j] == 0.0)):
                raise ZeroDivisionError("division by zero")
            index[PAIR_I, n] = i
            index[PAIR_J, n] = j
            index[PAIR_K, n] = k
            n += touching
    return n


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
def _contact_forces(model, xall, vall, omegaall, radius, rmass, mask, freeze_bit, shear, index, n,
                    dt, shearupdate, fx, fy, fz, tori1, tori2, tori3, torj1, torj2, torj3,
                    shear0, shear1, shear2):
    """Pass 2: the law on each listed contact: the force on i, the torques' radius-scaled
    parts on i and j, the new shear (history models; ``shear`` is only read here). Each
    result has an array of its own (rows of one array could overlap as far as LLVM knows)."""
    for m in prange(n):
        i = index[PAIR_I, m]
        j = index[PAIR_J, m]
        delx = xall[i, 0] - xall[j, 0]
        dely = xall[i, 1] - xall[j, 1]
        delz = xall[i, 2] - xall[j, 2]
        rsq = delx * delx + dely * dely + delz * delz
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
            k = index[PAIR_K, m]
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
        tor1 = rinv * (dely * fs3 - delz * fs2)
        tor2 = rinv * (delz * fs1 - delx * fs3)
        tor3 = rinv * (delx * fs2 - dely * fs1)
        tori1[m] = radi * tor1
        tori2[m] = radi * tor2
        tori3[m] = radi * tor3
        torj1[m] = radj * tor1
        torj2[m] = radj * tor2
        torj3[m] = radj * tor3


_contact_forces_serial = serial_variant(_contact_forces)


@kernel
def _scatter(history, xall, results, index, n, nlocal, newton, fall, tall, shear, touch, virial,
             tally, vatom):
    """Pass 3: each contact's force and torques added to its atoms in list order (ghost
    rows only with newton on), the shear history stored, the virial tallied (per atom too
    into ``vatom`` unless it is None)."""
    for m in range(n):
        i = index[PAIR_I, m]
        j = index[PAIR_J, m]
        fx = results[FX, m]
        fy = results[FY, m]
        fz = results[FZ, m]
        fall[i, 0] += fx
        fall[i, 1] += fy
        fall[i, 2] += fz
        tall[i, 0] -= results[TORI1, m]
        tall[i, 1] -= results[TORI2, m]
        tall[i, 2] -= results[TORI3, m]
        if newton or j < nlocal:
            fall[j, 0] -= fx
            fall[j, 1] -= fy
            fall[j, 2] -= fz
            tall[j, 0] -= results[TORJ1, m]
            tall[j, 1] -= results[TORJ2, m]
            tall[j, 2] -= results[TORJ3, m]
        if history:
            k = index[PAIR_K, m]
            touch[k] = True
            shear[k, 0] = results[NEW_SHEAR0, m]
            shear[k, 1] = results[NEW_SHEAR1, m]
            shear[k, 2] = results[NEW_SHEAR2, m]
        if tally:
            _tally(virial, newton, j < nlocal, fx, fy, fz, xall[i, 0] - xall[j, 0],
                   xall[i, 1] - xall[j, 1], xall[i, 2] - xall[j, 2])
        if vatom is not None:
            _tally_atom(vatom, newton, i, j, nlocal, fx, fy, fz, xall[i, 0] - xall[j, 0],
                        xall[i, 1] - xall[j, 1], xall[i, 2] - xall[j, 2])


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
                results, index, threaded):
    """PairGranHooke::compute (model without history), PairGranHookeHistory::compute and
    PairGranHertzHistory::compute: the normal force plus tangential damping capped by Coulomb
    (hooke) or a tangential spring on the shear history (shear[k], touch[k] of list entry k;
    (0, 3) and (0,) without history), rescaled to the Coulomb limit. shearupdate is off during
    setup, as LAMMPS's update->setupflag turns it off. With ``tally`` the pairs' virial is
    summed into ``virial`` (else LAMMPS uses f.r); ``vatom`` (rows as xall, or None: not
    compiled in) receives each pair's per-atom virial. ``results`` and ``index`` are the
    contact arrays (ContactWork) with room for every list entry. ``threaded`` is
    pylmp.engine.jit.threaded(): None runs the contact pass serially (the parallel variant is
    then not compiled in)."""
    history = model.history
    n = _touching(history, xall, radius, rmass, nlocal, first, jlist, shear, touch, index)
    if threaded is None:
        _contact_forces_serial(model, xall, vall, omegaall, radius, rmass, mask, freeze_bit,
                               shear, index, n, dt, shearupdate, results[FX], results[FY],
                               results[FZ], results[TORI1], results[TORI2], results[TORI3],
                               results[TORJ1], results[TORJ2], results[TORJ3],
                               results[NEW_SHEAR0], results[NEW_SHEAR1], results[NEW_SHEAR2])
    else:
        _contact_forces(model, xall, vall, omegaall, radius, rmass, mask, freeze_bit, shear,
                        index, n, dt, shearupdate, results[FX], results[FY], results[FZ],
                        results[TORI1], results[TORI2], results[TORI3], results[TORJ1],
                        results[TORJ2], results[TORJ3], results[NEW_SHEAR0],
                        results[NEW_SHEAR1], results[NEW_SHEAR2])
    if history and model.kt == 0.0:
        _spring_divided_by_zero(results, n)
    _scatter(history, xall, results, index, n, nlocal, newton, fall, tall, shear, touch,
             virial, tally, vatom)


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
        delx = xall[i, 0] - xall[j, 0]
        dely = xall[i, 1] - xall[j, 1]
        delz = xall[i, 2] - xall[j, 2]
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
