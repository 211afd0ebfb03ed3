"""pair_style granular's contact law: the sub-models of LAMMPS's GranularModel (numba).

Semantics and order of operations from src/GRANULAR/granular_model.cpp
(GranularModel::check_contact, calculate_forces) and its sub-models
gran_sub_mod_normal.cpp, gran_sub_mod_damping.cpp, gran_sub_mod_tangential.cpp,
gran_sub_mod_rolling.cpp, gran_sub_mod_twisting.cpp, as the 22 Jul 2025 release computes them
(MathExtra's 3-vector helpers spelled out: scale3(s, v) is s * v[k], len3 the square root of
the sum of squares in index order).

A type pair's model travels as one row of two tables made once at run init
(pylmp.styles.pair.granular): ``codes`` (which sub-model, the history layout) and ``params``
(the sub-models' coefficients after LAMMPS's coeffs_to_local and init). Each sub-model is a
small function; ``contact`` combines them in GranularModel::calculate_forces's order. History
values live in one row per neighbor-list entry, at each sub-model's history index.
"""

from __future__ import annotations

import math

import numpy as np

from .jit import ieee_kernel, kernel
from .law import effective_mass

# codes: one row per model
(C_NORMAL, C_DAMPING, C_TANGENTIAL, C_MINDLIN_FORCE, C_MINDLIN_RESCALE, C_ROLLING,
 C_TWISTING, C_LIMIT_DAMPING, C_CONTACT_RADIUS, C_TANGENTIAL_INDEX, C_ROLLING_INDEX,
 C_TWISTING_INDEX) = range(12)
NCODES = 12
# params: one row per model
(P_KN, P_DAMP, P_COHESION, P_EMIX, P_KT, P_XT, P_MU, P_KROLL, P_GAMMAROLL, P_MUROLL,
 P_KTWIST, P_DAMPTWIST, P_MUTWIST) = range(13)
NPARAMS = 13

NORMAL_HOOKE, NORMAL_HERTZ, NORMAL_HERTZ_MATERIAL, NORMAL_DMT, NORMAL_JKR = range(5)
DAMPING_VELOCITY, DAMPING_MASS_VELOCITY, DAMPING_VISCOELASTIC, DAMPING_TSUJI = range(4)
TANGENTIAL_LINEAR_NOHISTORY, TANGENTIAL_LINEAR_HISTORY, TANGENTIAL_MINDLIN = range(3)
ROLLING_NONE, ROLLING_SDS = range(2)
TWISTING_NONE, TWISTING_MARSHALL, TWISTING_SDS = range(3)

EPSILON = 1e-10
MY_PI = 3.14159265358979323846
MY_2PI = 6.28318530717958647692
TWOTHIRDS = 2.0 / 3.0
JKRPREFIX = 1.2277228507842888        # cbrt(3 PI^2 / 16)
PI27SQ = 266.47931882941264802866     # 27 PI^2
THREEROOT3 = 5.19615242270663202362   # 3 sqrt(3)
SIXROOT6 = 14.69693845669906728801    # 6 sqrt(6)
INVROOT6 = 0.40824829046386307274     # 1 / sqrt(6)


# -- geometry helpers ---------------------------------------------------------------------------
@ieee_kernel
def _len3(a0, a1, a2):
    return math.sqrt(a0 * a0 + a1 * a1 + a2 * a2)


@ieee_kernel
def _scale3(s, a0, a1, a2):
    """MathExtra::scale3: s * a."""
    return s * a0, s * a1, s * a2


@ieee_kernel
def _rotate_rescale(v0, v1, v2, n0, n1, n2):
    """GranSubMod::rotate_rescale_vec: v projected onto the plane normal to n, its old length
    restored."""
    rsht = v0 * n0 + v1 * n1 + v2 * n2
    shrmag = _len3(v0, v1, v2)
    v0 = v0 - rsht * n0
    v1 = v1 - rsht * n1
    v2 = v2 - rsht * n2
    prjmag = _len3(v0, v1, v2)
    return _scale3(shrmag / prjmag if prjmag > 0 else 0.0, v0, v1, v2)


# -- normal models (gran_sub_mod_normal.cpp) ----------------------------------------------------
@ieee_kernel
def jkr_pulloff_distance(reff, cohesion, emix):
    """GranSubModNormalJKR::pulloff_distance (positive: beyond the radius sum)."""
    if reff <= 0:
        return 0.0
    return JKRPREFIX * np.cbrt(reff * cohesion * cohesion / (emix * emix))


