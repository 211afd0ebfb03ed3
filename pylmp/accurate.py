"""``run_style pylmp/accurate``: a higher-accuracy integration mode for granular contacts
(a pylmp extension; the default ``run_style verlet`` stays LAMMPS's velocity Verlet).

Where velocity Verlet's first-order error comes from (benchmarks/tradeoff measures it: the
restitution coefficient misses by ~7% at dt = t_c/20):

1. The damping force is evaluated with the half-step velocity v(n+1/2) instead of v(n+1):
   the force lags by dt/2, an O(dt) error in the dissipated energy.
2. A contact starts and ends between steps. The damping force jumps from zero at onset (and
   back at the end) inside a step, so the step's trapezoidal impulse misses by up to
   gamma m v dt / 2 per event, again O(dt), with a sign that depends on the phase.
   (Hertzian damping grows from zero, but its sqrt(overlap) profile is singular at onset.)

The remedies, both generic (any number of grains and contacts, pair styles and fixes):

1. Predictor-corrector on the velocity-dependent forces. The forces at x(n+1) are first
   evaluated with the Euler-extrapolated velocity 2 v(n+1/2) - v(n) = v(n) + dt a(n) (no extra
   cost), then ``corrections`` times again with the velocity the last evaluation predicts,
   v(n+1/2) + dt/2 a(n+1). History (shear springs of the pair and of fix wall/gran) is put
   back before each evaluation, so it advances once per step, with the corrected velocity.
2. Contact re-integration (operator splitting). After the step, the normal relative motion
   of each contact is integrated again over the step: RK4 with the force kernels' own normal
   law and effective mass (pylmp.engine.law, the functions the kernels call), the
   rest of the forces on the two grains interpolated linearly between the step's two ends.
   Where a contact starts, ends, happens only inside the step, or is shallow (its overlap
   less than SHALLOW_STEPS steps of normal motion), the step is cut into SUBSTEPS RK4
   sub-steps and the onset and end times are located by bisection; a contact that lasts the
   whole step gets one RK4 step. The difference to what the Verlet step did is given back to
   the two grains by their inverse masses (momentum is kept): positions, velocities, and the
   normal force the next half kick uses. ``reintegrate events`` does only the event steps.

(1) costs ``corrections`` extra force evaluations per step; (2) a pass over the neighbor list
and an RK4 step per contact (benchmarks/tradeoff: about 5x a Verlet step in a 3000-grain
chute, for errors 100-1000x smaller at the same dt). Tangential forces get (1), not (2):
their jump at onset (tangential damping) stays first order. Cylinder walls and wiggling walls
get (1) only.
"""

from __future__ import annotations

import math

import numpy as np

from .engine import law, walls
from .engine import neighbor_kernels as neigh_engine
from .engine.jit import kernel
from .errors import LammpsError
from .hooks import (
    FINAL_INTEGRATE,
    INITIAL_INTEGRATE,
    POST_FORCE,
    POST_INTEGRATE,
    PRE_FORCE,
    Plan,
    RunExtra,
)
from .verlet import force_clear

SUBSTEPS = 8          # RK4 sub-steps per step in an event re-integration
SMOOTH_SUBSTEPS = 1   # RK4 sub-steps per step of a contact that lasts the whole step
BISECTIONS = 40       # halvings that locate a contact's onset or end within a sub-step
MAX_CROSSINGS = 8     # onsets and ends one pair may have within one step
SHALLOW_STEPS = 2.0   # contacts this many steps of motion from onset or end are re-integrated


# -- the re-integration of one contact (numba), with the kernels' contact law -----------------
@kernel
def _radsum(c):
    """The contact distance of c = (model, wall, radi, radj, meff)."""
    return c[2] if c[1] else c[2] + c[3]


