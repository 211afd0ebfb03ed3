"""The contact time a scene's timestep has to resolve, reported at run setup (a pylmp note).

The shortest contact is the one between the two lightest mobile grains (smallest effective
mass), or a grain and a wall (fix wall/gran: the wall is immovable, m_eff = the grain's mass):

* Hookean (gran/hooke*, wall hooke*): the normal motion is a damped oscillator,
  m_eff d'' = -kn d - m_eff gamma_n d', so t_c = pi / sqrt(kn/m_eff - gamma_n^2/4) whatever the
  impact speed. Overdamped contacts do not rebound; their time scale is pi sqrt(m_eff/kn).
* Hertzian (gran/hertz/history, wall hertz/history): F = kn sqrt(R_eff) d^(3/2), so the
  contact time falls with the impact speed v as v^(-1/5): t_c = 2.94328 d_max / v with
  d_max = (5 m_eff v^2 / (4 kn sqrt(R_eff)))^(2/5) (elastic Hertz; damping lengthens it a
  little). v is an upper estimate, so t_c a lower one: the largest of twice the fastest
  grain's speed (a head-on collision), the speed of a fall through the box's largest extent
  under the scene's gravity, and fix pour's insertion speed plus that fall.

Grains fix pour will insert count with the smallest mass its diameter and density ranges allow.
The setup note states t_c and dt/t_c; a WARNING follows when the timestep resolves the contact
with fewer steps than benchmarks/tradeoff shows are needed for a restitution error below ~15%.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .engine import walls

# t_c = HERTZ_DURATION * d_max / v for F ~ d^(3/2): 2 * integral_0^1 du / sqrt(1 - u^(5/2))
HERTZ_DURATION = 0.8 * math.sqrt(math.pi) * math.gamma(0.4) / math.gamma(0.9)
# velocity Verlet's restitution error per unit dt/t_c (first order), measured at dt = t_c/20
# and t_c/50 by benchmarks/tradeoff (7% and 2.7%, worst collision phase)
VERLET_ERROR_PER_DT = 1.4
# fewer steps per contact than this and the restitution error passes ~15%: warn
MIN_STEPS_PER_CONTACT = 10


@dataclass
class ContactTime:
    t_c: float          # the shortest estimated contact duration
    source: str         # what contact it is: "pair gran/hooke/history" or "fix w wall/gran"
    meff: float         # its effective mass
    stiffness: float    # sqrt(kn / m_eff) (Hookean) or the Hertzian frequency at d_max
    overdamped: bool
    speed: float        # the impact speed a Hertzian estimate used (0 for Hookean)

    def steps(self, dt: float) -> float:
        return self.t_c / dt if dt > 0.0 else math.inf

    def unstable(self, dt: float) -> bool:
        """Velocity Verlet on a linear spring diverges for dt > 2/omega."""
        return dt * self.stiffness > 2.0


def hooke_time(kn: float, gamman: float, meff: float) -> tuple[float, float, bool]:
    """(t_c, omega_0, overdamped) of a Hookean contact."""
    omega0_sq = kn / meff
    damped = omega0_sq - 0.25 * gamman * gamman
    if damped > 0.0:
        return math.pi / math.sqrt(damped), math.sqrt(omega0_sq), False
    return math.pi / math.sqrt(omega0_sq), math.sqrt(omega0_sq), True


def hertz_time(kn: float, reff: float, meff: float, speed: float) -> tuple[float, float]:
    """(t_c, omega at the deepest overlap) of an elastic Hertzian contact at impact speed v."""
    stiffness = kn * math.sqrt(reff)
    dmax = (1.25 * meff * speed * speed / stiffness) ** 0.4
    omega = math.sqrt(1.5 * stiffness * math.sqrt(dmax) / meff)
    return HERTZ_DURATION * dmax / speed, omega


def _lightest(lmp):
    """(m1, r1, m2, r2): the two lightest mobile grains (present or to be poured), their radii;
    m2 is None when only one mobile grain can exist."""
    system = lmp.system
    atoms = system.atoms
    frozen_bit = 0
    for fix in system.fixes:
        if fix.style_name == "freeze":
            frozen_bit |= fix.groupbit
    mobile = (atoms.mask & frozen_bit) == 0 if atoms.n else np.zeros(0, bool)
    mass, radius = atoms.rmass[mobile], atoms.radius[mobile]
    # the two smallest (mass, radius) pairs, as sorting the pairs would order them
    lightest = np.lexsort((radius, mass))[:2]
    candidates = list(zip(mass[lightest], radius[lightest]))
    for fix in system.fixes:
        if fix.style_name == "pour":
            r = {"one": fix.radius_one, "range": fix.radius_lo}.get(fix.dstyle)
            if r is None:
                r = min(fix.radius_poly)
            m = 4.0 * math.pi / 3.0 * r ** 3 * fix.density_lo
            candidates = sorted(candidates + [(m, r), (m, r)])[:2]
    candidates = [(float(m), float(r)) for m, r in candidates if m > 0.0]
    if not candidates:
        return None
    m1, r1 = candidates[0]
    m2, r2 = candidates[1] if len(candidates) > 1 else (None, None)
    return m1, r1, m2, r2, bool(atoms.n and np.any(~mobile))


def impact_speed(lmp) -> float:
    """An upper estimate of the fastest impact (see the module doc)."""
    system = lmp.system
    atoms = system.atoms
    speed = 0.0
    if atoms.n:
        v = atoms.v
        speed = 2.0 * float(np.sqrt(np.max(np.einsum("ij,ij->i", v, v))))
    g = sum(abs(getattr(f, "magnitude", 0.0)) for f in system.fixes if f.style_name == "gravity")
    height = float(np.max(system.box.hi - system.box.lo)) if system.box.defined else 0.0
    fall_sq = 2.0 * g * height
    speed = max(speed, math.sqrt(fall_sq))
    for fix in system.fixes:
        if fix.style_name == "pour":
            vin = math.sqrt(max(abs(fix.vxlo), abs(fix.vxhi)) ** 2
                            + max(abs(fix.vylo), abs(fix.vyhi), abs(fix.vy)) ** 2
                            + fix.vz ** 2)
            speed = max(speed, math.sqrt(vin * vin + fall_sq))
    return speed


def estimate(lmp) -> ContactTime | None:
    """The shortest contact of the scene, None if it has no granular contacts to resolve."""
    system = lmp.system
    lightest = _lightest(lmp)
    if lightest is None:
        return None
    m1, r1, m2, r2, has_frozen = lightest
    found: list[ContactTime] = []
    speed = None

    def add(source, kn, gamman, meff, reff, hertz):
        nonlocal speed
        if kn <= 0.0 or meff <= 0.0:
            return
        if hertz:
            if speed is None:
                speed = impact_speed(lmp)
            if speed <= 0.0:
                return
            t_c, omega = hertz_time(kn, reff, meff, speed)
            found.append(ContactTime(t_c, source, meff, omega, False, speed))
        else:
            t_c, omega, overdamped = hooke_time(kn, gamman, meff)
            found.append(ContactTime(t_c, source, meff, omega, overdamped, 0.0))

    pair = system.pair
    if pair is not None and hasattr(pair, "kn"):
        source = f"pair {pair.style_name}"
        if m2 is not None:
            add(source, pair.kn, pair.gamman, m1 * m2 / (m1 + m2), r1 * r2 / (r1 + r2),
                pair.hertz)
        if has_frozen:   # a frozen partner: m_eff is the mobile grain's mass
            add(source, pair.kn, pair.gamman, m1, r1 / 2.0, pair.hertz)
    for fix in system.fixes:
        # a region wall counted as flat (R_eff = r; a concave face's is a little larger)
        if (fix.style_name in ("wall/gran", "wall/gran/region")
                and getattr(fix, "granular", None) is None):
            add(f"fix {fix.id} {fix.style_name}", fix.kn, fix.damp, m1, r1,
                fix.normal_model == walls.NORMAL_HERTZ)
    return min(found, key=lambda c: c.t_c) if found else None


def note(lmp, found: ContactTime) -> str:
    dt = lmp.system.dt
    what = f"{found.source}, m_eff {found.meff:.4g}"
    if found.speed:
        what += f", impact speed <= {found.speed:.4g}"
    if found.overdamped:
        what += ", overdamped"
    return (f"Contact time estimate: shortest t_c = {found.t_c:.4g} ({what}): "
            f"dt/t_c = {dt / found.t_c:.3g}, {found.steps(dt):.3g} steps per contact")


def warning(lmp, found: ContactTime) -> str | None:
    dt = lmp.system.dt
    steps = found.steps(dt)
    if found.unstable(dt):
        return (f"Timestep {dt:g} is too large for the shortest contact (t_c = {found.t_c:.4g}, "
                f"{steps:.3g} steps): velocity Verlet is unstable for dt > 2 sqrt(m_eff/k); "
                "expect lost atoms or a pylmp guard error")
    if steps < MIN_STEPS_PER_CONTACT:
        error = 100.0 * VERLET_ERROR_PER_DT / steps
        return (f"Timestep {dt:g} resolves the shortest contact (t_c = {found.t_c:.4g}) with "
                f"only {steps:.3g} steps: restitution errors near {error:.0f}% "
                "(benchmarks/tradeoff); use dt <= t_c/20 or run_style pylmp/accurate")
    return None


def report(lmp) -> None:
    """At run setup: the note (and warning) once for each scene and timestep it describes."""
    system = lmp.system
    found = estimate(lmp)
    if found is None:
        return
    text = note(lmp, found)
    if getattr(system, "contact_note", None) == text:
        return
    system.contact_note = text
    lmp.out.message(text)
    caution = warning(lmp, found)
    if caution is not None:
        lmp.out.warning(caution)