@ieee_kernel
def touches(codes, params, m, rsq, radsum, reff, touch_prev):
    """GranSubModNormal::touch; JKR keeps a contact until the pull-off distance."""
    if codes[m, C_NORMAL] == NORMAL_JKR and touch_prev:
        dist = radsum + jkr_pulloff_distance(reff, params[m, P_COHESION], params[m, P_EMIX])
        return rsq < dist * dist
    return rsq < radsum * radsum


@ieee_kernel
def _jkr_contact_radius(reff, dR, cohesion, emix):
    r2 = reff * reff
    dR2 = dR * dR
    t0 = cohesion * cohesion * r2 * r2 * emix
    t1 = PI27SQ * t0
    t2 = 8.0 * dR * dR2 * emix * emix * emix
    t3 = 4.0 * dR2 * emix
    # MAX(0, x) as C's macro: x unless 0 > x
    sqrt1 = t0 * (t1 + 2.0 * t2)
    sqrt1 = 0.0 if 0.0 > sqrt1 else sqrt1
    t4 = np.cbrt(t1 + t2 + THREEROOT3 * MY_PI * math.sqrt(sqrt1))
    t5 = t3 / t4 + t4 / emix
    sqrt2 = 2.0 * dR + t5
    sqrt2 = 0.0 if 0.0 > sqrt2 else sqrt2
    t6 = math.sqrt(sqrt2)
    sqrt3 = 4.0 * dR - t5 + SIXROOT6 * cohesion * MY_PI * r2 / (emix * t6)
    sqrt3 = 0.0 if 0.0 > sqrt3 else sqrt3
    return INVROOT6 * (t6 + math.sqrt(sqrt3))


@ieee_kernel
def contact_radius_of(codes, params, m, reff, dR):
    """calculate_contact_radius: sqrt(delta Reff), JKR's from its cubic."""
    if codes[m, C_NORMAL] == NORMAL_JKR:
        return _jkr_contact_radius(reff, dR, params[m, P_COHESION], params[m, P_EMIX])
    return math.sqrt(dR)


@ieee_kernel
def normal_force(codes, params, m, delta, a, reff):
    """(Fnormal, Fne, F_pulloff) of the normal model."""
    model = codes[m, C_NORMAL]
    k = params[m, P_KN]
    if model == NORMAL_HOOKE:
        return k * delta, 0.0, 0.0
    if model == NORMAL_DMT:
        fne = k * a * delta
        pulloff = 4.0 * MY_PI * params[m, P_COHESION] * reff
        fne -= pulloff
        return fne, fne, pulloff
    if model == NORMAL_JKR:
        cohesion = params[m, P_COHESION]
        a2 = a * a
        fne = (k * a * a2 / reff
               - MY_2PI * a2 * math.sqrt(4.0 * cohesion * params[m, P_EMIX] / (MY_PI * a)))
        return fne, fne, 3.0 * MY_PI * cohesion * reff
    return k * a * delta, 0.0, 0.0


# -- damping models (gran_sub_mod_damping.cpp) --------------------------------------------------
@ieee_kernel
def damp_prefactor(codes, params, m, meff, a, fnormal, delta):
    model = codes[m, C_DAMPING]
    damp = params[m, P_DAMP]
    if model == DAMPING_VELOCITY:
        return damp
    if model == DAMPING_MASS_VELOCITY:
        return damp * meff
    if model == DAMPING_VISCOELASTIC:
        return damp * meff * a
    # tsuji and coeff_restitution: "in case argument <= 0 due to precision issues"
    sqrt1 = meff * fnormal / delta
    sqrt1 = 0.0 if 0.0 > sqrt1 else sqrt1
    return damp * math.sqrt(sqrt1)


