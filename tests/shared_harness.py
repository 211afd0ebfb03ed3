"""What the differential tests of every area share (conftest.py makes the main pieces fixtures):

- granular scenes built from parameters (``Grains`` and its two front ends, the random
  overlapping packs of the pair and neighbor tests and the explicit grains of the fix tests),
  written as a LAMMPS data file at full precision plus the deck lines that read it;
- real LAMMPS running such a scene with a per-atom dump every step or every few;
- pylmp running the same scene in-process (``InProcess``: a System built from the numbers
  LAMMPS derived from the data file, the real commands, pylmp.verlet's Verlet loop, the real
  neighbor engine or none), recording the per-atom state by atom ID;
- pylmp's interpreter running a whole deck text in-process (``run_deck``), for the tests that
  look at the System, the screen text or the error a deck ends with;
- the error a LAMMPS run printed, without the source location LAMMPS appends to it.
"""

from __future__ import annotations

import io
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from pylmp.compare.diff import read_dump
from pylmp.compare.engines import run_lammps
from pylmp.errors import LammpsError
from pylmp.interpreter import Interpreter
from pylmp.neighbor import Neighbor
from pylmp.output.log import Output
from pylmp.output.timer import Timer
from pylmp.registry import load_all, lookup_command
from pylmp.system import System
from pylmp.verlet import run

COLUMNS = ("id type radius mass x y z vx vy vz omegax omegay omegaz "
           "fx fy fz tqx tqy tqz").split()
STATE = ("x", "v", "omega", "f", "torque")


# --- scenes --------------------------------------------------------------------------------

def overlapping_pack(n, dimension=3, radius=(0.2, 0.6), overlap=(0.05, 0.4), seed=1,
                     lo=None, hi=None, periodic=(True, True, True)):
    """n grains, each placed against a random earlier one overlapping it by a fraction of the
    radius sum drawn from ``overlap`` and overlapping no other grain by more than the largest
    fraction; returns (x, radius, lo, hi). Periodic dimensions wrap; in the others grains stay
    a diameter away from the box sides."""
    rng = np.random.default_rng(seed)
    rad = rng.uniform(*radius, n)
    if lo is None:
        side = (n * (2 * rad.mean()) ** dimension) ** (1.0 / dimension)
        lo = np.zeros(3)
        hi = np.array([side + (0.0 if periodic[d] else 4 * radius[1]) for d in range(3)])
        if dimension == 2:
            lo[2], hi[2] = -0.5, 0.5
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    prd = hi - lo
    x = np.zeros((n, 3))
    x[0, :dimension] = 0.5 * (lo + hi)[:dimension]
    k = 1
    while k < n:
        anchor = rng.integers(k)
        direction = rng.normal(size=3)
        if dimension == 2:
            direction[2] = 0.0
        direction /= np.linalg.norm(direction)
        dist = (rad[anchor] + rad[k]) * (1.0 - rng.uniform(*overlap))
        p = x[anchor] + dist * direction
        inside = True
        for d in range(dimension):
            if periodic[d]:
                p[d] = lo[d] + np.mod(p[d] - lo[d], prd[d])
            elif not (lo[d] + 2 * rad[k] <= p[d] <= hi[d] - 2 * rad[k]):
                inside = False
        if not inside:
            continue
        delta = x[:k] - p
        for d in range(dimension):
            if periodic[d]:
                delta[:, d] -= prd[d] * np.round(delta[:, d] / prd[d])
        gap = np.linalg.norm(delta, axis=1) / (rad[:k] + rad[k])
        if gap.min() >= 1.0 - overlap[1]:
            x[k] = p
            k += 1
    return x, rad, lo, hi


