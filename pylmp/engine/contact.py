"""Granular pair kernels: gran/hooke, gran/hooke/history, gran/hertz/history (numba).

The arithmetic follows src/GRANULAR/pair_gran_hooke.cpp, pair_gran_hooke_history.cpp and
pair_gran_hertz_history.cpp term by term and in their order of operations (a*b*c is (a*b)*c,
1/r and 1/r^2 computed once), so each pair's force is LAMMPS's to the last bit. Rows are
owned atoms then ghosts (pylmp.engine.neighbor); forces on ghost rows are kept only with newton
on and added to their owners afterwards.

The ``*_single`` kernels are the styles' single(): the normal force factor and the 10 extra
per-contact values compute pair/local reports (tangential force on I and its magnitude, normal
and tangential relative velocity), without touching the shear history.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _meff(rmass, mask, i, j, freeze_bit):
    """Effective mass; a frozen grain counts as immovable (the other's mass)."""
    mi = rmass[i]
    mj = rmass[j]
    meff = mi * mj / (mi + mj)
    if mask[i] & freeze_bit:
        meff = mj
    if mask[j] & freeze_bit:
        meff = mi
    return meff


@njit(cache=True)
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


@njit(cache=True)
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


@njit(cache=True)
def hooke(xall, vall, wall, radius, rmass, mask, nlocal, first, jlist, fall, tall,
          kn, gamman, gammat, xmu, freeze_bit, newton, limit_damping, virial, tally):
    """PairGranHooke::compute: Hookean normal force, tangential damping capped by Coulomb.
    With ``tally`` the pairs' virial is summed into ``virial`` (else LAMMPS uses f.r)."""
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
            radj = radius[j]
            radsum = radi + radj
            if rsq >= radsum * radsum:
                continue
            r = math.sqrt(rsq)
            rinv = 1.0 / r
            rsqinv = 1.0 / rsq

            vr1 = vall[i, 0] - vall[j, 0]
            vr2 = vall[i, 1] - vall[j, 1]
            vr3 = vall[i, 2] - vall[j, 2]
            vnnr = vr1 * delx + vr2 * dely + vr3 * delz
            vn1 = delx * vnnr * rsqinv
            vn2 = dely * vnnr * rsqinv
            vn3 = delz * vnnr * rsqinv
            vt1 = vr1 - vn1
            vt2 = vr2 - vn2
            vt3 = vr3 - vn3
            wr1 = (radi * wall[i, 0] + radj * wall[j, 0]) * rinv
            wr2 = (radi * wall[i, 1] + radj * wall[j, 1]) * rinv
            wr3 = (radi * wall[i, 2] + radj * wall[j, 2]) * rinv

            meff = _meff(rmass, mask, i, j, freeze_bit)
            damp = meff * gamman * vnnr * rsqinv
            ccel = kn * (radsum - r) * rinv - damp
            if limit_damping and ccel < 0.0:
                ccel = 0.0

            vtr1 = vt1 - (delz * wr2 - dely * wr3)
            vtr2 = vt2 - (delx * wr3 - delz * wr1)
            vtr3 = vt3 - (dely * wr1 - delx * wr2)
            vrel = vtr1 * vtr1 + vtr2 * vtr2 + vtr3 * vtr3
            vrel = math.sqrt(vrel)

            fn = xmu * abs(ccel * r)
            fs = meff * gammat * vrel
            if vrel != 0.0:
                ft = min(fn, fs) / vrel
            else:
                ft = 0.0
            fs1 = -ft * vtr1
            fs2 = -ft * vtr2
            fs3 = -ft * vtr3

            fx = delx * ccel + fs1
            fy = dely * ccel + fs2
            fz = delz * ccel + fs3
            fall[i, 0] += fx
            fall[i, 1] += fy
            fall[i, 2] += fz
            tor1 = rinv * (dely * fs3 - delz * fs2)
            tor2 = rinv * (delz * fs1 - delx * fs3)
            tor3 = rinv * (delx * fs2 - dely * fs1)
            tall[i, 0] -= radi * tor1
            tall[i, 1] -= radi * tor2
            tall[i, 2] -= radi * tor3
            if newton or j < nlocal:
                fall[j, 0] -= fx
                fall[j, 1] -= fy
                fall[j, 2] -= fz
                tall[j, 0] -= radj * tor1
                tall[j, 1] -= radj * tor2
                tall[j, 2] -= radj * tor3
            if tally:
                _tally(virial, newton, j < nlocal, fx, fy, fz, delx, dely, delz)


@njit(cache=True)
def shear_history(xall, vall, wall, radius, rmass, mask, nlocal, first, jlist, shear, touch,
                  fall, tall, kn, kt, gamman, gammat, xmu, dt, freeze_bit, newton,
                  limit_damping, shearupdate, hertz, virial):
    """PairGranHookeHistory::compute (hertz=False) and PairGranHertzHistory::compute
    (hertz=True): normal force plus tangential spring (shear history) and damping, rescaled
    to the Coulomb limit. shear[k] and touch[k] belong to list entry k; shearupdate is off
    during setup, as LAMMPS's update->setupflag turns it off. The pairs' virial is summed
    into ``virial``."""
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
            radj = radius[j]
            radsum = radi + radj
            if rsq >= radsum * radsum:
                touch[k] = False
                shear[k, 0] = 0.0
                shear[k, 1] = 0.0
                shear[k, 2] = 0.0
                continue
            r = math.sqrt(rsq)
            rinv = 1.0 / r
            rsqinv = 1.0 / rsq

            vr1 = vall[i, 0] - vall[j, 0]
            vr2 = vall[i, 1] - vall[j, 1]
            vr3 = vall[i, 2] - vall[j, 2]
            vnnr = vr1 * delx + vr2 * dely + vr3 * delz
            vn1 = delx * vnnr * rsqinv
            vn2 = dely * vnnr * rsqinv
            vn3 = delz * vnnr * rsqinv
            vt1 = vr1 - vn1
            vt2 = vr2 - vn2
            vt3 = vr3 - vn3
            wr1 = (radi * wall[i, 0] + radj * wall[j, 0]) * rinv
            wr2 = (radi * wall[i, 1] + radj * wall[j, 1]) * rinv
            wr3 = (radi * wall[i, 2] + radj * wall[j, 2]) * rinv

            meff = _meff(rmass, mask, i, j, freeze_bit)
            damp = meff * gamman * vnnr * rsqinv
            ccel = kn * (radsum - r) * rinv - damp
            polyhertz = 1.0
            if hertz:
                polyhertz = math.sqrt((radsum - r) * radi * radj / radsum)
                ccel *= polyhertz
            if limit_damping and ccel < 0.0:
                ccel = 0.0

            vtr1 = vt1 - (delz * wr2 - dely * wr3)
            vtr2 = vt2 - (delx * wr3 - delz * wr1)
            vtr3 = vt3 - (dely * wr1 - delx * wr2)

            touch[k] = True
            if shearupdate:
                shear[k, 0] += vtr1 * dt
                shear[k, 1] += vtr2 * dt
                shear[k, 2] += vtr3 * dt
            shrmag = math.sqrt(shear[k, 0] * shear[k, 0] + shear[k, 1] * shear[k, 1]
                               + shear[k, 2] * shear[k, 2])
            rsht = shear[k, 0] * delx + shear[k, 1] * dely + shear[k, 2] * delz
            rsht *= rsqinv
            if shearupdate:
                shear[k, 0] -= rsht * delx
                shear[k, 1] -= rsht * dely
                shear[k, 2] -= rsht * delz

            if hertz:
                fs1 = -polyhertz * (kt * shear[k, 0] + meff * gammat * vtr1)
                fs2 = -polyhertz * (kt * shear[k, 1] + meff * gammat * vtr2)
                fs3 = -polyhertz * (kt * shear[k, 2] + meff * gammat * vtr3)
            else:
                fs1 = -(kt * shear[k, 0] + meff * gammat * vtr1)
                fs2 = -(kt * shear[k, 1] + meff * gammat * vtr2)
                fs3 = -(kt * shear[k, 2] + meff * gammat * vtr3)

            fs = math.sqrt(fs1 * fs1 + fs2 * fs2 + fs3 * fs3)
            fn = xmu * abs(ccel * r)
            if fs > fn:
                if shrmag != 0.0:
                    shear[k, 0] = (fn / fs) * (shear[k, 0] + meff * gammat * vtr1 / kt) - \
                        meff * gammat * vtr1 / kt
                    shear[k, 1] = (fn / fs) * (shear[k, 1] + meff * gammat * vtr2 / kt) - \
                        meff * gammat * vtr2 / kt
                    shear[k, 2] = (fn / fs) * (shear[k, 2] + meff * gammat * vtr3 / kt) - \
                        meff * gammat * vtr3 / kt
                    fs1 *= fn / fs
                    fs2 *= fn / fs
                    fs3 *= fn / fs
                else:
                    fs1 = 0.0
                    fs2 = 0.0
                    fs3 = 0.0

            fx = delx * ccel + fs1
            fy = dely * ccel + fs2
            fz = delz * ccel + fs3
            fall[i, 0] += fx
            fall[i, 1] += fy
            fall[i, 2] += fz
            tor1 = rinv * (dely * fs3 - delz * fs2)
            tor2 = rinv * (delz * fs1 - delx * fs3)
            tor3 = rinv * (delx * fs2 - dely * fs1)
            tall[i, 0] -= radi * tor1
            tall[i, 1] -= radi * tor2
            tall[i, 2] -= radi * tor3
            if newton or j < nlocal:
                fall[j, 0] -= fx
                fall[j, 1] -= fy
                fall[j, 2] -= fz
                tall[j, 0] -= radj * tor1
                tall[j, 1] -= radj * tor2
                tall[j, 2] -= radj * tor3
            _tally(virial, newton, j < nlocal, fx, fy, fz, delx, dely, delz)


@njit(cache=True)
def _relative(xall, vall, wall, radius, i, j, rsq, out):
    """Shared head of single(): r, 1/r, 1/r^2, del, vnnr, vn, vt, vtr into out[0:17]."""
    radi = radius[i]
    radj = radius[j]
    r = math.sqrt(rsq)
    rinv = 1.0 / r
    rsqinv = 1.0 / rsq
    vr1 = vall[i, 0] - vall[j, 0]
    vr2 = vall[i, 1] - vall[j, 1]
    vr3 = vall[i, 2] - vall[j, 2]
    delx = xall[i, 0] - xall[j, 0]
    dely = xall[i, 1] - xall[j, 1]
    delz = xall[i, 2] - xall[j, 2]
    vnnr = vr1 * delx + vr2 * dely + vr3 * delz
    vn1 = delx * vnnr * rsqinv
    vn2 = dely * vnnr * rsqinv
    vn3 = delz * vnnr * rsqinv
    vt1 = vr1 - vn1
    vt2 = vr2 - vn2
    vt3 = vr3 - vn3
    wr1 = (radi * wall[i, 0] + radj * wall[j, 0]) * rinv
    wr2 = (radi * wall[i, 1] + radj * wall[j, 1]) * rinv
    wr3 = (radi * wall[i, 2] + radj * wall[j, 2]) * rinv
    out[0] = r
    out[1] = rinv
    out[2] = rsqinv
    out[3] = vnnr
    out[4] = vn1
    out[5] = vn2
    out[6] = vn3
    out[7] = vt1
    out[8] = vt2
    out[9] = vt3
    out[10] = vt1 - (delz * wr2 - dely * wr3)
    out[11] = vt2 - (delx * wr3 - delz * wr1)
    out[12] = vt3 - (dely * wr1 - delx * wr2)
    out[13] = delx
    out[14] = dely
    out[15] = delz


@njit(cache=True)
def hooke_single(xall, vall, wall, radius, rmass, mask, pi, pj, rsqs, fforce, svector,
                 kn, gamman, gammat, xmu, freeze_bit, limit_damping):
    """PairGranHooke::single for each (pi[m], pj[m]) at squared distance rsqs[m]."""
    h = np.empty(16)
    for m in range(pi.shape[0]):
        i = pi[m]
        j = pj[m]
        rsq = rsqs[m]
        radsum = radius[i] + radius[j]
        for q in range(10):
            svector[m, q] = 0.0
        fforce[m] = 0.0
        if rsq >= radsum * radsum:
            continue
        _relative(xall, vall, wall, radius, i, j, rsq, h)
        r = h[0]
        meff = _meff(rmass, mask, i, j, freeze_bit)
        damp = meff * gamman * h[3] * h[2]
        ccel = kn * (radsum - r) * h[1] - damp
        if limit_damping and ccel < 0.0:
            ccel = 0.0
        vtr1 = h[10]
        vtr2 = h[11]
        vtr3 = h[12]
        vrel = vtr1 * vtr1 + vtr2 * vtr2 + vtr3 * vtr3
        vrel = math.sqrt(vrel)
        fn = xmu * abs(ccel * r)
        fs = meff * gammat * vrel
        if vrel != 0.0:
            ft = min(fn, fs) / vrel
        else:
            ft = 0.0
        fforce[m] = ccel
        svector[m, 0] = -ft * vtr1
        svector[m, 1] = -ft * vtr2
        svector[m, 2] = -ft * vtr3
        svector[m, 3] = math.sqrt(svector[m, 0] * svector[m, 0] + svector[m, 1] * svector[m, 1]
                                  + svector[m, 2] * svector[m, 2])
        for q in range(6):
            svector[m, 4 + q] = h[4 + q]


@njit(cache=True)
def history_single(xall, vall, wall, radius, rmass, mask, pi, pj, rsqs, shears, fforce,
                   svector, kn, kt, gamman, gammat, xmu, freeze_bit, limit_damping, hertz):
    """PairGranHookeHistory::single / PairGranHertzHistory::single with the pair's current
    shear displacement shears[m] (not rotated, not updated)."""
    h = np.empty(16)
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
        _relative(xall, vall, wall, radius, i, j, rsq, h)
        r = h[0]
        meff = _meff(rmass, mask, i, j, freeze_bit)
        damp = meff * gamman * h[3] * h[2]
        ccel = kn * (radsum - r) * h[1] - damp
        polyhertz = 1.0
        if hertz:
            polyhertz = math.sqrt((radsum - r) * radi * radj / radsum)
            ccel *= polyhertz
        if limit_damping and ccel < 0.0:
            ccel = 0.0
        vtr1 = h[10]
        vtr2 = h[11]
        vtr3 = h[12]
        s0 = shears[m, 0]
        s1 = shears[m, 1]
        s2 = shears[m, 2]
        shrmag = math.sqrt(s0 * s0 + s1 * s1 + s2 * s2)
        if hertz:
            fs1 = -polyhertz * (kt * s0 + meff * gammat * vtr1)
            fs2 = -polyhertz * (kt * s1 + meff * gammat * vtr2)
            fs3 = -polyhertz * (kt * s2 + meff * gammat * vtr3)
        else:
            fs1 = -(kt * s0 + meff * gammat * vtr1)
            fs2 = -(kt * s1 + meff * gammat * vtr2)
            fs3 = -(kt * s2 + meff * gammat * vtr3)
        fs = math.sqrt(fs1 * fs1 + fs2 * fs2 + fs3 * fs3)
        fn = xmu * abs(ccel * r)
        if fs > fn:
            if shrmag != 0.0:
                fs1 *= fn / fs
                fs2 *= fn / fs
                fs3 *= fn / fs
                fs *= fn / fs
            else:
                fs1 = 0.0
                fs2 = 0.0
                fs3 = 0.0
                fs = 0.0
        fforce[m] = ccel
        svector[m, 0] = fs1
        svector[m, 1] = fs2
        svector[m, 2] = fs3
        svector[m, 3] = fs
        for q in range(6):
            svector[m, 4 + q] = h[4 + q]