# -- tangential models (gran_sub_mod_tangential.cpp) --------------------------------------------
@ieee_kernel
def tangential_force(codes, params, m, h, k, nx0, nx1, nx2, vtr0, vtr1, vtr2, vrel, a,
                     dprefactor, fncrit, dt, update):
    """The tangential force (fs0, fs1, fs2) and the damping coefficient xt * prefactor; the
    history h[k, index:] is updated in place (the Coulomb rescale also when ``update`` is
    off, as LAMMPS does)."""
    model = codes[m, C_TANGENTIAL]
    damp = params[m, P_XT] * dprefactor
    mu = params[m, P_MU]
    if model == TANGENTIAL_LINEAR_NOHISTORY:
        fscrit = mu * fncrit
        fsmag = damp * vrel
        if vrel != 0.0:
            ft = (fscrit if fscrit < fsmag else fsmag) / vrel  # noqa: FURB136 (C's MIN)
        else:
            ft = 0.0
        return -ft * vtr0, -ft * vtr1, -ft * vtr2, damp
    i = codes[m, C_TANGENTIAL_INDEX]
    fscrit = fncrit * mu
    force = codes[m, C_MINDLIN_FORCE] != 0
    if model == TANGENTIAL_MINDLIN:
        kt = params[m, P_KT] * a
        if codes[m, C_MINDLIN_RESCALE] and a < h[k, i + 3]:
            ratio = a / h[k, i + 3]
            h[k, i] = ratio * h[k, i]
            h[k, i + 1] = ratio * h[k, i + 1]
            h[k, i + 2] = ratio * h[k, i + 2]
    else:
        kt = params[m, P_KT]
    if update:
        rsht = h[k, i] * nx0 + h[k, i + 1] * nx1 + h[k, i + 2] * nx2
        if force:
            frame_update = abs(rsht) > EPSILON * fscrit
        else:
            frame_update = abs(rsht) * kt > EPSILON * fscrit
        if frame_update:
            h[k, i], h[k, i + 1], h[k, i + 2] = _rotate_rescale(h[k, i], h[k, i + 1],
                                                                h[k, i + 2], nx0, nx1, nx2)
        if force:
            step = -kt * dt
            h[k, i] = h[k, i] + step * vtr0
            h[k, i + 1] = h[k, i + 1] + step * vtr1
            h[k, i + 2] = h[k, i + 2] + step * vtr2
        else:
            h[k, i] = h[k, i] + dt * vtr0
            h[k, i + 1] = h[k, i + 1] + dt * vtr1
            h[k, i + 2] = h[k, i + 2] + dt * vtr2
        if codes[m, C_MINDLIN_RESCALE]:
            h[k, i + 3] = a
    fd0 = -damp * vtr0
    fd1 = -damp * vtr1
    fd2 = -damp * vtr2
    if force:
        fs0 = h[k, i] + fd0
        fs1 = h[k, i + 1] + fd1
        fs2 = h[k, i + 2] + fd2
    else:
        fs0 = -kt * h[k, i] + fd0
        fs1 = -kt * h[k, i + 1] + fd1
        fs2 = -kt * h[k, i + 2] + fd2
    magfs = _len3(fs0, fs1, fs2)
    if magfs > fscrit:
        if _len3(h[k, i], h[k, i + 1], h[k, i + 2]) != 0.0:
            fs0, fs1, fs2 = _scale3(fscrit * (1.0 / magfs), fs0, fs1, fs2)
            h0 = fs0 - fd0
            h1 = fs1 - fd1
            h2 = fs2 - fd2
            if not force:
                h0, h1, h2 = _scale3(-1.0 / kt, h0, h1, h2)
            h[k, i] = h0
            h[k, i + 1] = h1
            h[k, i + 2] = h2
        else:
            fs0 = 0.0
            fs1 = 0.0
            fs2 = 0.0
    return fs0, fs1, fs2, damp