class Grains:
    """Grains in a box: positions x, velocities v, spins omega, diameters, densities, types
    (numpy arrays, rows by atom ID - 1) and the deck settings that go with them. Subclasses set
    the attributes; ``units``, ``newton`` and ``dt`` of None leave LAMMPS's default (no line)."""

    units: str | None = None
    newton: bool | None = None
    comm_vel: bool = False
    dt: float | None = None
    prelude: list = []          # LAMMPS-only lines before read_data

    @property
    def n(self) -> int:
        return len(self.x)

    def all_groups(self) -> dict:
        """Group name -> atom IDs."""
        return dict(self.groups)

    def data_file(self) -> str:
        def r(value) -> str:
            return repr(float(value))

        lines = ["LAMMPS data file written by the pylmp tests", "", f"{self.n} atoms",
                 f"{self.ntypes} atom types", ""]
        for d, name in enumerate("xyz"):
            lines.append(f"{r(self.lo[d])} {r(self.hi[d])} {name}lo {name}hi")
        lines += ["", "Atoms # sphere", ""]
        for i in range(self.n):
            lines.append(f"{i + 1} {self.type[i]} {r(self.diameter[i])} "
                         f"{r(self.density[i])} " + " ".join(r(c) for c in self.x[i]))
        lines += ["", "Velocities", ""]
        for i in range(self.n):
            lines.append(f"{i + 1} " + " ".join(r(c) for c in self.v[i]) + " "
                         + " ".join(r(c) for c in self.omega[i]))
        return "\n".join(lines) + "\n"

    def head(self) -> list[str]:
        """The deck lines that set the scene up from scene.data."""
        lines = [f"units {self.units}"] if self.units is not None else []
        lines += [f"dimension {self.dimension}", "atom_style sphere", f"boundary {self.boundary}"]
        if self.newton is not None:
            lines.append(f"newton {'on' if self.newton else 'off'}")
        if self.comm_vel:
            lines.append("comm_modify vel yes")
        lines += [*self.prelude, "read_data scene.data"]
        if self.dt is not None:
            lines.append(f"timestep {float(self.dt)!r}")
        for name, ids in self.all_groups().items():
            lines.append(f"group {name} id " + " ".join(map(str, ids)))
        return lines


@dataclass
class Pack(Grains):
    """Grains at given positions and radii with random velocities, spins and densities (from
    ``seed``), types cycling through ``ntypes``, LAMMPS's periodic defaults: the scenes of the
    pair and neighbor tests."""

    x: np.ndarray
    radius: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    dimension: int = 3
    boundary: str = "p p p"
    ntypes: int = 1
    seed: int = 2
    newton: bool = False
    dt: float = 1.0e-4
    frozen: list = field(default_factory=list)      # atom IDs of the group "frozen"
    groups: dict = field(default_factory=dict)      # other groups: name -> atom IDs
    prelude: list = field(default_factory=list)     # LAMMPS-only lines before read_data
    comm_vel = True

    def __post_init__(self):
        rng = np.random.default_rng(self.seed)
        n = len(self.x)
        self.v = rng.normal(size=(n, 3))
        self.omega = rng.normal(size=(n, 3)) * 3.0
        if self.dimension == 2:
            self.v[:, 2] = 0.0
            self.omega[:, :2] = 0.0
        self.density = rng.uniform(1.0, 3.0, n)
        self.type = 1 + np.arange(n) % self.ntypes

    @property
    def diameter(self) -> np.ndarray:
        return 2 * self.radius

    def all_groups(self) -> dict:
        return {**({"frozen": self.frozen} if self.frozen else {}), **self.groups}


class Explicit(Grains):
    """Grains with every value given (one atom type, fixed walls by default): the scenes of
    the fix tests."""

    def __init__(self, x, v, omega, diameter, density, lo=(0, 0, 0), hi=(10, 10, 10),
                 dimension=3, boundary="f f f", units="lj", dt=None):
        self.x = np.asarray(x, float)
        n = len(self.x)
        self.v = np.asarray(v, float).reshape(n, 3)
        self.omega = np.asarray(omega, float).reshape(n, 3)
        self.diameter = np.broadcast_to(np.asarray(diameter, float), (n,)).copy()
        self.density = np.broadcast_to(np.asarray(density, float), (n,)).copy()
        self.lo, self.hi = np.asarray(lo, float), np.asarray(hi, float)
        self.dimension, self.boundary, self.units, self.dt = dimension, boundary, units, dt
        self.ntypes = 1
        self.type = np.ones(n, dtype=int)
        self.groups: dict[str, list[int]] = {}   # group name -> atom ids


