"""Head-on collisions of equal grains with known answers, many at once.

One deck holds ``npairs`` pairs of grains (diameter 1, density 1), each pair alone on its own
line along x, approaching at relative speed ``speed``. The pairs differ only in their initial
gap, which spreads the moment their contact starts over one timestep: the worst and the
typical error over all collision phases come out of one run (and the run has enough atoms
to time an atom-step).

From the final state (all pairs separated and flying freely) each pair gives:
  restitution e    = separation speed / approach speed
  contact duration = exit time - entry time; entry = gap / speed (free flight), exit from
                     the final gap and speed traced back (free flight again)
  energy kept      = e^2 (the kinetic energy of the relative motion; no rotation head-on)

Closed forms: Hookean t_c = pi / sqrt(kn/m_eff - gamma_n^2/4), e = exp(-gamma_n t_c / 2);
Hertzian with gamma_n = 0: t_c = 2.94328 d_max / v, e = 1. Hertzian damping has no closed
form: its reference is the same contact ODE solved with small RK4 steps (_hertz_ode).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from pylmp.contact_time import HERTZ_DURATION, hertz_time, hooke_time

DIAMETER = 1.0
DENSITY = 1.0
MASS = math.pi / 6.0 * DIAMETER ** 3 * DENSITY
MEFF = 0.5 * MASS
REFF = 0.25 * DIAMETER
SPACING = 2.0          # between the pairs' lines, in y and z


@dataclass
class Collision:
    model: str = "hooke"            # "hooke" (gran/hooke) or "hertz" (gran/hertz/history)
    kn: float = 2000.0
    gamman: float = 50.0
    speed: float = 1.0
    steps_per_contact: float = 20.0
    npairs: int = 64
    skin: float = 0.3
    every: int = 1
    check: bool = True
    lead: int = 1                   # steps of free flight before the first onset
    extra: list = field(default_factory=list)   # more commands before the run

    @property
    def t_c(self) -> float:
        return reference(self)[1]

    @property
    def dt(self) -> float:
        return self.t_c / self.steps_per_contact

    def gaps(self) -> np.ndarray:
        """Gaps that put the contact onsets uniformly over the step after ``lead`` steps."""
        step = self.speed * self.dt
        return step * (self.lead + (np.arange(self.npairs) + 0.5) / self.npairs)

    def nsteps(self) -> int:
        """The lead, the contact, a margin of 0.6 t_c to separate."""
        return int(math.ceil(self.lead + 1.0 + 1.6 * self.steps_per_contact)) + 2

    def data_file(self) -> str:
        side = int(math.ceil(math.sqrt(self.npairs)))
        lines = ["pylmp tradeoff: head-on collisions", "", f"{2 * self.npairs} atoms",
                 "1 atom types", "", "-5 5 xlo xhi", f"-2 {side * SPACING + 2} ylo yhi",
                 f"-2 {side * SPACING + 2} zlo zhi", "", "Atoms # sphere", ""]
        velocities = ["", "Velocities", ""]
        for k, gap in enumerate(self.gaps()):
            y = SPACING * (k % side)
            z = SPACING * (k // side)
            half = 0.5 * (DIAMETER + gap)
            for m, (x, vx) in enumerate(((-half, 0.5 * self.speed),
                                         (half, -0.5 * self.speed))):
                atom_id = 2 * k + m + 1
                lines.append(f"{atom_id} 1 {DIAMETER} {DENSITY} {x:.17g} {y} {z}")
                velocities.append(f"{atom_id} {vx:.17g} 0 0 0 0 0")
        return "\n".join(lines + velocities) + "\n"

    def deck(self) -> str:
        style = "gran/hooke" if self.model == "hooke" else "gran/hertz/history"
        return "\n".join([
            "atom_style sphere",
            "boundary f f f",
            "comm_modify vel yes",
            "newton off",
            "read_data collisions.data",
            f"pair_style {style} {self.kn} NULL {self.gamman} NULL 0.0 0",
            "pair_coeff * *",
            f"neighbor {self.skin} bin",
            f"neigh_modify every {self.every} delay 0 check {'yes' if self.check else 'no'}",
            f"timestep {self.dt:.17g}",
            "fix 1 all nve/sphere",
            *self.extra,
            "thermo 0",
            f"dump final all custom {self.nsteps()} final.dump id x vx",
            "dump_modify final format float %.17g sort id",
            f"run {self.nsteps()}",
            "",
        ])

    def write(self, workdir: Path) -> tuple[str, Path]:
        workdir.mkdir(parents=True, exist_ok=True)
        data = workdir / "collisions.data"
        data.write_text(self.data_file())
        return self.deck(), data


def last_frame(path: Path) -> np.ndarray:
    """The last snapshot of a dump custom file (id x vx), rows by id."""
    lines = path.read_text().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    rows = [line.split() for line in lines[start + 1:] if line.strip()]
    data = np.array(rows, dtype=float)
    return data[np.argsort(data[:, 0])]


@dataclass
class Outcome:
    restitution: np.ndarray   # per pair
    duration: np.ndarray
    t_end: float


def measure(scene: Collision, frame: np.ndarray) -> Outcome:
    """Per pair: restitution and contact duration from the final state (see the module)."""
    a = frame[0::2]
    b = frame[1::2]
    v_sep = b[:, 2] - a[:, 2]
    gap_end = b[:, 1] - a[:, 1] - DIAMETER
    t_end = scene.nsteps() * scene.dt
    t_in = scene.gaps() / scene.speed
    t_out = t_end - gap_end / v_sep
    return Outcome(v_sep / scene.speed, t_out - t_in, t_end)


def _hertz_ode(scene: Collision, tol: float = 1e-13) -> tuple[float, float]:
    """(e, t_c) of the Hertzian contact ODE of gran/hertz/history, m_eff d'' = -(kn d +
    m_eff gamma_n d') sqrt(d R_eff), by RK4 with step doubling (local error below ``tol``
    relative to the impact's scales; the steps shrink where sqrt(d) makes the force singular,
    at onset and end) and the end located by halving the last step."""
    kn, gamma = scene.kn, scene.gamman
    sqrt_r = math.sqrt(REFF)
    v = scene.speed
    guess, _ = hertz_time(kn, REFF, MEFF, v)
    dmax = v * guess / HERTZ_DURATION

    def rhs(d, rate):
        return rate, -(kn * d + MEFF * gamma * rate) * math.sqrt(max(d, 0.0)) * sqrt_r / MEFF

    def rk4(d, rate, h):
        a1 = rhs(d, rate)
        a2 = rhs(d + 0.5 * h * a1[0], rate + 0.5 * h * a1[1])
        a3 = rhs(d + 0.5 * h * a2[0], rate + 0.5 * h * a2[1])
        a4 = rhs(d + h * a3[0], rate + h * a3[1])
        return (d + h / 6.0 * (a1[0] + 2.0 * a2[0] + 2.0 * a3[0] + a4[0]),
                rate + h / 6.0 * (a1[1] + 2.0 * a2[1] + 2.0 * a3[1] + a4[1]))

    t, d, rate = 0.0, 0.0, v
    h = 1e-6 * guess
    while True:
        whole = rk4(d, rate, h)
        half = rk4(*rk4(d, rate, 0.5 * h), 0.5 * h)
        error = max(abs(whole[0] - half[0]) / dmax, abs(whole[1] - half[1]) / v) / 15.0
        if error > tol:
            h *= max(0.2, 0.9 * (tol / error) ** 0.2)
            continue
        if t > 0.5 * guess and half[0] <= 0.0:
            if h < 1e-15 * guess:
                return -half[1] / v, t + h
            h *= 0.5   # the end lies in this step: close in on it
            continue
        t, (d, rate) = t + h, half
        h *= min(2.0, 0.9 * (tol / max(error, 1e-300)) ** 0.2)


_REFERENCE: dict = {}


def reference(scene: Collision) -> tuple[float, float, str]:
    """(e, t_c, where they come from) for the scene's contact."""
    key = (scene.model, scene.kn, scene.gamman, scene.speed)
    if key not in _REFERENCE:
        if scene.model == "hooke":
            t_c, _, overdamped = hooke_time(scene.kn, scene.gamman, MEFF)
            assert not overdamped
            _REFERENCE[key] = (math.exp(-0.5 * scene.gamman * t_c), t_c, "closed form")
        elif scene.gamman == 0.0:
            stiffness = scene.kn * math.sqrt(REFF)
            dmax = (1.25 * MEFF * scene.speed ** 2 / stiffness) ** 0.4
            _REFERENCE[key] = (1.0, HERTZ_DURATION * dmax / scene.speed, "closed form")
        else:
            e, t_c = _hertz_ode(scene)
            _REFERENCE[key] = (e, t_c, "contact ODE, fine RK4")
    return _REFERENCE[key]