# -- rolling (gran_sub_mod_rolling.cpp) ---------------------------------------------------------
@ieee_kernel
def rolling_force(params, m, h, k, i, nx0, nx1, nx2, vrl0, vrl1, vrl2, fncrit, dt, update):
    """SDS rolling resistance: (fr0, fr1, fr2); the history h[k, i:i+3] is stored only with
    ``update``."""
    kr = params[m, P_KROLL]
    gamma = params[m, P_GAMMAROLL]
    frcrit = params[m, P_MUROLL] * fncrit
    t0 = h[k, i]
    t1 = h[k, i + 1]
    t2 = h[k, i + 2]
    if update:
        rolldotn = t0 * nx0 + t1 * nx1 + t2 * nx2
        if abs(rolldotn) * kr > EPSILON * frcrit:
            t0, t1, t2 = _rotate_rescale(t0, t1, t2, nx0, nx1, nx2)
        t0 = t0 + dt * vrl0
        t1 = t1 + dt * vrl1
        t2 = t2 + dt * vrl2
    fr0 = -kr * t0 + -gamma * vrl0
    fr1 = -kr * t1 + -gamma * vrl1
    fr2 = -kr * t2 + -gamma * vrl2
    magfr = _len3(fr0, fr1, fr2)
    if magfr > frcrit:
        if _len3(t0, t1, t2) != 0.0:
            k_inv = 1.0 / kr
            magfr_inv = 1.0 / magfr
            s = -frcrit * k_inv * magfr_inv
            g = -gamma * k_inv
            t0 = s * fr0 + g * vrl0
            t1 = s * fr1 + g * vrl1
            t2 = s * fr2 + g * vrl2
            fr0, fr1, fr2 = _scale3(frcrit * magfr_inv, fr0, fr1, fr2)
        else:
            fr0 = 0.0
            fr1 = 0.0
            fr2 = 0.0
    if update:
        h[k, i] = t0
        h[k, i + 1] = t1
        h[k, i + 2] = t2
    return fr0, fr1, fr2


# -- twisting (gran_sub_mod_twisting.cpp) -------------------------------------------------------
@ieee_kernel
def twisting_torque(codes, params, m, h, k, magtwist, a, fncrit, tangential_damp, dt, update):
    """Marshall (coefficients from the tangential model and the contact radius, eq. 32) or
    SDS twisting: the twisting torque magnitude; history h[k, index]."""
    if codes[m, C_TWISTING] == TWISTING_MARSHALL:
        ktw = 0.5 * params[m, P_KT] * a * a
        damp = 0.5 * tangential_damp * a * a
        mu = TWOTHIRDS * params[m, P_MU] * a
    else:
        ktw = params[m, P_KTWIST]
        damp = params[m, P_DAMPTWIST]
        mu = params[m, P_MUTWIST]
    i = codes[m, C_TWISTING_INDEX]
    if update:
        h[k, i] += magtwist * dt
    magtortwist = -ktw * h[k, i] - damp * magtwist
    signtwist = float((magtwist > 0.0) - (magtwist < 0.0))
    mtcrit = mu * fncrit
    if abs(magtortwist) > mtcrit:
        h[k, i] = (mtcrit * signtwist - damp * magtwist) / ktw
        magtortwist = -mtcrit * signtwist
    return magtortwist


# -- one contact (GranularModel::calculate_forces, contact_type PAIR) ---------------------------
@ieee_kernel
def _add_torque(ti0, ti1, ti2, tj0, tj1, tj2, q0, q1, q2):
    """A rolling or twisting torque q: added to i's, taken from j's."""
    return ti0 + q0, ti1 + q1, ti2 + q2, tj0 - q0, tj1 - q1, tj2 - q2


