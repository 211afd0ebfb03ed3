"""The classic granular contact law, once: hooke, hooke/history and hertz/history.

LAMMPS writes the law twice, and so do we, each term in LAMMPS's order of operations so that
every force is LAMMPS's to the last bit:

* Pair form (src/GRANULAR/pair_gran_hooke.cpp, pair_gran_hooke_history.cpp,
  pair_gran_hertz_history.cpp): forces along the unnormalised separation del = x_i - x_j,
  ``ccel`` the normal force per unit of del. Used by the gran/* pair kernels, their single()
  (compute pair/local) and run_style pylmp/accurate's re-integration of pair contacts.
* Wall form (src/GRANULAR/fix_wall_gran.cpp driving GranularModel's classic models:
  granular_model.cpp and gran_sub_mod_{normal,damping,tangential}.cpp): forces along the unit
  normal. Used by fix wall/gran (pylmp.engine.walls.wall_contacts, which a region wall can
  call with its own contacts) and pylmp/accurate's re-integration of wall contacts.
  In the 22 Jul 2025 release both history models scale the tangential spring by the contact
  radius sqrt(delta Reff), and the Coulomb rescale of the history divides by the bare spring
  constant; measured against that release, not the documentation.

A model's coefficients travel as one ``ContactModel`` record. The helpers compile with C++'s
inf/NaN (pylmp.engine.jit), so that the pair kernel's dense loop vectorises (a raising division
is an exit from the loop); the callers that LAMMPS's 1/r would make divide by zero raise
themselves (a zero distance is diagnosed, pylmp.guards), as do those whose effective mass
would divide a zero mass sum. Square roots are jit.sqrt (LLVM's intrinsic: the same bits as libm's).
"""

from __future__ import annotations

import math
from typing import NamedTuple

from .jit import ieee_kernel, sqrt


class ContactModel(NamedTuple):
    """One classic model: what pair_style gran/* or fix wall/gran was given (Kn and Kt of the
    Hertzian model already divided by nktv2p; gamma_t 0 with dampflag 0)."""

    hertz: bool           # Hertzian normal force (hertz/history), else Hookean
    history: bool         # tangential spring on a shear history (*/history), else damping only
    kn: float
    kt: float
    gamman: float
    gammat: float
    xmu: float
    limit_damping: bool   # no attractive normal force from the damping term

    @classmethod
    def classic(cls, hertz, history, kn, kt, gamman, gammat, xmu, limit_damping):
        """The record with numba-stable types (one compiled specialisation per kernel)."""
        return cls(bool(hertz), bool(history), float(kn), float(kt), float(gamman),
                   float(gammat), float(xmu), bool(limit_damping))


# -- effective mass -----------------------------------------------------------------------------
@ieee_kernel
def effective_mass(mass, mask, i, j, freeze_bit):
    """m_i m_j / (m_i + m_j); a frozen grain counts as immovable (the other's mass). ``mass``
    is rmass, or the masses of the grains' rigid bodies. Against a wall, m_eff is the grain's
    own (or its body's) mass: wall_contacts takes it per atom."""
    mi = mass[i]
    mj = mass[j]
    meff = mi * mj / (mi + mj)
    if mask[i] & freeze_bit:
        meff = mj
    if mask[j] & freeze_bit:
        meff = mi
    return meff


# -- pair form ----------------------------------------------------------------------------------
@ieee_kernel
def relative_velocity(v, omega, i, j, radi, radj, delx, dely, delz, rinv, rsqinv):
    """The relative velocity at the contact of i and j: (vnnr = v_rel . del, its normal part
    vn, tangential part vt, and vtr = vt minus the spin's contribution)."""
    vr = (v[i, 0] - v[j, 0], v[i, 1] - v[j, 1], v[i, 2] - v[j, 2])
    spin = (radi * omega[i, 0] + radj * omega[j, 0], radi * omega[i, 1] + radj * omega[j, 1],
            radi * omega[i, 2] + radj * omega[j, 2])
    return relative_velocity_of(vr, spin, delx, dely, delz, rinv, rsqinv)


@ieee_kernel
def relative_velocity_of(vr, spin, delx, dely, delz, rinv, rsqinv):
    """relative_velocity from the pair's gathered values: vr = v_i - v_j and
    spin = r_i omega_i + r_j omega_j (the dense contact kernels gather them)."""
    vr1, vr2, vr3 = vr
    vnnr = vr1 * delx + vr2 * dely + vr3 * delz
    vn1 = delx * vnnr * rsqinv
    vn2 = dely * vnnr * rsqinv
    vn3 = delz * vnnr * rsqinv
    vt1 = vr1 - vn1
    vt2 = vr2 - vn2
    vt3 = vr3 - vn3
    wr1 = spin[0] * rinv
    wr2 = spin[1] * rinv
    wr3 = spin[2] * rinv
    vtr1 = vt1 - (delz * wr2 - dely * wr3)
    vtr2 = vt2 - (delx * wr3 - delz * wr1)
    vtr3 = vt3 - (dely * wr1 - delx * wr2)
    return vnnr, (vn1, vn2, vn3), (vt1, vt2, vt3), (vtr1, vtr2, vtr3)


