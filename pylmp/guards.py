"""Run-time guards: stop a run with an ERROR naming the atoms, the step and the likely cause
where LAMMPS would go on silently with NaN, or end later with a cryptic ``Lost atoms``.

Per step, in the Verlet loop (``RunGuard`` joins the run's hooks, pylmp.hooks):

* after the drift (initial_integrate, post_integrate; before atoms can be lost through a
  boundary): no atom's drift this step (dt v(n+1/2), the drift of fix nve and nve/sphere) is
  non-finite or longer than both its radius and half the neighbor skin (the distance the
  skin guarantees between two checks). An atom
  that does is out of control: the contact it came from was integrated with too large a
  timestep, or it was pushed out of a deep overlap.
* after the forces, the last half kick and end_of_step (before thermo and dump output):
  positions, velocities, forces, angular velocities and torques finite; so no output ever
  shows NaN. When the neighbor list may have gone stale (neigh_modify every > 1, delay > 0 or
  check no) and an atom moved more than half the skin since the build, the contacts are
  searched exactly and a contact missing from the list is an error.
* after the setup force computation and the fixes' setup, before the first output: the same
  finite check.

A non-finite value is traced to its cause: coincident centres (a contact with no normal), a
centre on a wall plane, or a timestep too large for the contact (pylmp.contact_time). Before
the error is raised, dump files and the log are flushed. Each check is one numba pass over the
atom arrays; benchmarks/tradeoff measures what they cost.
"""

from __future__ import annotations

import math

import numpy as np

from . import contact_time
from .engine.jit import kernel, reduction_kernel
from .engine.neighbor_kernels import max_displacement_exceeded
from .errors import LammpsError
from .hooks import END_OF_STEP, POST_INTEGRATE, SETUP, RunExtra

MAX_NAMED = 5   # atom IDs an error message lists

# switched off only to measure what the guards cost (benchmarks/tradeoff)
ENABLED = True


# -- kernels ------------------------------------------------------------------------------------
@kernel
def _drift_check(v, radius, mask, integrate_bits, dt, half_skin_sq):
    """The first time-integrated atom whose drift this step (dt v: the integrators move x by
    dt v(n+1/2)) is non-finite, or longer than its radius and half the skin, and the length
    of that step (-1, 0 if none). Positions stay finite while velocities do (after_end_of_step
    checks them all before any output)."""
    dt_sq = dt * dt
    for i in range(radius.shape[0]):
        if mask[i] & integrate_bits:
            rsq = (v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1] + v[i, 2] * v[i, 2]) * dt_sq
            if rsq != rsq or (rsq > half_skin_sq and rsq > radius[i] * radius[i]):
                return i, math.sqrt(rsq)
    return -1, 0.0


@reduction_kernel   # several accumulators; NaN/inf semantics kept
def _any_nonfinite(x, v, f, omega, torque):
    """Whether some value of the equal-length flat arrays is inf or NaN: inf * 0 and NaN * 0
    are NaN, so one sum tells. Flat (the (n, 3) columns raveled): one streaming loop."""
    total = 0.0
    for i in range(x.shape[0]):
        total += x[i] * 0.0 + v[i] * 0.0 + f[i] * 0.0 + omega[i] * 0.0 + torque[i] * 0.0
    return total != total


@kernel
def _missing_contacts(x, radius, tag, candidates, first, jlist, ltag, lo, prd, periodic,
                      binsize, most):
    """Touching pairs (c, a), c a candidate, that neither c's nor a's row of the half list
    holds (minimum image in periodic dimensions); at most ``most`` of them. The search bins
    the atoms by ``binsize`` (at least the largest contact distance)."""
    n = x.shape[0]
    nbin = np.empty(3, np.int64)
    for d in range(3):
        nbin[d] = max(1, min(int(prd[d] / binsize), 64))
    head = -np.ones(nbin[0] * nbin[1] * nbin[2], np.int64)
    nxt = np.empty(n, np.int64)
    cell = np.empty((n, 3), np.int64)
    for a in range(n):
        for d in range(3):
            cell[a, d] = min(max(int((x[a, d] - lo[d]) / prd[d] * nbin[d]), 0), nbin[d] - 1)
        b = (cell[a, 2] * nbin[1] + cell[a, 1]) * nbin[0] + cell[a, 0]
        nxt[a] = head[b]
        head[b] = a
    found = np.empty((most, 2), np.int64)
    m = 0
    for c in candidates:
        for oz in range(-1, 2):
            for oy in range(-1, 2):
                for ox in range(-1, 2):
                    b3 = (cell[c, 0] + ox, cell[c, 1] + oy, cell[c, 2] + oz)
                    index = 0
                    inside = True
                    for d in range(2, -1, -1):
                        k = b3[d]
                        if k < 0 or k >= nbin[d]:
                            if not periodic[d] or nbin[d] < 3:
                                inside = inside and (0 <= k < nbin[d])
                            k %= nbin[d]
                        index = index * nbin[d] + k
                    if not inside:
                        continue
                    a = head[index]
                    while a >= 0:
                        if a != c:
                            rsq = 0.0
                            for d in range(3):
                                delta = x[c, d] - x[a, d]
                                if periodic[d]:
                                    if delta > 0.5 * prd[d]:
                                        delta -= prd[d]
                                    elif delta < -0.5 * prd[d]:
                                        delta += prd[d]
                                rsq += delta * delta
                            radsum = radius[c] + radius[a]
                            if rsq < radsum * radsum and not _listed(c, a, tag, first,
                                                                     jlist, ltag):
                                found[m, 0] = c
                                found[m, 1] = a
                                m += 1
                                if m == most:
                                    return found
                        a = nxt[a]
    return found[:m]


