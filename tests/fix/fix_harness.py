"""Differential harness for the fix tests: the same scene run by real LAMMPS (a data file written
with numpy, per-atom dump every step at full precision) and by pylmp in-process (a System built
from the same numbers, the real fix commands, pylmp.run's Verlet loop with no pair style).

The in-process route isolates the fixes from the rest of the pipeline (data file reading, the
neighbor engine, pair styles, dumps); test_full_decks.py runs whole decks through
``python -m pylmp`` as well."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from pylmp.compare.diff import read_dump
from pylmp.compare.engines import run_lammps
from pylmp.errors import LammpsError
from pylmp.output.log import Output
from pylmp.output.timer import Timer
from pylmp.registry import load_all, lookup_command
from pylmp.run import run
from pylmp.system import System

COLUMNS = ("id type radius mass x y z vx vy vz omegax omegay omegaz "
           "fx fy fz tqx tqy tqz").split()
STATE = ("x", "v", "omega", "f", "torque")


class Scene:
    """Grains in a box: positions, velocities, spins, diameters, densities (numpy arrays)."""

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
        self.groups: dict[str, list[int]] = {}   # group name -> atom ids

    @property
    def n(self) -> int:
        return len(self.x)

    def data_file(self) -> str:
        def r(value) -> str:
            return repr(float(value))

        lines = ["LAMMPS data file written by tests/fix", "", f"{self.n} atoms", "1 atom types",
                 ""]
        for d, name in enumerate("xyz"):
            lines.append(f"{r(self.lo[d])} {r(self.hi[d])} {name}lo {name}hi")
        lines += ["", "Atoms # sphere", ""]
        for i in range(self.n):
            lines.append(f"{i + 1} 1 {r(self.diameter[i])} {r(self.density[i])} "
                         + " ".join(r(c) for c in self.x[i]))
        lines += ["", "Velocities", ""]
        for i in range(self.n):
            lines.append(f"{i + 1} " + " ".join(r(c) for c in self.v[i])
                         + " " + " ".join(r(c) for c in self.omega[i]))
        return "\n".join(lines) + "\n"

    def head(self) -> list[str]:
        lines = [f"units {self.units}", f"dimension {self.dimension}", "atom_style sphere",
                 f"boundary {self.boundary}", "read_data scene.data"]
        if self.dt is not None:
            lines.append(f"timestep {float(self.dt)!r}")
        for name, ids in self.groups.items():
            lines.append(f"group {name} id " + " ".join(map(str, ids)))
        return lines


def lammps_frames(scene: Scene, commands: list[str], nsteps: int, workdir: Path,
                  thermo: tuple[str, ...] = ()):
    """Run the scene in LAMMPS; the dump frames of every step (rows sorted by id) and the run
    (its thermo rows, every step at full precision, carry the ``thermo`` keywords)."""
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "scene.data").write_text(scene.data_file())
    deck = scene.head() + list(commands) + [
        "dump d all custom 1 scene.dump " + " ".join(COLUMNS),
        "dump_modify d format float %.17g sort id",
    ]
    if thermo:
        deck += ["thermo_style custom step " + " ".join(thermo), "thermo 1",
                 "thermo_modify norm no format float %.17g"]
    deck.append(f"run {nsteps}")
    result = run_lammps("\n".join(deck) + "\n", workdir)
    if result.returncode != 0:
        raise AssertionError("LAMMPS failed:\n" + result.stdout[-2000:] + result.stderr)
    return read_dump(workdir / "scene.dump"), result


class _Neighbor:
    """No pair style: nothing to build, and atoms never leave the box in these scenes."""

    list = None
    ncalls = 0

    def init(self): ...
    def setup_bins(self): ...
    def build(self): ...

    def decide(self) -> bool:
        return False


class _Recorder:
    """The output schedule: records the per-atom state after setup and after each step."""

    def __init__(self, lmp):
        self.lmp = lmp
        self.frames: dict[int, dict[str, np.ndarray]] = {}
        self.next = 0
        self.timer = Timer()

    def init(self): ...
    def setup_banner(self, run): ...

    def setup(self, run, **_):
        self.write(self.lmp.system.ntimestep)

    def write(self, step):
        system = self.lmp.system
        a = system.atoms
        frame = {name: getattr(a, name).copy() for name in STATE}
        for f in system.fixes:
            if f.scalar_flag:
                frame[f"f_{f.id}"] = f.compute_scalar()
            for k in range(f.size_vector if f.vector_flag else 0):
                frame[f"f_{f.id}[{k + 1}]"] = f.compute_vector(k)
        self.frames[step] = frame
        self.next = step + 1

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

    def is_atom_style(self, name) -> bool:
        return False

    def evaluate(self, name) -> float:
        return float(self.functions[name](self.lmp.system))


class InProcess:
    """An interpreter stand-in holding a System built from a scene and LAMMPS's masses."""

    def __init__(self, scene: Scene, mass: np.ndarray, radius: np.ndarray, variables=None):
        load_all()
        self.out = Output(screen=io.StringIO())
        system = System()
        system.set_units(scene.units)
        system.dimension = scene.dimension
        system.atom_style = "sphere"
        kinds = scene.boundary.split()
        system.box.boundary = [[k[0], k[-1]] for k in kinds]
        system.box.set_bounds(scene.lo, scene.hi)
        if scene.dt is not None:
            system.dt = scene.dt
        atoms = system.atoms
        atoms.ntypes = 1
        rows = atoms.add(scene.n)
        atoms.id[rows] = np.arange(1, scene.n + 1)
        atoms.type[rows] = 1
        atoms.mask[rows] = 1
        atoms.x[rows] = scene.x
        atoms.v[rows] = scene.v
        atoms.omega[rows] = scene.omega
        atoms.radius[rows] = radius
        atoms.rmass[rows] = mass
        for name, ids in scene.groups.items():
            bit = system.groups.create(name)
            atoms.mask[np.asarray(ids) - 1] |= bit
        self.system = system
        self.neighbor = _Neighbor()
        self.output = _Recorder(self)
        self.variables = EqualVariables(self, variables or {})

    def check_interrupt(self): ...

    def command(self, line: str) -> None:
        words = line.split()
        lookup_command(words[0])(self, words[1:])

    def run(self, nsteps: int) -> dict[int, dict[str, np.ndarray]]:
        run(self, nsteps)
        return self.output.frames


