"""Differential harness for the pair and neighbor tests: overlapping polydisperse packs written
as LAMMPS data files with numpy, run by real LAMMPS (per-atom dump at full precision) and by
pylmp in-process (a System built from the numbers LAMMPS derived from the data file, the real
pair/neighbor/fix commands, pylmp.verlet's Verlet loop, the real neighbor engine)."""

from __future__ import annotations

import io
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from pylmp.compare.diff import read_dump
from pylmp.compare.engines import run_lammps
from pylmp.errors import LammpsError
from pylmp.neighbor import Neighbor
from pylmp.output.log import Output
from pylmp.output.timer import Timer
from pylmp.registry import load_all, lookup_command
from pylmp.verlet import run
from pylmp.system import System

COLUMNS = ("id type radius mass x y z vx vy vz omegax omegay omegaz "
           "fx fy fz tqx tqy tqz").split()
STATE = ("x", "v", "omega", "f", "torque")
STYLE_ARGS = {
    "gran/hooke": "2000.0 NULL 50.0 NULL 0.5",
    "gran/hooke/history": "2000.0 NULL 50.0 NULL 0.5",
    "gran/hertz/history": "8000.0 NULL 200.0 NULL 0.5",
}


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


@dataclass
class Scene:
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
    def n(self) -> int:
        return len(self.x)

    def all_groups(self) -> dict:
        return {**({"frozen": self.frozen} if self.frozen else {}), **self.groups}

    def data_file(self) -> str:
        def r(value) -> str:
            return repr(float(value))

        lines = ["LAMMPS data file written by tests/pair", "", f"{self.n} atoms",
                 f"{self.ntypes} atom types", ""]
        for d, name in enumerate("xyz"):
            lines.append(f"{r(self.lo[d])} {r(self.hi[d])} {name}lo {name}hi")
        lines += ["", "Atoms # sphere", ""]
        for i in range(self.n):
            lines.append(f"{i + 1} {self.type[i]} {r(2 * self.radius[i])} "
                         f"{r(self.density[i])} " + " ".join(r(c) for c in self.x[i]))
        lines += ["", "Velocities", ""]
        for i in range(self.n):
            lines.append(f"{i + 1} " + " ".join(r(c) for c in self.v[i]) + " "
                         + " ".join(r(c) for c in self.omega[i]))
        return "\n".join(lines) + "\n"

    def head(self) -> list[str]:
        lines = [f"dimension {self.dimension}", "atom_style sphere",
                 f"boundary {self.boundary}", f"newton {'on' if self.newton else 'off'}",
                 "comm_modify vel yes", *self.prelude, "read_data scene.data",
                 f"timestep {self.dt!r}"]
        for name, ids in self.all_groups().items():
            lines.append(f"group {name} id " + " ".join(map(str, ids)))
        return lines


def pair_commands(style: str, dampflag: int = 1, extra: str = "", frozen: bool = False,
                  dimension: int = 3, integrate: bool = True) -> list[str]:
    lines = [f"pair_style {style} {STYLE_ARGS[style]} {dampflag} {extra}".rstrip(),
             "pair_coeff * *"]
    if integrate:
        lines.append("fix 1 all nve/sphere")
    if frozen:
        lines.append("fix 2 frozen freeze")
    if dimension == 2 and integrate:
        lines.append("fix 3 all enforce2d")
    return lines


def lammps_frames(scene: Scene, commands: list[str], nsteps, workdir: Path, every=1,
                  script=None):
    """Run the scene in LAMMPS: ``commands``, a per-atom dump every ``every`` steps, then
    ``script`` (default ``run nsteps``). Returns the dump frames and the run."""
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "scene.data").write_text(scene.data_file())
    deck = scene.head() + list(commands) + [
        f"dump d all custom {every} scene.dump " + " ".join(COLUMNS),
        "dump_modify d format float %.17g sort id",
    ] + (list(script) if script is not None else [f"run {nsteps}"])
    result = run_lammps("\n".join(deck) + "\n", workdir)
    if result.returncode != 0:
        raise AssertionError("LAMMPS failed:\n" + result.stdout[-3000:] + result.stderr)
    return read_dump(workdir / "scene.dump"), result