@kernel
def contact_force(c, dx, dy, dz, ux, uy, uz, extend):
    """The normal contact force on the first body at relative position d and velocity u, by
    the force kernels' own law (pylmp.engine.law: its pair form, or its wall form for a
    plane); c = (model, wall, radi, radj, meff). Zero apart, unless ``extend``: a contact
    phase carried past its end inside an RK4 step keeps the Hookean law's continuation (a
    Hertzian force is zero there)."""
    model, wall, radi, radj, meff = c
    radsum = _radsum(c)
    rsq = dx * dx + dy * dy + dz * dz
    if rsq == 0.0 or (rsq >= radsum * radsum and (model.hertz or not extend)):
        return 0.0, 0.0, 0.0
    r = math.sqrt(rsq)
    rinv = 1.0 / r
    if wall:
        delta = radsum - r
        # a plane: R_eff is the grain's radius
        contact_radius = math.sqrt(delta * radi) if model.hertz else 0.0
        nx0 = rinv * dx
        nx1 = rinv * dy
        nx2 = rinv * dz
        vnnr = ux * nx0 + uy * nx1 + uz * nx2
        fntot, _ = law.wall_normal_force(model, delta, contact_radius, vnnr, meff)
        return fntot * nx0, fntot * nx1, fntot * nx2
    vnnr = ux * dx + uy * dy + uz * dz
    ccel, _ = law.normal_force(model, r, rinv, 1.0 / rsq, radi, radj, radsum, vnnr, meff)
    return dx * ccel, dy * ccel, dz * ccel


@kernel
def _accel(dx, dy, dz, ux, uy, uz, t, c, q, contact):
    """The relative acceleration at relative state (d, u) and time t of the step: the rest of
    the forces interpolated in time, plus the contact force if the phase is ``contact``.
    q = (invm, 1/dt, a0 (3), a1 - a0 (3))."""
    frac = t * q[1]
    ax = q[2] + q[5] * frac
    ay = q[3] + q[6] * frac
    az = q[4] + q[7] * frac
    if contact:
        fx, fy, fz = contact_force(c, dx, dy, dz, ux, uy, uz, True)
        ax += fx * q[0]
        ay += fy * q[0]
        az += fz * q[0]
    return ax, ay, az


@kernel
def _rk4(st, t, h, c, q, contact):
    """One classical Runge-Kutta step of length h from state st = (d, u) at time t."""
    dx, dy, dz, ux, uy, uz = st
    half = 0.5 * h
    a1x, a1y, a1z = _accel(dx, dy, dz, ux, uy, uz, t, c, q, contact)
    b1x, b1y, b1z = ux, uy, uz
    b2x, b2y, b2z = ux + half * a1x, uy + half * a1y, uz + half * a1z
    a2x, a2y, a2z = _accel(dx + half * b1x, dy + half * b1y, dz + half * b1z,
                           b2x, b2y, b2z, t + half, c, q, contact)
    b3x, b3y, b3z = ux + half * a2x, uy + half * a2y, uz + half * a2z
    a3x, a3y, a3z = _accel(dx + half * b2x, dy + half * b2y, dz + half * b2z,
                           b3x, b3y, b3z, t + half, c, q, contact)
    b4x, b4y, b4z = ux + h * a3x, uy + h * a3y, uz + h * a3z
    a4x, a4y, a4z = _accel(dx + h * b3x, dy + h * b3y, dz + h * b3z,
                           b4x, b4y, b4z, t + h, c, q, contact)
    sixth = h / 6.0
    return (dx + sixth * (b1x + 2.0 * b2x + 2.0 * b3x + b4x),
            dy + sixth * (b1y + 2.0 * b2y + 2.0 * b3y + b4y),
            dz + sixth * (b1z + 2.0 * b2z + 2.0 * b3z + b4z),
            ux + sixth * (a1x + 2.0 * a2x + 2.0 * a3x + a4x),
            uy + sixth * (a1y + 2.0 * a2y + 2.0 * a3y + a4y),
            uz + sixth * (a1z + 2.0 * a2z + 2.0 * a3z + a4z))


@kernel
def _touching(st, radsum):
    return st[0] * st[0] + st[1] * st[1] + st[2] * st[2] < radsum * radsum