def packed_scene(n, dimension=3, boundary="p p p", radius=(0.2, 0.6), overlap=(0.05, 0.4),
                 seed=1, **settings) -> Pack:
    """An overlapping pack of n grains in a box fitted to it (overlapping_pack), periodic
    where ``boundary`` says so; ``settings`` go to Pack (ntypes, newton, dt, groups, ...)."""
    periodic = [b == "p" for b in boundary.split()]
    x, rad, lo, hi = overlapping_pack(n, dimension, radius=radius, overlap=overlap, seed=seed,
                                      periodic=periodic)
    return Pack(x, rad, lo, hi, dimension=dimension, boundary=boundary, **settings)


# --- real LAMMPS ---------------------------------------------------------------------------

def run_scene_in_lammps(scene: Grains, lines: list[str], workdir: Path):
    """LAMMPS running scene.head() then ``lines`` from ``workdir`` (holding scene.data)."""
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "scene.data").write_text(scene.data_file())
    return run_lammps("\n".join(scene.head() + list(lines)) + "\n", workdir)


def lammps_frames(scene: Grains, commands: list[str], nsteps, workdir: Path, every=1,
                  script=None, thermo: tuple[str, ...] = ()):
    """Run the scene in LAMMPS: ``commands``, a per-atom dump every ``every`` steps at full
    precision (rows sorted by ID), thermo every step at full precision with the ``thermo``
    keywords if any, then ``script`` (default ``run nsteps``). Returns the dump frames and
    the run."""
    lines = list(commands) + [
        f"dump d all custom {every} scene.dump " + " ".join(COLUMNS),
        "dump_modify d format float %.17g sort id",
    ]
    if thermo:
        lines += ["thermo_style custom step " + " ".join(thermo), "thermo 1",
                  "thermo_modify norm no format float %.17g"]
    lines += list(script) if script is not None else [f"run {nsteps}"]
    result = run_scene_in_lammps(scene, lines, workdir)
    if result.returncode != 0:
        raise AssertionError("LAMMPS failed:\n" + result.stdout[-3000:] + result.stderr)
    return read_dump(workdir / "scene.dump"), result


# where a message was raised: LAMMPS names its source file and line, pylmp the deck and line
_LOCATION = re.compile(r" \((src/[^()]*|[^()]*:\d+)\)$")


def strip_location(line: str) -> str:
    """An ERROR or WARNING line without the place it names (LAMMPS's source, pylmp's deck)."""
    return _LOCATION.sub("", line)


def first_error_line(text: str) -> str | None:
    """The message of the first ERROR line in ``text``, without LAMMPS's source location."""
    for line in text.splitlines():
        if line.startswith("ERROR"):
            return line.split(": ", 1)[1].rsplit(" (", 1)[0]
    return None


def error_message(text: str) -> str:
    """The message of the first ERROR a run printed (all its lines), without LAMMPS's
    source location."""
    lines = text.splitlines()
    for k, line in enumerate(lines):
        if line.startswith("ERROR"):
            message = [line.split(": ", 1)[1]]
            for more in lines[k + 1:]:
                if re.match(r"^(Last (input line|command)|For more information)", more):
                    break
                message.append(more)
            return re.sub(r"\s*\((src/|\S+\.cpp:)[^)]*\)$", "", "\n".join(message))
    raise AssertionError("no ERROR in:\n" + text[-2000:])


# --- pylmp in-process on a scene -----------------------------------------------------------

class _NoNeighbor:
    """No pair style: nothing to build, and atoms never leave the box in these scenes."""

    list = None
    ncalls = 0

    def init(self): ...
    def setup_bins(self): ...
    def build(self): ...

    def decide(self) -> bool:
        return False