@ieee_kernel
def normal_force(model, r, rinv, rsqinv, radi, radj, radsum, vnnr, meff):
    """(ccel, polyhertz): the normal force is del * ccel (repulsive > 0); polyhertz is the
    Hertzian factor sqrt(delta Ri Rj / (Ri + Rj)) (1 for hooke) the tangential force reuses."""
    damp = meff * model.gamman * vnnr * rsqinv
    ccel = model.kn * (radsum - r) * rinv - damp
    polyhertz = 1.0
    if model.hertz:
        polyhertz = sqrt((radsum - r) * radi * radj / radsum)
        ccel *= polyhertz
    if model.limit_damping and ccel < 0.0:
        ccel = 0.0
    return ccel, polyhertz


@ieee_kernel
def damping_tangential(model, vtr, meff, ccel, r):
    """gran/hooke: tangential damping capped by the Coulomb limit, force on i."""
    vtr1, vtr2, vtr3 = vtr
    vrel = vtr1 * vtr1 + vtr2 * vtr2 + vtr3 * vtr3
    vrel = sqrt(vrel)
    fn = model.xmu * abs(ccel * r)
    fs = meff * model.gammat * vrel
    if vrel != 0.0:
        ft = min(fn, fs) / vrel
    else:
        ft = 0.0
    return -ft * vtr1, -ft * vtr2, -ft * vtr3


@ieee_kernel
def spring_tangential(model, shear, vtr, meff, ccel, r, rsqinv, delx, dely, delz, polyhertz,
                      dt, update):
    """gran/hooke/history and gran/hertz/history: the tangential spring on the contact's
    shear displacement plus damping, rescaled to the Coulomb limit. Returns the force on i
    (fs1, fs2, fs3), its magnitude and the new shear. ``update`` advances the shear by vtr dt
    and rotates it into the tangent plane (off during setup, and in single()). The shear
    travels by value: the kernel stores it back (an array argument here costs the inner loop
    ~8%)."""
    vtr1, vtr2, vtr3 = vtr
    s0, s1, s2 = shear
    kt = model.kt
    gammat = model.gammat
    if update:
        s0 += vtr1 * dt
        s1 += vtr2 * dt
        s2 += vtr3 * dt
    shrmag = sqrt(s0 * s0 + s1 * s1 + s2 * s2)
    if update:
        rsht = s0 * delx + s1 * dely + s2 * delz
        rsht *= rsqinv
        s0 -= rsht * delx
        s1 -= rsht * dely
        s2 -= rsht * delz
    # -1 * (...) is exactly -(...): one expression for hooke and hertz
    fs1 = -polyhertz * (kt * s0 + meff * gammat * vtr1)
    fs2 = -polyhertz * (kt * s1 + meff * gammat * vtr2)
    fs3 = -polyhertz * (kt * s2 + meff * gammat * vtr3)
    fs = sqrt(fs1 * fs1 + fs2 * fs2 + fs3 * fs3)
    fn = model.xmu * abs(ccel * r)
    if fs > fn:
        if shrmag != 0.0:
            s0 = (fn / fs) * (s0 + meff * gammat * vtr1 / kt) - meff * gammat * vtr1 / kt
            s1 = (fn / fs) * (s1 + meff * gammat * vtr2 / kt) - meff * gammat * vtr2 / kt
            s2 = (fn / fs) * (s2 + meff * gammat * vtr3 / kt) - meff * gammat * vtr3 / kt
            fs1 *= fn / fs
            fs2 *= fn / fs
            fs3 *= fn / fs
            fs *= fn / fs
        else:
            fs1 = 0.0
            fs2 = 0.0
            fs3 = 0.0
            fs = 0.0
    return fs1, fs2, fs3, fs, (s0, s1, s2)