class _Recorder:
    """The output schedule: the per-atom state (sorted by ID) after setup and every step."""

    def __init__(self, lmp, every=1):
        self.lmp = lmp
        self.every = every
        self.frames: dict[int, dict[str, np.ndarray]] = {}
        self.next = 0
        self.timer = Timer()

    def init(self): ...
    def setup_banner(self, run): ...

    def setup(self, run):
        """Like a dump at run setup: the step is written unless the last run wrote it."""
        step = self.lmp.system.ntimestep
        if step not in self.frames:
            self.write(step)
        self.next = (step // self.every + 1) * self.every

    def write(self, step):
        a = self.lmp.system.atoms
        order = np.argsort(a.id)
        self.frames[step] = {name: getattr(a, name)[order].copy() for name in STATE}
        self.next = (step // self.every + 1) * self.every

    def finish(self, run): ...


class InProcess:
    """An interpreter stand-in: a System built from a scene with LAMMPS's radii and masses,
    the real Neighbor, a recording output schedule."""

    def __init__(self, scene: Scene, mass: np.ndarray, radius: np.ndarray, every=1):
        load_all()
        self.out = Output(screen=io.StringIO())
        system = System()
        system.dimension = scene.dimension
        system.atom_style = "sphere"
        system.newton_pair = scene.newton
        system.comm_vel = True
        system.box.boundary = [[k[0], k[-1]] for k in scene.boundary.split()]
        system.box.set_bounds(scene.lo, scene.hi)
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
        self.neighbor = Neighbor(self)
        self.output = _Recorder(self, every)

    def check_interrupt(self): ...

    def command(self, line: str) -> None:
        words = line.split()
        lookup_command(words[0])(self, words[1:])

    def run(self, nsteps: int) -> dict[int, dict[str, np.ndarray]]:
        run(self, nsteps)
        return self.output.frames


def in_process(scene: Scene, frame0, every=1) -> InProcess:
    """pylmp in-process with the radii and masses LAMMPS derived from the data file."""
    cols = frame0.columns
    order = np.argsort(frame0.data[:, cols.index("id")])
    data = frame0.data[order]
    return InProcess(scene, data[:, cols.index("mass")], data[:, cols.index("radius")], every)


def pylmp_frames(scene: Scene, frame0, commands: list[str], nsteps: int, every=1):
    lmp = in_process(scene, frame0, every)
    for line in commands:
        lmp.command(line)
    return lmp.run(nsteps)


def state_of(frame) -> dict[str, np.ndarray]:
    cols = frame.columns
    data = frame.data[np.argsort(frame.data[:, cols.index("id")])]

    def block(names):
        return data[:, [cols.index(c) for c in names]]

    return {"x": block(("x", "y", "z")), "v": block(("vx", "vy", "vz")),
            "omega": block(("omegax", "omegay", "omegaz")), "f": block(("fx", "fy", "fz")),
            "torque": block(("tqx", "tqy", "tqz"))}


def scaled_errors(ref_frames, ours: dict, steps=None) -> dict[str, float]:
    """Per quantity, the max over the given steps, atoms and components of
    |ours - lammps| / (largest |lammps| of that column over those steps)."""
    ref = {f.step: state_of(f) for f in ref_frames}
    steps = sorted(ref) if steps is None else steps
    assert set(steps) <= set(ours), f"missing steps {sorted(set(steps) - set(ours))[:5]}"
    errors = {}
    for name in STATE:
        stack_ref = np.stack([ref[s][name] for s in steps])
        stack_ours = np.stack([ours[s][name] for s in steps])
        scale = np.abs(stack_ref).max(axis=(0, 1))
        scale[scale == 0.0] = 1.0
        errors[name] = float((np.abs(stack_ours - stack_ref) / scale).max())
    return errors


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


def lammps_error(tmp_path: Path, scene: Scene, commands: list[str]) -> str:
    """The ERROR message LAMMPS prints for the scene's deck ending in ``commands``."""
    workdir = tmp_path / "lammps_error"
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "scene.data").write_text(scene.data_file())
    result = run_lammps("\n".join(scene.head() + list(commands)) + "\n", workdir)
    return error_message(result.stdout + result.stderr)


def pylmp_error(scene: Scene, commands: list[str]) -> str:
    lmp = InProcess(scene, np.ones(scene.n), scene.radius)
    try:
        for line in commands:
            if line.startswith("run "):
                lmp.run(int(line.split()[1]))
            else:
                lmp.command(line)
    except LammpsError as err:
        return err.message.rstrip("\n")
    raise AssertionError("pylmp accepted: " + "; ".join(commands))