@ieee_kernel
def contact(codes, params, m, dx0, dx1, dx2, r, radsum, radi, radj, reff, vi0, vi1, vi2, vj0,
            vj1, vj2, oi0, oi1, oi2, oj0, oj1, oj2, meff, h, k, dt, update, wall):
    """Returns (forces on i, torques on i, torques on j, Fntot, 1/r, fs, fr, magtortwist)
    as tuples and scalars; the contact's history is h[k]. A ``wall`` contact (j the wall:
    radsum = radi, radj the wall's curvature radius) scales i's torque by radi, not by the
    distance to the contact point, and has no torque on j."""
    rinv = 1.0 / r
    delta = radsum - r
    dR = delta * reff
    nx0, nx1, nx2 = _scale3(rinv, dx0, dx1, dx2)
    vr0 = vi0 - vj0
    vr1 = vi1 - vj1
    vr2 = vi2 - vj2
    vnnr = vr0 * nx0 + vr1 * nx1 + vr2 * nx2
    vt0 = vr0 - vnnr * nx0
    vt1 = vr1 - vnnr * nx1
    vt2 = vr2 - vnnr * nx2
    wr0 = radi * oi0 + radj * oj0
    wr1 = radi * oi1 + radj * oj1
    wr2 = radi * oi2 + radj * oj2
    vtr0 = vt0 - (wr1 * nx2 - wr2 * nx1)
    vtr1 = vt1 - (wr2 * nx0 - wr0 * nx2)
    vtr2 = vt2 - (wr0 * nx1 - wr1 * nx0)
    vrel = _len3(vtr0, vtr1, vtr2)

    a = 0.0
    if codes[m, C_CONTACT_RADIUS]:
        a = contact_radius_of(codes, params, m, reff, dR)
    fnormal, fne, pulloff = normal_force(codes, params, m, delta, a, reff)
    dprefactor = damp_prefactor(codes, params, m, meff, a, fnormal, delta)
    fntot = fnormal + -dprefactor * vnnr
    if codes[m, C_LIMIT_DAMPING] and fntot < 0.0:
        fntot = 0.0
    normal = codes[m, C_NORMAL]
    if normal == NORMAL_DMT or normal == NORMAL_JKR:
        fncrit = abs(fne + 2.0 * pulloff)
    else:
        fncrit = abs(fntot)
    fs0, fs1, fs2, tdamp = tangential_force(codes, params, m, h, k, nx0, nx1, nx2, vtr0, vtr1,
                                            vtr2, vrel, a, dprefactor, fncrit, dt, update)
    f0 = fntot * nx0 + fs0
    f1 = fntot * nx1 + fs1
    f2 = fntot * nx2 + fs2
    c0 = -(nx1 * fs2 - nx2 * fs1)
    c1 = -(nx2 * fs0 - nx0 * fs2)
    c2 = -(nx0 * fs1 - nx1 * fs0)
    if wall:
        ti0, ti1, ti2 = _scale3(radi, c0, c1, c2)
        tj0, tj1, tj2 = 0.0, 0.0, 0.0
    else:
        ti0, ti1, ti2 = _scale3(radi - 0.5 * delta, c0, c1, c2)
        tj0, tj1, tj2 = _scale3(radj - 0.5 * delta, c0, c1, c2)
    fr0 = 0.0
    fr1 = 0.0
    fr2 = 0.0
    magtortwist = 0.0
    rolling = codes[m, C_ROLLING] != ROLLING_NONE
    twisting = codes[m, C_TWISTING] != TWISTING_NONE
    if rolling or twisting:
        rr0 = oi0 - oj0
        rr1 = oi1 - oj1
        rr2 = oi2 - oj2
        if rolling:
            vrl0 = reff * (rr1 * nx2 - rr2 * nx1)
            vrl1 = reff * (rr2 * nx0 - rr0 * nx2)
            vrl2 = reff * (rr0 * nx1 - rr1 * nx0)
            fr0, fr1, fr2 = rolling_force(params, m, h, k, codes[m, C_ROLLING_INDEX], nx0,
                                          nx1, nx2, vrl0, vrl1, vrl2, fncrit, dt, update)
            q0 = reff * (nx1 * fr2 - nx2 * fr1)
            q1 = reff * (nx2 * fr0 - nx0 * fr2)
            q2 = reff * (nx0 * fr1 - nx1 * fr0)
            ti0, ti1, ti2, tj0, tj1, tj2 = _add_torque(ti0, ti1, ti2, tj0, tj1, tj2, q0, q1, q2)
        if twisting:
            magtwist = rr0 * nx0 + rr1 * nx1 + rr2 * nx2
            magtortwist = twisting_torque(codes, params, m, h, k, magtwist, a, fncrit, tdamp,
                                          dt, update)
            q0, q1, q2 = _scale3(magtortwist, nx0, nx1, nx2)
            ti0, ti1, ti2, tj0, tj1, tj2 = _add_torque(ti0, ti1, ti2, tj0, tj1, tj2, q0, q1, q2)
    return ((f0, f1, f2), (ti0, ti1, ti2), (tj0, tj1, tj2), fntot, rinv, (fs0, fs1, fs2),
            (fr0, fr1, fr2), magtortwist)


# -- the pair loop (PairGranular::compute) ------------------------------------------------------
@ieee_kernel
def _pair_geometry(xall, radius, i, j):
    """GranularModel::check_contact's geometry: dx = x_i - x_j, rsq, radj, radsum, Reff."""
    dx0 = xall[i, 0] - xall[j, 0]
    dx1 = xall[i, 1] - xall[j, 1]
    dx2 = xall[i, 2] - xall[j, 2]
    radj = radius[j]
    radsum = radius[i] + radj
    return (dx0, dx1, dx2, dx0 * dx0 + dx1 * dx1 + dx2 * dx2, radj, radsum,
            radius[i] * radj / radsum)