@kernel
def reintegrate(st, c, q, dt, substeps):
    """The relative state st = (d, u) of one contact integrated over the step [0, dt]: RK4
    sub-steps in the current phase (free or in contact); where the phase changes inside a
    sub-step, the crossing is located by bisection and the new phase continues from it."""
    radsum = _radsum(c)
    h_max = dt / substeps
    t = 0.0
    contact = _touching(st, radsum)
    crossings = 0
    while t < dt:
        h = min(h_max, dt - t)
        trial = _rk4(st, t, h, c, q, contact)
        if _touching(trial, radsum) == contact or crossings >= MAX_CROSSINGS:
            st = trial
            t += h
            continue
        lo = 0.0
        hi = h
        for _ in range(BISECTIONS):
            mid = 0.5 * (lo + hi)
            if _touching(_rk4(st, t, mid, c, q, contact), radsum) == contact:
                lo = mid
            else:
                hi = mid
        st = _rk4(st, t, hi, c, q, contact)
        t += hi
        contact = not contact
        crossings += 1
    return st


@kernel
def _segment_touches(d0, d1, radsum):
    """Whether the straight path from d0 to d1 (how the drift moved the pair) comes closer
    than radsum to the origin."""
    ex = d1[0] - d0[0]
    ey = d1[1] - d0[1]
    ez = d1[2] - d0[2]
    len_sq = ex * ex + ey * ey + ez * ez
    t = 0.0
    if len_sq > 0.0:
        t = -(d0[0] * ex + d0[1] * ey + d0[2] * ez) / len_sq
        t = min(max(t, 0.0), 1.0)
    cx = d0[0] + t * ex
    cy = d0[1] + t * ey
    cz = d0[2] + t * ez
    return cx * cx + cy * cy + cz * cz < radsum * radsum


@kernel
def _eventful(d0, d1, radsum):
    """Whether the step needs re-integrating: the contact starts or ends in it, happens only
    inside it, or is shallow at one end (its overlap less than SHALLOW_STEPS steps of the
    pair's motion: the force still has the singular onset profile of Hertz, or the end is
    near)."""
    r0 = math.sqrt(d0[0] * d0[0] + d0[1] * d0[1] + d0[2] * d0[2])
    r1 = math.sqrt(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2])
    touch0 = r0 < radsum
    touch1 = r1 < radsum
    if touch0 != touch1:
        return True
    if not touch0:
        return _segment_touches(d0, d1, radsum)
    reach = SHALLOW_STEPS * abs(r1 - r0)
    return radsum - r0 < reach or radsum - r1 < reach


@kernel
def _correct(d0, u0, g0, d1, uf, g1, c, invm_sum, dt, substeps):
    """One contact's re-integration over the step: from its relative state at the start
    (d0, u0), the total relative accelerations g0, g1 at the step's ends (all forces on the
    two grains), the end position d1 and the velocities uf the end forces were computed with.
    Returns the re-integrated end state, the contact force the step used at its end, and the
    contact force at the re-integrated end."""
    f0 = contact_force(c, d0[0], d0[1], d0[2], u0[0], u0[1], u0[2], False)
    f1 = contact_force(c, d1[0], d1[1], d1[2], uf[0], uf[1], uf[2], False)
    # the rest of the forces: the contact's own force taken out as the kernel computed it
    a0 = (g0[0] - f0[0] * invm_sum, g0[1] - f0[1] * invm_sum, g0[2] - f0[2] * invm_sum)
    a1 = (g1[0] - f1[0] * invm_sum, g1[1] - f1[1] * invm_sum, g1[2] - f1[2] * invm_sum)
    q = (invm_sum, 1.0 / dt, a0[0], a0[1], a0[2], a1[0] - a0[0], a1[1] - a0[1],
         a1[2] - a0[2])
    st = reintegrate((d0[0], d0[1], d0[2], u0[0], u0[1], u0[2]), c, q, dt, substeps)
    fnew = contact_force(c, st[0], st[1], st[2], st[3], st[4], st[5], False)
    return st, f1, fnew


@kernel
def inverse_masses(rmass, mask, n, integrate_bits, freeze_bit):
    """1/m of the atoms a time integrator moves and no fix freeze holds, else 0."""
    invm = np.zeros(n)
    for i in range(n):
        if (mask[i] & integrate_bits) and not (mask[i] & freeze_bit):
            invm[i] = 1.0 / rmass[i]
    return invm