@dataclass
class Errors:
    restitution_max: float    # worst relative error over the collision phases
    restitution_rms: float
    duration_max: float
    energy_max: float         # |e^2 / e_ref^2 - 1|, the kinetic energy kept


def errors(scene: Collision, outcome: Outcome) -> Errors:
    e_ref, t_ref, _ = reference(scene)
    rel_e = outcome.restitution / e_ref - 1.0
    rel_t = outcome.duration / t_ref - 1.0
    rel_energy = (outcome.restitution / e_ref) ** 2 - 1.0
    return Errors(float(np.max(np.abs(rel_e))), float(np.sqrt(np.mean(rel_e ** 2))),
                  float(np.max(np.abs(rel_t))), float(np.max(np.abs(rel_energy))))


@dataclass
class Cradle(Collision):
    """Rows of ``length`` grains on a line (Newton's cradle): the first strikes the others,
    which rest ``rest_gap`` apart, so contacts overlap in time and grains feel several at once.
    No closed form: the reference is the same scene at a much smaller timestep. The collision
    phases are set by ``phase_steps`` steps per contact whatever the run's timestep, so runs at
    different timesteps start from the same state."""

    length: int = 4
    rest_gap: float = 0.002
    phase_steps: float = 20.0
    duration: float = 8.0       # run time in units of t_c

    def gaps(self) -> np.ndarray:
        step = self.speed * self.t_c / self.phase_steps
        return step * (1.0 + (np.arange(self.npairs) + 0.5) / self.npairs)

    def nsteps(self) -> int:
        return int(round(self.duration * self.steps_per_contact))

    def data_file(self) -> str:
        side = int(math.ceil(math.sqrt(self.npairs)))
        natoms = self.length * self.npairs
        lines = ["pylmp tradeoff: cradles", "", f"{natoms} atoms", "1 atom types", "",
                 f"-3 {self.length * (DIAMETER + self.rest_gap) + 3} xlo xhi",
                 f"-2 {side * SPACING + 2} ylo yhi", f"-2 {side * SPACING + 2} zlo zhi", "",
                 "Atoms # sphere", ""]
        velocities = ["", "Velocities", ""]
        atom_id = 0
        for k, gap in enumerate(self.gaps()):
            y = SPACING * (k % side)
            z = SPACING * (k // side)
            for m in range(self.length):
                atom_id += 1
                x = -gap if m == 0 else (m - 1) * (DIAMETER + self.rest_gap) + DIAMETER
                x -= 0.5 * DIAMETER
                lines.append(f"{atom_id} 1 {DIAMETER} {DENSITY} {x:.17g} {y} {z}")
                vx = self.speed if m == 0 else 0.0
                velocities.append(f"{atom_id} {vx:.17g} 0 0 0 0 0")
        return "\n".join(lines + velocities) + "\n"