class _Recorder:
    """The output schedule: the per-atom state (rows by atom ID) after setup and every
    ``every`` steps, with the fixes' global scalars and vectors if ``fix_values``."""

    def __init__(self, lmp, every=1, fix_values=False):
        self.lmp = lmp
        self.every = every
        self.fix_values = fix_values
        self.frames: dict[int, dict[str, np.ndarray]] = {}
        self.next = 0
        self.timer = Timer()

    def init(self): ...
    def setup_banner(self, run): ...

    def setup(self, run, **_):
        """Like a dump at run setup: the step is written unless the last run wrote it."""
        step = self.lmp.system.ntimestep
        if step not in self.frames:
            self.write(step)
        self.next = (step // self.every + 1) * self.every

    def write(self, step):
        system = self.lmp.system
        a = system.atoms
        order = np.argsort(a.id)
        frame = {name: getattr(a, name)[order].copy() for name in STATE}
        for f in system.fixes if self.fix_values else ():
            if f.scalar_flag:
                frame[f"f_{f.id}"] = f.compute_scalar()
            for k in range(f.size_vector if f.vector_flag else 0):
                frame[f"f_{f.id}[{k + 1}]"] = f.compute_vector(k)
        self.frames[step] = frame
        self.next = (step // self.every + 1) * self.every

    def finish(self, run): ...


class EqualVariables:
    """Equal-style variables as Python functions of the System (the formulas the LAMMPS deck
    defines with ``variable NAME equal ...``)."""

    def __init__(self, lmp, functions: dict, other_styles=()):
        self.lmp = lmp
        self.functions = functions
        self.other_styles = set(other_styles)   # names of variables of other styles

    def exists(self, name) -> bool:
        return name in self.functions or name in self.other_styles

    def is_equal_style(self, name) -> bool:
        return name in self.functions

    def evaluate(self, name) -> float:
        return float(self.functions[name](self.lmp.system))


class InProcess:
    """An interpreter stand-in: a System built from a scene with the given masses and radii
    (LAMMPS's, read from its first dump frame, for bit parity), the real Neighbor (or none:
    ``neighbor=False``), a recording output schedule, equal-style variables as functions."""

    def __init__(self, scene: Grains, mass: np.ndarray, radius: np.ndarray, every=1,
                 neighbor=True, fix_values=False, variables=None):
        load_all()
        self.out = Output(screen=io.StringIO())
        system = System()
        if scene.units is not None:
            system.set_units(scene.units)
        system.dimension = scene.dimension
        system.atom_style = "sphere"
        if scene.newton is not None:
            system.newton_pair = scene.newton
        if scene.comm_vel:
            system.comm_vel = True
        system.box.boundary = [[k[0], k[-1]] for k in scene.boundary.split()]
        system.box.set_bounds(scene.lo, scene.hi)
        if scene.dt is not None:
            system.dt = scene.dt
        atoms = system.atoms
        atoms.ntypes = scene.ntypes
        rows = atoms.add(scene.n)
        atoms.id[rows] = np.arange(1, scene.n + 1)
        atoms.type[rows] = scene.type
        atoms.mask[rows] = 1
        atoms.x[rows] = scene.x
        atoms.v[rows] = scene.v
        atoms.omega[rows] = scene.omega
        atoms.radius[rows] = radius
        atoms.rmass[rows] = mass
        for name, ids in scene.all_groups().items():
            bit = system.groups.create(name)
            atoms.mask[np.asarray(ids, dtype=np.int64) - 1] |= bit
        self.system = system
        self.neighbor = Neighbor(self) if neighbor else _NoNeighbor()
        self.schedule = _Recorder(self, every, fix_values)
        self.variables = EqualVariables(self, variables or {})

    def check_interrupt(self): ...

    def command(self, line: str) -> None:
        words = line.split()
        lookup_command(words[0])(self, words[1:])

    def run(self, nsteps: int) -> dict[int, dict[str, np.ndarray]]:
        run(self, nsteps)
        return self.schedule.frames


def in_process(scene: Grains, frame0, every=1, **options) -> InProcess:
    """pylmp in-process with the radii and masses LAMMPS derived from the data file (its
    first dump frame)."""
    cols = frame0.columns
    data = frame0.data[np.argsort(frame0.data[:, cols.index("id")])]
    return InProcess(scene, data[:, cols.index("mass")], data[:, cols.index("radius")], every,
                     **options)


def state_of(frame) -> dict[str, np.ndarray]:
    """A LAMMPS dump frame as pylmp's state arrays, rows by atom ID."""
    cols = frame.columns
    data = frame.data[np.argsort(frame.data[:, cols.index("id")])]

    def block(names):
        return data[:, [cols.index(c) for c in names]]

    return {"x": block(("x", "y", "z")), "v": block(("vx", "vy", "vz")),
            "omega": block(("omegax", "omegay", "omegaz")), "f": block(("fx", "fy", "fz")),
            "torque": block(("tqx", "tqy", "tqz"))}


def _stacks(ref_frames, ours: dict, steps=None):
    """Per quantity: the steps, LAMMPS's values stacked over them, ours, and the scale (the
    column's largest |LAMMPS value| over those steps; 1 where the column is all zero)."""
    ref = {f.step: state_of(f) for f in ref_frames}
    steps = sorted(ref) if steps is None else steps
    assert set(steps) <= set(ours), f"missing steps {sorted(set(steps) - set(ours))[:5]}"
    for name in STATE:
        stack_ref = np.stack([ref[s][name] for s in steps])
        stack_ours = np.stack([ours[s][name] for s in steps])
        scale = np.abs(stack_ref).max(axis=(0, 1))
        scale[scale == 0.0] = 1.0
        yield name, steps, stack_ref, stack_ours, scale


def scaled_errors(ref_frames, ours: dict, steps=None) -> dict[str, float]:
    """Per quantity, the max over the given steps, atoms and components of
    |ours - lammps| / (largest |lammps| of that column over those steps)."""
    return {name: float((np.abs(b - a) / scale).max())
            for name, _, a, b, scale in _stacks(ref_frames, ours, steps)}


def worst_scaled_error(ref_frames, ours: dict) -> tuple[float, int, str]:
    """Max over steps, atoms and components of |ours - lammps| / max |lammps component|
    (the column's largest magnitude over the whole run; 1 where the column is all zero),
    with the step and the value where it occurs."""
    worst = (0.0, -1, "")
    for name, steps, a, b, scale in _stacks(ref_frames, ours):
        err = np.abs(b - a) / scale
        if err.size and err.max() > worst[0]:
            k = np.unravel_index(int(np.argmax(err)), err.shape)
            worst = (float(err.max()), steps[k[0]], f"{name}[atom {k[1] + 1}][{k[2]}]")
    return worst


# --- pylmp's interpreter on a deck text ----------------------------------------------------

@dataclass
class DeckRun:
    """pylmp's interpreter after a deck: the System, what it printed, the message of the
    LammpsError the deck ended with (None if it ran through)."""

    lmp: Interpreter
    screen: str
    error: str | None
    workdir: Path | None

    @property
    def system(self) -> System:
        return self.lmp.system

    @property
    def atoms(self):
        return self.lmp.system.atoms


def run_deck(deck: str | list[str], workdir: Path | None = None,
             files: dict[str, str] | None = None) -> DeckRun:
    """Run a deck text (or a list of commands) through pylmp's interpreter in this process,
    from ``workdir`` holding ``files`` (name -> text); without a workdir, from here."""
    if workdir is not None:
        workdir = Path(workdir)
        workdir.mkdir(parents=True, exist_ok=True)
        for name, text in (files or {}).items():
            (workdir / name).write_text(text)
    screen = io.StringIO()
    here = os.getcwd()
    error = None
    try:
        if workdir is not None:
            os.chdir(workdir)
        lmp = Interpreter(output=Output(screen=screen))
        try:
            if isinstance(deck, str):
                lmp.commands_string(deck)
            else:
                lmp.commands_list(list(deck))
        except LammpsError as err:
            error = err.message
    finally:
        os.chdir(here)
    return DeckRun(lmp, screen.getvalue(), error, workdir)