@kernel
def pair_events(xall, radius, nlocal, first, jlist, owner, newton, v, vf, f, rmass, mask,
                v0, f0, disp, valid, invm, dx, dv, df, model, freeze_bit, dt, whole):
    """Re-integrate every listed pair whose contact starts, ends or happens inside this step
    (with ``whole``: every pair in contact); add the corrections of positions, velocities and
    forces to dx, dv, df. Returns the number of contacts re-integrated."""
    d0 = np.empty(3)
    d1 = np.empty(3)
    nevents = 0
    for i in range(nlocal):
        if not valid[i]:
            continue
        for k in range(first[i], first[i + 1]):
            j = jlist[k]
            oj = j if j < nlocal else owner[j - nlocal]
            if not valid[oj]:
                continue
            invm_sum = invm[i] + invm[oj]
            if invm_sum == 0.0:
                continue
            radsum = radius[i] + radius[j]
            moved_sq = 0.0
            r1_sq = 0.0
            for a in range(3):
                d1[a] = xall[i, a] - xall[j, a]
                step = disp[i, a] - disp[oj, a]
                d0[a] = d1[a] - step
                moved_sq += step * step
                r1_sq += d1[a] * d1[a]
            reach = radsum + math.sqrt(moved_sq)
            if r1_sq >= reach * reach:   # apart all step long
                continue
            eventful = _eventful(d0, d1, radsum)
            if not eventful and not (whole and r1_sq < radsum * radsum):
                continue
            nevents += 1
            c = (model, False, radius[i], radius[j],
                 law.effective_mass(rmass, mask, i, oj, freeze_bit))
            wi = invm[i]
            wj = invm[oj]
            st, fold, fnew = _correct(
                (d0[0], d0[1], d0[2]),
                (v0[i, 0] - v0[oj, 0], v0[i, 1] - v0[oj, 1], v0[i, 2] - v0[oj, 2]),
                (f0[i, 0] * wi - f0[oj, 0] * wj, f0[i, 1] * wi - f0[oj, 1] * wj,
                 f0[i, 2] * wi - f0[oj, 2] * wj),
                (d1[0], d1[1], d1[2]),
                (vf[i, 0] - vf[oj, 0], vf[i, 1] - vf[oj, 1], vf[i, 2] - vf[oj, 2]),
                (f[i, 0] * wi - f[oj, 0] * wj, f[i, 1] * wi - f[oj, 1] * wj,
                 f[i, 2] * wi - f[oj, 2] * wj),
                c, invm_sum, dt, SUBSTEPS if eventful else SMOOTH_SUBSTEPS)
            share_i = wi / invm_sum
            share_j = wj / invm_sum
            both = newton or j < nlocal
            for a in range(3):
                ddx = st[a] - d1[a]
                ddv = st[3 + a] - (v[i, a] - v[oj, a])
                ddf = fnew[a] - fold[a]
                dx[i, a] += share_i * ddx
                dv[i, a] += share_i * ddv
                df[i, a] += ddf
                if both:
                    dx[oj, a] -= share_j * ddx
                    dv[oj, a] -= share_j * ddv
                    df[oj, a] -= ddf
    return nevents


@kernel
def wall_events(x, v, vf, f, radius, rmass, mask, groupbit, v0, f0, disp, valid, invm, dx, dv,
                df, dim, wlo, whi, model, dt, whole):
    """The same re-integration for grains meeting, leaving or touching a plane of fix
    wall/gran (an immovable partner: m_eff is the grain's mass, R_eff its radius); the
    relative coordinate is the signed distance to the plane."""
    d0 = np.zeros(3)
    d1 = np.zeros(3)
    nevents = 0
    for i in range(x.shape[0]):
        if not (mask[i] & groupbit) or not valid[i] or invm[i] == 0.0:
            continue
        radi = radius[i]
        for side in range(2):
            sign = 1.0 if side == 0 else -1.0
            gap1 = x[i, dim] - wlo if side == 0 else whi - x[i, dim]
            gap0 = gap1 - sign * disp[i, dim]
            if min(abs(gap0), abs(gap1)) >= radi and (gap0 > 0.0) == (gap1 > 0.0):
                continue
            d0[0] = gap0
            d1[0] = gap1
            eventful = _eventful(d0, d1, radi)
            if not eventful and not (whole and abs(gap1) < radi):
                continue
            nevents += 1
            c = (model, True, radi, 0.0, rmass[i])
            w = invm[i]
            st, fold, fnew = _correct(
                (gap0, 0.0, 0.0), (sign * v0[i, dim], 0.0, 0.0),
                (sign * f0[i, dim] * w, 0.0, 0.0), (gap1, 0.0, 0.0),
                (sign * vf[i, dim], 0.0, 0.0), (sign * f[i, dim] * w, 0.0, 0.0),
                c, w, dt, SUBSTEPS if eventful else SMOOTH_SUBSTEPS)
            dx[i, dim] += sign * (st[0] - gap1)
            dv[i, dim] += sign * (st[3] - sign * v[i, dim])
            df[i, dim] += sign * (fnew[0] - fold[0])
    return nevents