@ieee_kernel
def _pair_contact(codes, params, m, dx0, dx1, dx2, rsq, radsum, radi, radj, reff, vall,
                  omegaall, i, j, meff, h, k, dt, update):
    """``contact`` for the pair (i, j) of a neighbor list's rows."""
    return contact(codes, params, m, dx0, dx1, dx2, math.sqrt(rsq), radsum, radi, radj, reff,
                   vall[i, 0], vall[i, 1], vall[i, 2], vall[j, 0], vall[j, 1], vall[j, 2],
                   omegaall[i, 0], omegaall[i, 1], omegaall[i, 2], omegaall[j, 0],
                   omegaall[j, 1], omegaall[j, 2], meff, h, k, dt, update, False)


@kernel
def pair_forces(codes, params, type_model, xall, vall, omegaall, radius, mass, mask, types,
                nlocal, first, jlist, history, touch, use_history, fall, tall, dt, freeze_bit,
                newton, update, virial, tally, vatom):
    """Every list entry in list order: untouched entries lose their history; touching ones add
    their forces and torques to i (and to j if owned or with newton on). With ``tally`` the
    pair virial (Pair::ev_tally_xyz) goes into ``virial``, per atom into ``vatom`` unless it
    is None. Raises ZeroDivisionError where LAMMPS would divide by zero (coincident atoms or
    two zero masses)."""
    width = history.shape[1]
    for i in range(nlocal):
        ti = types[i]
        radi = radius[i]
        for k in range(first[i], first[i + 1]):
            j = jlist[k]
            m = type_model[ti, types[j]]
            dx0, dx1, dx2, rsq, radj, radsum, reff = _pair_geometry(xall, radius, i, j)
            prev = touch[k] if use_history else False
            if not touches(codes, params, m, rsq, radsum, reff, prev):
                if use_history:
                    touch[k] = False
                    for q in range(width):
                        history[k, q] = 0.0
                continue
            if use_history:
                touch[k] = True
            if rsq == 0.0 or mass[i] + mass[j] == 0.0:
                raise ZeroDivisionError("division by zero")
            meff = effective_mass(mass, mask, i, j, freeze_bit)
            f, tqi, tqj, _, _, _, _, _ = _pair_contact(
                codes, params, m, dx0, dx1, dx2, rsq, radsum, radi, radj, reff, vall, omegaall,
                i, j, meff, history, k, dt, update)
            for d in range(3):
                fall[i, d] += f[d]
                tall[i, d] += tqi[d]
            if newton or j < nlocal:
                for d in range(3):
                    fall[j, d] -= f[d]
                    tall[j, d] += tqj[d]
            if tally:
                _tally(virial, vatom, newton, i, j, nlocal, f, dx0, dx1, dx2)


@kernel
def _tally(virial, vatom, newton, i, j, nlocal, f, dx0, dx1, dx2):
    """Pair::ev_tally_xyz (virial only: granular pairs have no energy)."""
    v = (dx0 * f[0], dx1 * f[1], dx2 * f[2], dx0 * f[1], dx0 * f[2], dx1 * f[2])
    if newton:
        for q in range(6):
            virial[q] += v[q]
    else:
        if i < nlocal:
            for q in range(6):
                virial[q] += 0.5 * v[q]
        if j < nlocal:
            for q in range(6):
                virial[q] += 0.5 * v[q]
    if vatom is not None:
        if newton or i < nlocal:
            for q in range(6):
                vatom[i, q] += 0.5 * v[q]
        if newton or j < nlocal:
            for q in range(6):
                vatom[j, q] += 0.5 * v[q]