@kernel
def _listed(c, a, tag, first, jlist, ltag):
    for k in range(first[c], first[c + 1]):
        if ltag[jlist[k]] == tag[a]:
            return True
    for k in range(first[a], first[a + 1]):
        if ltag[jlist[k]] == tag[c]:
            return True
    return False


# -- the guard ----------------------------------------------------------------------------------
class RunGuard(RunExtra):
    """The checks of one run (settings are read at run setup)."""

    after = (POST_INTEGRATE, END_OF_STEP, SETUP)

    def __init__(self, lmp):
        self.lmp = lmp
        system = lmp.system
        settings = system.neighbor
        skin = system.skin
        self.half_skin = 0.5 * skin
        self.half_skin_sq = self.half_skin * self.half_skin
        # with a check at every step the list is rebuilt before it can miss a contact
        self.list_may_go_stale = (settings.every > 1 or settings.delay > 0
                                  or not settings.check or settings.once)
        self.dt = system.dt
        self.integrate_bits = 0
        for fix in system.fixes:
            if fix.time_integrate:
                self.integrate_bits |= fix.groupbit
        self.xhold = np.zeros((0, 3))
        self.built_step = system.ntimestep
        self.last_list = None

    # -- hooks ------------------------------------------------------------------------------
    def after_post_integrate(self) -> None:
        """The drift of this step."""
        atoms = self.lmp.system.atoms
        i, step_length = _drift_check(atoms.v, atoms.radius, atoms.mask, self.integrate_bits,
                                      self.dt, self.half_skin_sq)
        if i >= 0:
            if not math.isfinite(step_length):
                self.fail(self.nonfinite_message(i, "velocity"))
            self.fail(self.runaway_message(i, step_length))

    def after_end_of_step(self) -> None:
        """The state the step's output will show."""
        atoms = self.lmp.system.atoms
        if _any_nonfinite(atoms.x.reshape(-1), atoms.v.reshape(-1), atoms.f.reshape(-1),
                          atoms.omega.reshape(-1), atoms.torque.reshape(-1)):
            self.fail(self.nonfinite_message())
        if self.list_may_go_stale:
            self.check_list()

    def after_setup(self) -> None:
        """After the setup forces, before the first thermo row and dump."""
        self.after_end_of_step()

    # -- stale neighbor lists ---------------------------------------------------------------
    def check_list(self) -> None:
        system = self.lmp.system
        nlist = getattr(self.lmp.neighbor, "list", None)
        if nlist is None or system.pair is None:
            return
        atoms = system.atoms
        if nlist is not self.last_list:
            self.last_list = nlist
            self.xhold = atoms.x.copy()
            self.built_step = system.ntimestep
            return
        if max_displacement_exceeded(atoms.x, self.xhold, atoms.n, self.half_skin_sq):
            missing = self.missing_contact(nlist)
            if missing is not None:
                self.fail(self.stale_message(*missing))

    def missing_contact(self, nlist):
        """(row a, row b): a touching pair the list lacks, among atoms that moved more than
        half the skin since the build; None if the list still has every contact."""
        system = self.lmp.system
        atoms = system.atoms
        moved = np.flatnonzero(np.sum((atoms.x - self.xhold) ** 2, axis=1) > self.half_skin_sq)
        if len(moved) == 0 or atoms.n != nlist.nlocal:
            return None
        box = system.box
        periodic = box.periodic
        binsize = 2.0 * float(atoms.radius.max())
        pairs = _missing_contacts(atoms.x, atoms.radius, atoms.id, moved, nlist.first,
                                  nlist.jlist, nlist.tag, box.lo, box.prd, periodic,
                                  binsize if binsize > 0.0 else 1.0, 16)
        settings = system.neighbor
        for c, a in pairs:
            types = (int(atoms.type[c]), int(atoms.type[a]))
            if types in settings.exclude_types or types[::-1] in settings.exclude_types:
                continue
            mc, ma = int(atoms.mask[c]), int(atoms.mask[a])
            if any((mc & g1 and ma & g2) or (mc & g2 and ma & g1)
                   for g1, g2 in settings.exclude_groups):
                continue
            if settings.exclude_molecules and _molecule_excluded(system, c, a, mc, ma):
                continue
            return int(c), int(a)
        return None

    # -- messages ---------------------------------------------------------------------------
    def ids(self, rows) -> str:
        ids = [str(int(self.lmp.system.atoms.id[r])) for r in rows[:MAX_NAMED]]
        more = f" (and {len(rows) - MAX_NAMED} more)" if len(rows) > MAX_NAMED else ""
        return " ".join(ids) + more

    def nonfinite_message(self, first: int = 0, what: str | None = None) -> str:
        system = self.lmp.system
        a = system.atoms
        bad = ~(np.isfinite(a.x).all(axis=1) & np.isfinite(a.v).all(axis=1)
                & np.isfinite(a.f).all(axis=1) & np.isfinite(a.omega).all(axis=1)
                & np.isfinite(a.torque).all(axis=1))
        rows = np.flatnonzero(bad)
        if len(rows) == 0:
            rows = np.array([first])
        if what is None:
            kinds = [name for name in ("position", "velocity", "force", "angular velocity",
                                       "torque")
                     if not np.isfinite(getattr(a, _COLUMN[name])[rows]).all()]
            what = "/".join(kinds) or "value"
        plural = "s" if len(rows) > 1 else ""
        return (f"Non-finite {what} on atom{plural} {self.ids(rows)} at step "
                f"{system.ntimestep}: {cause_of_nonfinite(self.lmp)}")

    def runaway_message(self, i: int, length: float) -> str:
        system = self.lmp.system
        a = system.atoms
        step = self.dt * np.sqrt(np.sum(a.v ** 2, axis=1))
        rows = np.flatnonzero((step > self.half_skin) & (step > a.radius)
                              & ((a.mask & self.integrate_bits) != 0))
        return (f"Atom{'s' if len(rows) > 1 else ''} {self.ids(rows)} moved {length:.4g} in "
                f"one step at step {system.ntimestep}, more than the radius "
                f"({a.radius[i]:.4g}) and half the neighbor skin ({self.half_skin:.4g}): "
                f"{cause_of_runaway(self.lmp)}")

    def stale_message(self, c: int, a: int) -> str:
        system = self.lmp.system
        atoms = system.atoms
        moved = float(np.sqrt(np.sum((atoms.x[c] - self.xhold[c]) ** 2)))
        return (f"Atom {int(atoms.id[c])} moved {moved:.4g} since the neighbor list was built "
                f"at step {self.built_step}, more than half the skin ({self.half_skin:.4g}), "
                f"and its contact with atom {int(atoms.id[a])} is missing from the list at "
                f"step {system.ntimestep}: use neigh_modify every 1 delay 0 check yes or a "
                "larger neighbor skin")

    def fail(self, message: str):
        flush_outputs(self.lmp)
        raise LammpsError(message)