# -- the stepper --------------------------------------------------------------------------------
REINTEGRATE = ("contacts", "events", "no")
_PREFIX = "pylmp/accurate:"


class AccurateStepper(RunExtra):
    """The work ``run_style pylmp/accurate`` adds to one run's Verlet steps."""

    before = (INITIAL_INTEGRATE, PRE_FORCE)
    after = (POST_INTEGRATE, FINAL_INTEGRATE)

    def __init__(self, lmp, corrections: int, reintegrate: str):
        self.lmp = lmp
        self.corrections = corrections
        self.reintegrate = reintegrate != "no"
        self.whole = reintegrate == "contacts"   # every contact, not only its events
        system = lmp.system
        self.fixes = Plan(system.fixes)   # a correction calls the fixes' force hooks again
        self.integrate_bits = 0
        self.freeze_bit = 0
        for fix in system.fixes:
            if fix.time_integrate:
                self.integrate_bits |= fix.groupbit
            if fix.style_name == "freeze":
                self.freeze_bit |= fix.groupbit
        if (getattr(system.pair, "style_name", "") == "granular"
                or any(getattr(fix, "granular", None) is not None for fix in system.fixes)):
            raise LammpsError("run_style pylmp/accurate with the granular contact models "
                              "(pair_style granular, fix wall/gran granular) is not modelled "
                              "by pylmp")
        self.walls = [fix for fix in system.fixes
                      if fix.style_name == "wall/gran" and fix.wallstyle != walls.ZCYLINDER
                      and not fix.wiggle]
        atoms = system.atoms
        for name in ("v0", "w0", "f0", "disp", "vh", "wh"):
            atoms.add_extra(_PREFIX + name, np.float64, 3)
        atoms.add_extra(_PREFIX + "valid", np.bool_, 0)
        self.x0 = np.zeros((0, 3))
        self.saved_history = None
        self.owner_of = (None, None)
        self.nevents = 0

    def _extra(self, name):
        atoms = self.lmp.system.atoms
        return atoms.extra[_PREFIX + name][: atoms.n]

    # -- hooks ------------------------------------------------------------------------------
    def before_initial_integrate(self) -> None:
        atoms = self.lmp.system.atoms
        self._extra("v0")[:] = atoms.v
        self._extra("w0")[:] = atoms.omega
        self._extra("f0")[:] = atoms.f
        self._extra("valid")[:] = True
        if self.x0.shape[0] < atoms.n:
            self.x0 = np.empty((max(atoms.n, 2 * self.x0.shape[0]), 3))
        self.x0[: atoms.n] = atoms.x

    def after_post_integrate(self) -> None:
        atoms = self.lmp.system.atoms
        self._extra("disp")[:] = atoms.x - self.x0[: atoms.n]
        self._extra("vh")[:] = atoms.v
        self._extra("wh")[:] = atoms.omega

    def before_pre_force(self) -> None:
        """The predictor's velocities, and the history the force stage will advance."""
        atoms = self.lmp.system.atoms
        vh, wh, v0, w0 = (self._extra("vh"), self._extra("wh"), self._extra("v0"),
                          self._extra("w0"))
        fresh = ~self._extra("valid")   # inserted during this step (fix pour): no history
        if fresh.any():
            for name, column in (("vh", atoms.v), ("v0", atoms.v), ("wh", atoms.omega),
                                 ("w0", atoms.omega)):
                self._extra(name)[fresh] = column[fresh]
        atoms.v[:] = 2.0 * vh - v0
        atoms.omega[:] = 2.0 * wh - w0
        self.v_force = atoms.v.copy()
        self.saved_history = self._save_history()

    def after_final_integrate(self) -> None:
        system = self.lmp.system
        atoms = system.atoms
        vh, wh = self._extra("vh"), self._extra("wh")
        # final_integrate kicked the extrapolated velocities: rebase the kick on v(n+1/2)
        atoms.v[:] -= vh - self._extra("v0")
        atoms.omega[:] -= wh - self._extra("w0")
        timer = self.lmp.schedule.timer
        for _ in range(self.corrections):
            self._restore_history(self.saved_history)
            timer.stamp("Modify")
            force_clear(system)
            self.fixes.call(PRE_FORCE)
            self.v_force[:] = atoms.v
            if system.pair is not None:
                system.pair.compute(self.lmp.neighbor.list, setup=False)
                timer.stamp("Pair")
            self.fixes.call(POST_FORCE)
            atoms.v[:] = vh
            atoms.omega[:] = wh
            self.fixes.call(FINAL_INTEGRATE)
        if self.reintegrate:
            self.correct_events()

    # -- history ------------------------------------------------------------------------------
    def _save_history(self):
        system = self.lmp.system
        pair = system.pair
        saved = {}
        if pair is not None and getattr(pair, "history", False):
            nlist = self.lmp.neighbor.list
            pair.sync_history(nlist)
            saved["shear"] = pair.shear.copy()
            saved["touch"] = pair.touch.copy()
        atoms = system.atoms
        saved["extra"] = {name: arr[: atoms.n].copy() for name, arr in atoms.extra.items()
                          if not name.startswith(_PREFIX)}
        return saved

    def _restore_history(self, saved) -> None:
        system = self.lmp.system
        if "shear" in saved:
            system.pair.shear[:] = saved["shear"]
            system.pair.touch[:] = saved["touch"]
        atoms = system.atoms
        for name, values in saved["extra"].items():
            atoms.extra[name][: atoms.n] = values

    # -- events -------------------------------------------------------------------------------
    def _owners(self, nlist):
        if self.owner_of[0] is not nlist:
            self.owner_of = (nlist, neigh_engine.owners(nlist.src, nlist.nlocal))
        return self.owner_of[1]

    def correct_events(self) -> None:
        system = self.lmp.system
        atoms = system.atoms
        n = atoms.n
        if n == 0:
            return
        invm = inverse_masses(atoms.rmass, atoms.mask, n, self.integrate_bits, self.freeze_bit)
        dx = np.zeros((n, 3))
        dv = np.zeros((n, 3))
        df = np.zeros((n, 3))
        v0, f0, disp, valid = (self._extra("v0"), self._extra("f0"), self._extra("disp"),
                               self._extra("valid"))
        nevents = 0
        pair = system.pair
        nlist = self.lmp.neighbor.list
        if pair is not None and nlist is not None and nlist.npairs:
            nevents += pair_events(
                nlist.xall, nlist.radius, nlist.nlocal, nlist.first, nlist.jlist,
                self._owners(nlist), nlist.newton, atoms.v, self.v_force, atoms.f, atoms.rmass,
                atoms.mask, v0, f0, disp, valid, invm, dx, dv, df, pair.model,
                pair.freeze_bit, system.dt, self.whole)
        for wall in self.walls:
            nevents += wall_events(
                atoms.x, atoms.v, self.v_force, atoms.f, atoms.radius, atoms.rmass, atoms.mask,
                wall.groupbit, v0, f0, disp, valid, invm, dx, dv, df, wall.wallstyle,
                wall.lo, wall.hi, wall.model, system.dt, self.whole)
        if nevents:
            atoms.x[:] += dx
            atoms.v[:] += dv
            atoms.f[:] += df
        self.nevents += nevents