@kernel
def pair_single(codes, params, type_model, xall, vall, omegaall, radius, mass, mask, types,
                pi, pj, entries, history, touch, use_history, dt, freeze_bit, fforce, svector):
    """PairGranular::single for each (pi[m], pj[m]): fforce = Fntot / r (the release's,
    damping included) and the 12 extra
    values (fs, |fs|, fr, |fr|, twisting torque, x_i - x_j). The history is not advanced, but
    as in LAMMPS the Coulomb rescale and mindlin_rescale's unloading change it in place
    (history row entries[m]; -1: none, a zero scratch row is used)."""
    scratch = np.zeros((1, history.shape[1]))
    for p in range(pi.shape[0]):
        i = pi[p]
        j = pj[p]
        fforce[p] = 0.0
        for q in range(12):
            svector[p, q] = 0.0
        m = type_model[types[i], types[j]]
        dx0, dx1, dx2, rsq, radj, radsum, reff = _pair_geometry(xall, radius, i, j)
        radi = radius[i]
        k = entries[p]
        rows = history
        if k < 0:
            rows = scratch
            for q in range(scratch.shape[1]):
                scratch[0, q] = 0.0
            k = 0
            prev = False
        else:
            prev = touch[k] if use_history else False
        if not touches(codes, params, m, rsq, radsum, reff, prev):
            continue
        meff = effective_mass(mass, mask, i, j, freeze_bit)
        _, _, _, fntot, rinv, fs, fr, magtortwist = _pair_contact(
            codes, params, m, dx0, dx1, dx2, rsq, radsum, radi, radj, reff, vall, omegaall, i,
            j, meff, rows, k, dt, False)
        fforce[p] = fntot * rinv
        svector[p, 0] = fs[0]
        svector[p, 1] = fs[1]
        svector[p, 2] = fs[2]
        svector[p, 3] = _len3(fs[0], fs[1], fs[2])
        svector[p, 4] = fr[0]
        svector[p, 5] = fr[1]
        svector[p, 6] = fr[2]
        svector[p, 7] = _len3(fr[0], fr[1], fr[2])
        svector[p, 8] = magtortwist
        svector[p, 9] = dx0
        svector[p, 10] = dx1
        svector[p, 11] = dx2


# -- walls (FixWallGran::post_force, FixWallGranRegion::post_force) -----------------------------
@kernel
def wall_forces(codes, params, atoms, dels, rs, rwalls, vwalls, slots, history, touch_index,
                x, v, omega, f, torque, radius, mass, dt, update, peratom):
    """The granular model (row 0 of codes and params) on each wall contact c of atom
    i = atoms[c]: dels[c] from the wall's contact point to the atom's centre, rs[c] the
    region's distance (or rs empty: |dels[c]|, fix wall/gran), rwalls[c] the wall's radius
    of curvature (0 flat), vwalls[c] the wall's velocity there, slots[c] the contact's row of
    ``history``. A beyond-contact model keeps its touch flag in history column
    ``touch_index`` (else -1). With ``peratom`` (n, 8) the touching contacts are recorded
    (the ``contacts`` keyword)."""
    given_r = rs.shape[0] > 0
    store = peratom.shape[0] > 0
    width = history.shape[1]
    for c in range(atoms.shape[0]):
        i = atoms[c]
        dx0, dx1, dx2 = dels[c, 0], dels[c, 1], dels[c, 2]
        radi, radj = radius[i], rwalls[c]
        rsq = rs[c] * rs[c] if given_r else dx0 * dx0 + dx1 * dx1 + dx2 * dx2
        reff = radi if radj == 0 else radi * radj / (radi + radj)
        slot = slots[c]
        prev = touch_index >= 0 and history[slot, touch_index] != 0.0
        if not touches(codes, params, 0, rsq, radi, reff, prev):
            for q in range(width):
                history[slot, q] = 0.0
            continue
        if touch_index >= 0:
            history[slot, touch_index] = 1.0
        r = rs[c] if given_r else math.sqrt(rsq)
        fc, tqi, _, _, _, _, _, _ = contact(
            codes, params, 0, dx0, dx1, dx2, r, radi, radi, radj, reff, v[i, 0], v[i, 1],
            v[i, 2], vwalls[c, 0], vwalls[c, 1], vwalls[c, 2], omega[i, 0], omega[i, 1],
            omega[i, 2], 0.0, 0.0, 0.0, mass[i], history, slot, dt, update, True)
        for d in range(3):
            f[i, d] += fc[d]
            torque[i, d] += tqi[d]
        if store:
            peratom[i, 0] = 1.0
            peratom[i, 1] = fc[0]
            peratom[i, 2] = fc[1]
            peratom[i, 3] = fc[2]
            peratom[i, 4] = x[i, 0] - dx0
            peratom[i, 5] = x[i, 1] - dx1
            peratom[i, 6] = x[i, 2] - dx2
            peratom[i, 7] = radi