_COLUMN = {"position": "x", "velocity": "v", "force": "f", "angular velocity": "omega",
           "torque": "torque"}


def extras(lmp) -> list[RunGuard]:
    """The guards a run adds to its hooks (none while benchmarks/tradeoff measures them)."""
    return [RunGuard(lmp)] if ENABLED else []


# -- causes -------------------------------------------------------------------------------------
def coincident_pairs(lmp) -> list[tuple[int, int]]:
    """Row pairs of atoms whose centres coincide exactly (a contact with no normal)."""
    atoms = lmp.system.atoms
    if atoms.n < 2:
        return []
    x = atoms.x
    finite = np.flatnonzero(np.isfinite(x).all(axis=1))
    _, inverse, counts = np.unique(x[finite], axis=0, return_inverse=True,
                                   return_counts=True)
    pairs = []
    for group in np.flatnonzero(counts > 1):
        rows = finite[np.flatnonzero(inverse.ravel() == group)]
        pairs.append((int(rows[0]), int(rows[1])))
    return pairs


def centres_on_walls(lmp) -> list[tuple[int, object]]:
    """(row, fix) of grains whose centre lies on a granular wall (a contact with no normal)."""
    from .engine import walls

    system = lmp.system
    atoms = system.atoms
    found = []
    for fix in system.fixes:
        if fix.style_name != "wall/gran" or not atoms.n:
            continue
        in_group = (atoms.mask & fix.groupbit) != 0
        if fix.wallstyle == walls.ZCYLINDER:
            rxy = np.hypot(atoms.x[:, 0], atoms.x[:, 1])
            on = in_group & ((rxy == fix.cylradius) | ((rxy == 0.0)
                                                      & (fix.cylradius <= atoms.radius)))
        else:
            xd = atoms.x[:, fix.wallstyle]
            on = in_group & ((xd == fix.lo) | (xd == fix.hi))
        found += [(int(r), fix) for r in np.flatnonzero(on)]
    return found


