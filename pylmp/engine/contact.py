"""Granular pair kernels: gran/hooke, gran/hooke/history, gran/hertz/history (numba).

The loops of src/GRANULAR/pair_gran_hooke.cpp, pair_gran_hooke_history.cpp and
pair_gran_hertz_history.cpp around the contact law of pylmp.engine.law (its pair form), in
their order of operations (a*b*c is (a*b)*c, 1/r and 1/r^2 computed once), so each pair's
force is LAMMPS's to the last bit. Rows are owned atoms then ghosts (pylmp.engine.neighbor);
forces on ghost rows are kept only with newton on and added to their owners afterwards.

The per-atom virial (Pair::ev_tally_xyz with vflag_atom, for compute stress/atom) is a
specialisation of ``pair_forces``: passed ``vatom=None`` numba prunes the tally at compile time,
so the steps and scenes that need no per-atom virial run the kernel they always ran.

``pair_single`` is the styles' single(): the normal force factor and the 10 extra
per-contact values compute pair/local reports (tangential force on I and its magnitude, normal
and tangential relative velocity), without touching the shear history.
"""

from __future__ import annotations

import math

from . import law
from .jit import kernel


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


@kernel
def pair_forces(model, xall, vall, omegaall, radius, rmass, mask, nlocal, first, jlist, shear,
                touch, fall, tall, dt, freeze_bit, newton, shearupdate, virial, tally, vatom):
    """PairGranHooke::compute (model without history), PairGranHookeHistory::compute and
    PairGranHertzHistory::compute: the normal force plus tangential damping capped by Coulomb
    (hooke) or a tangential spring on the shear history (shear[k], touch[k] of list entry k;
    (0, 3) and (0,) without history), rescaled to the Coulomb limit. shearupdate is off during
    setup, as LAMMPS's update->setupflag turns it off. With ``tally`` the pairs' virial is
    summed into ``virial`` (else LAMMPS uses f.r); ``vatom`` (rows as xall, or None: not
    compiled in) receives each pair's per-atom virial."""
    history = model.history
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
                if history:
                    touch[k] = False
                    shear[k, 0] = 0.0
                    shear[k, 1] = 0.0
                    shear[k, 2] = 0.0
                continue
            r = math.sqrt(rsq)
            rinv = 1.0 / r
            rsqinv = 1.0 / rsq

            vnnr, _, _, vtr = law.relative_velocity(vall, omegaall, i, j, radi, radj, delx, dely,
                                                    delz, rinv, rsqinv)
            meff = law.effective_mass(rmass, mask, i, j, freeze_bit)
            ccel, polyhertz = law.normal_force(model, r, rinv, rsqinv, radi, radj, radsum,
                                               vnnr, meff)
            if history:
                touch[k] = True
                fs1, fs2, fs3, _, sh = law.spring_tangential(
                    model, (shear[k, 0], shear[k, 1], shear[k, 2]), vtr, meff, ccel, r,
                    rsqinv, delx, dely, delz, polyhertz, dt, shearupdate)
                shear[k, 0] = sh[0]
                shear[k, 1] = sh[1]
                shear[k, 2] = sh[2]
            else:
                fs1, fs2, fs3 = law.damping_tangential(model, vtr, meff, ccel, r)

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
            if vatom is not None:
                _tally_atom(vatom, newton, i, j, nlocal, fx, fy, fz, delx, dely, delz)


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