PYLMP_COMMANDS = ("fix", "unfix", "fix_modify", "region")


def pylmp_frames(scene: Scene, frames0, commands: list[str], nsteps: int, variables=None):
    """Run the scene in-process with the radii and masses LAMMPS derived from the data file;
    of ``commands`` only fix, unfix, fix_modify and region are executed (the rest, e.g.
    ``variable``, are for LAMMPS; ``variables`` gives their pylmp side)."""
    first = frames0[0]
    cols = first.columns
    lmp = InProcess(scene, first.data[:, cols.index("mass")], first.data[:, cols.index("radius")],
                    variables)
    for line in commands:
        if line.split()[0] in PYLMP_COMMANDS:
            lmp.command(line)
    return lmp.run(nsteps)


def state_of(frame) -> dict[str, np.ndarray]:
    """A LAMMPS dump frame as the pylmp state arrays."""
    cols = frame.columns

    def block(names):
        return frame.data[:, [cols.index(c) for c in names]]

    return {"x": block(("x", "y", "z")), "v": block(("vx", "vy", "vz")),
            "omega": block(("omegax", "omegay", "omegaz")), "f": block(("fx", "fy", "fz")),
            "torque": block(("tqx", "tqy", "tqz"))}


def worst_scaled_error(ref_frames, ours: dict) -> tuple[float, int, str]:
    """Max over steps, atoms and components of |ours - lammps| / max |lammps component|
    (the column's largest magnitude over the whole run; 1 where the column is all zero)."""
    ref = {f.step: state_of(f) for f in ref_frames}
    assert set(ref) <= set(ours), f"missing steps {sorted(set(ref) - set(ours))[:5]}"
    worst = (0.0, -1, "")
    for name in STATE:
        stack_ref = np.stack([ref[s][name] for s in sorted(ref)])
        stack_ours = np.stack([ours[s][name] for s in sorted(ref)])
        scale = np.abs(stack_ref).max(axis=(0, 1))
        scale[scale == 0.0] = 1.0
        err = np.abs(stack_ours - stack_ref) / scale
        if err.size and err.max() > worst[0]:
            k = np.unravel_index(int(np.argmax(err)), err.shape)
            worst = (float(err.max()), sorted(ref)[k[0]], f"{name}[atom {k[1] + 1}][{k[2]}]")
    return worst


def lammps_error(tmp_path: Path, scene: Scene, commands: list[str]) -> str:
    """The ERROR line LAMMPS prints for a deck ending in ``commands`` (then ``run 0``)."""
    workdir = tmp_path / "lammps_error"
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "scene.data").write_text(scene.data_file())
    deck = scene.head() + list(commands) + ["run 0"]
    result = run_lammps("\n".join(deck) + "\n", workdir)
    for line in (result.stdout + result.stderr).splitlines():
        if line.startswith("ERROR"):
            return line.split(": ", 1)[1].rsplit(" (", 1)[0]
    raise AssertionError("LAMMPS accepted the deck:\n" + "\n".join(deck))


def pylmp_error(scene: Scene, commands: list[str], variables=None, other_styles=(),
                atom_style="sphere", box_defined=True) -> str:
    """The message pylmp raises for the same commands (including the run's init)."""
    lmp = InProcess(scene, np.ones(scene.n), scene.diameter / 2)
    lmp.variables = EqualVariables(lmp, variables or {}, other_styles)
    lmp.system.atom_style = atom_style
    lmp.system.box.defined = box_defined
    try:
        for line in commands:
            if line.split()[0] in PYLMP_COMMANDS:
                lmp.command(line)
        lmp.run(0)
    except LammpsError as err:
        return err.message
    raise AssertionError("pylmp accepted: " + "; ".join(commands))