def _timestep_cause(lmp, fallback: str) -> str:
    found = contact_time.estimate(lmp)
    dt = lmp.system.dt
    if found is not None and found.steps(dt) < contact_time.MIN_STEPS_PER_CONTACT:
        return (f"the timestep is too large for the contact (dt = {dt:g}, shortest contact "
                f"time t_c = {found.t_c:.4g} from {found.source}: {found.steps(dt):.3g} steps "
                "per contact)")
    return fallback


def cause_of_nonfinite(lmp) -> str:
    atoms = lmp.system.atoms
    pairs = coincident_pairs(lmp)
    if pairs:
        a, b = pairs[0]
        return (f"atoms {int(atoms.id[a])} and {int(atoms.id[b])} have coincident centres "
                "(a contact with no normal direction)")
    on_wall = centres_on_walls(lmp)
    if on_wall:
        row, fix = on_wall[0]
        return (f"atom {int(atoms.id[row])} has its centre on the wall of fix {fix.id} "
                "(a contact with no normal direction)")
    for fix in lmp.system.fixes:
        if (fix.style_name in ("wall/gran", "wall/gran/region")
                and not math.isfinite(getattr(fix, "xt", 0.0))):
            return (f"fix {fix.id} {fix.style_name} has gamma_n = 0, and its tangential "
                    "damping is gamma_t/gamma_n = 0/0 (LAMMPS's classic wall models "
                    "divide): use a small gamma_n")
    return _timestep_cause(lmp, "a force diverged (an overlap too deep for the timestep, or "
                                "a fix or variable producing inf/NaN)")


def cause_of_runaway(lmp) -> str:
    return _timestep_cause(lmp, "the timestep is too large for its contacts, or it was pushed "
                                "out of a deep overlap")


def arithmetic_error(lmp, exc: ArithmeticError) -> LammpsError:
    """A kernel divided by zero (numba raises where C++ yields inf): the same diagnosis."""
    flush_outputs(lmp)
    system = lmp.system
    pairs = coincident_pairs(lmp)
    if pairs:
        rows = np.array(sorted({r for p in pairs for r in p}))
        ids = " ".join(str(int(system.atoms.id[r])) for r in rows[:MAX_NAMED])
        return LammpsError(f"Non-finite force on atoms {ids} at step {system.ntimestep}: "
                           f"{cause_of_nonfinite(lmp)}")
    on_wall = centres_on_walls(lmp)
    if on_wall:
        ids = " ".join(str(int(system.atoms.id[r])) for r, _ in on_wall[:MAX_NAMED])
        return LammpsError(f"Non-finite force on atom {ids} at step {system.ntimestep}: "
                           f"{cause_of_nonfinite(lmp)}")
    return LammpsError(f"Division by zero in the forces at step {system.ntimestep} ({exc}): "
                       f"{cause_of_nonfinite(lmp)}")


def flush_outputs(lmp) -> None:
    """Dump files and screen/log to disk: what was written so far survives the stop."""
    for dump in getattr(lmp.system, "dumps", []):
        fp = getattr(dump, "fp", None)
        if fp is not None:
            try:
                fp.flush()
            except (OSError, ValueError):
                pass
    out = getattr(lmp, "out", None)
    if out is not None:
        out.flush()


def _molecule_excluded(system, c: int, a: int, mc: int, ma: int) -> bool:
    """Whether neigh_modify exclude molecule/* removes the pair of owned atoms c, a."""
    molecule = system.atoms.molecule
    same = molecule is not None and molecule[c] == molecule[a]
    return any(mc & (1 << index) and ma & (1 << index) and same == intra
               for index, intra in system.neighbor.exclude_molecules)