# -- wall form (GranularModel) ------------------------------------------------------------------
@ieee_kernel
def wall_relative_velocity_of(v0, v1, v2, w0, w1, w2, radi, radj, nx0, nx1, nx2, vw0, vw1,
                              vw2):
    """GranularModel::calculate_forces for a wall (it does not spin) and an atom with
    velocity v and angular velocity w: (vnnr along the unit normal, vtr the tangential
    relative velocity with the spin's part, its magnitude)."""
    vr0 = v0 - vw0
    vr1 = v1 - vw1
    vr2 = v2 - vw2
    vnnr = vr0 * nx0 + vr1 * nx1 + vr2 * nx2
    vt0 = vr0 - vnnr * nx0
    vt1 = vr1 - vnnr * nx1
    vt2 = vr2 - vnnr * nx2
    # radj * omegaj with the wall's omegaj = 0 (kept: it decides the sign of a zero)
    wr0 = radi * w0 + radj * 0.0
    wr1 = radi * w1 + radj * 0.0
    wr2 = radi * w2 + radj * 0.0
    vtr0 = vt0 - (wr1 * nx2 - wr2 * nx1)
    vtr1 = vt1 - (wr2 * nx0 - wr0 * nx2)
    vtr2 = vt2 - (wr0 * nx1 - wr1 * nx0)
    vrel = math.sqrt(vtr0 * vtr0 + vtr1 * vtr1 + vtr2 * vtr2)
    return vnnr, (vtr0, vtr1, vtr2), vrel


@ieee_kernel
def wall_normal_force(model, delta, contact_radius, vnnr, meff):
    """(F_n along the unit normal, the damping prefactor): normal hooke or hertz plus damping
    mass_velocity (hooke) or viscoelastic (hertz), limit_damping applied."""
    if model.hertz:
        fnormal = model.kn * contact_radius * delta
        damp_prefactor = model.gamman * meff * contact_radius
    else:
        fnormal = model.kn * delta
        damp_prefactor = model.gamman * meff
    fdamp = -damp_prefactor * vnnr
    fntot = fnormal + fdamp
    if model.limit_damping and fntot < 0.0:
        fntot = 0.0
    return fntot, damp_prefactor


@ieee_kernel
def wall_damping_tangential(model, fncrit, damp_t, vtr, vrel):
    """Tangential linear_nohistory: damping capped by the Coulomb limit."""
    fscrit = model.xmu * fncrit
    fsmag = damp_t * vrel
    if vrel != 0.0:
        ft = (fscrit if fscrit < fsmag else fsmag) / vrel  # noqa: FURB136 (NaN: as C++)
    else:
        ft = 0.0
    return -ft * vtr[0], -ft * vtr[1], -ft * vtr[2]


@ieee_kernel
def wall_spring_tangential(model, history, fncrit, damp_t, contact_radius, vtr, nx0, nx1,
                           nx2, dt, update):
    """Tangential linear_history_classic / mindlin_classic: spring on the contact's history
    scaled by the contact radius plus damping, Coulomb-rescaled. Returns the force and the
    new history (by value, as spring_tangential); ``update`` advances the history (off
    during setup)."""
    vtr0, vtr1, vtr2 = vtr
    fscrit = fncrit * model.xmu
    h0, h1, h2 = history
    if update:
        h0 = h0 + dt * vtr0
        h1 = h1 + dt * vtr1
        h2 = h2 + dt * vtr2
    shrmag = math.sqrt(h0 * h0 + h1 * h1 + h2 * h2)
    if update:
        rsht = h0 * nx0 + h1 * nx1 + h2 * nx2
        h0 = h0 - rsht * nx0
        h1 = h1 - rsht * nx1
        h2 = h2 - rsht * nx2
    k_scaled = model.kt * contact_radius
    fs0 = -k_scaled * h0
    fs1 = -k_scaled * h1
    fs2 = -k_scaled * h2
    fs0 = fs0 - damp_t * vtr0
    fs1 = fs1 - damp_t * vtr1
    fs2 = fs2 - damp_t * vtr2
    magfs = math.sqrt(fs0 * fs0 + fs1 * fs1 + fs2 * fs2)
    if magfs > fscrit:
        if shrmag != 0.0:
            magfs_inv = 1.0 / magfs
            scale = fscrit * magfs_inv
            h0 = scale * fs0 + damp_t * vtr0
            h1 = scale * fs1 + damp_t * vtr1
            h2 = scale * fs2 + damp_t * vtr2
            # the spring constant removed without its contact-radius factor, as the
            # 22 Jul 2025 release does
            unscale = -1.0 / model.kt
            h0 = unscale * h0
            h1 = unscale * h1
            h2 = unscale * h2
            fs0 = scale * fs0
            fs1 = scale * fs1
            fs2 = scale * fs2
        else:
            fs0 = 0.0
            fs1 = 0.0
            fs2 = 0.0
    return (fs0, fs1, fs2), (h0, h1, h2)
