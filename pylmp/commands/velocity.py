"""velocity group style args keyword value ...: create, set, scale, ramp or zero velocities,
with LAMMPS's random streams (loop all/local/geom) and sums in its order, so the same seed
gives the same velocities."""

from __future__ import annotations

import math

import numpy as np

from ..arguments import Words, missing, options
from ..engine import random_streams, sums, velocity_kernels
from ..engine.random_park import RanPark
from ..errors import LammpsError
from ..group_motion import remove_rotation
from ..lattice import current_lattice
from ..numeric import inumeric, numeric
from ..registry import command, lookup_style
from ..styles.fix.rigid import rigid_group_overlap

WARMUP = 100
MAXSMALLINT = 0x7FFFFFFF


class Options:
    def __init__(self):
        self.dist = "uniform"
        self.sum = False
        self.mom = True
        self.rot = False
        self.temp = None
        self.bias = False
        self.loop = "all"
        self.scale = True
        self.rigid = None   # rigid keyword: the rigid fix whose bodies zero linear/angular zero


@command("velocity")
def velocity(lmp, args: list[str]) -> None:
    system = lmp.system
    if len(args) < 2:
        raise missing("velocity")
    system.require_box("Velocity")
    if system.atoms.n == 0:
        raise LammpsError("Velocity command with no atoms existing")
    group = args[0]
    if system.groups.find(group) < 0:
        raise LammpsError(f"Could not find velocity group ID {group}")
    if rigid_group_overlap(system, system.groups.bit(group)):
        lmp.out.warning("Changing velocities of atoms in rigid bodies. This has no effect "
                        "unless rigid bodies are rebuild")
    style = args[1]
    nstyle = {"create": 2, "set": 3, "scale": 1, "ramp": 6, "zero": 1}
    if style not in nstyle:
        raise LammpsError(f"Unknown velocity keyword: {style}")
    nargs = nstyle[style]
    opts = _options(lmp, args[2 + nargs:] if len(args) >= 2 + nargs else None)
    values = args[2: 2 + nargs]
    task = Velocity(lmp, group, opts)
    if style == "create":
        task.create(numeric(values[0]), _seed(values[1]))
    elif style == "set":
        task.set(values)
    elif style == "scale":
        task.scale(numeric(values[0]))
    elif style == "ramp":
        task.ramp(values)
    else:
        task.zero(values[0])


def _state(seed: int) -> np.ndarray:
    """A fresh RanPark(seed)'s state for pylmp.engine.random_streams."""
    RanPark(seed)   # LAMMPS's seed check and error
    return np.array([float(seed), 0.0, 0.0])


def _seed(word: str) -> int:
    seed = inumeric(word)
    if seed <= 0:
        raise LammpsError(f"Illegal velocity create seed argument: {seed}")
    return seed


def _options(lmp, words: list[str] | None) -> Options:
    if words is None:
        raise missing("velocity")
    opts = Options()

    def read_dist(words: Words) -> None:
        opts.dist = words.choice(("uniform", "gaussian"), "Unknown velocity dist argument: {word}",
                                 "velocity dist")

    def read_flag(key: str):
        def read(words: Words) -> None:
            setattr(opts, key, words.logical(f"velocity {key}"))
        return read

    def read_temp(words: Words) -> None:
        value = words.word("velocity temp")
        compute = lmp.system.computes.get(value)
        if compute is None:
            raise LammpsError(f"Could not find velocity temperature compute ID: {value}")
        if not compute.tempflag:
            raise LammpsError(f"Velocity temperature compute {value} does not compute temperature")
        opts.temp = compute

    def read_loop(words: Words) -> None:
        opts.loop = words.choice(("all", "local", "geom"), "Unknown velocity loop argument: {word}",
                                 "velocity loop")

    def read_rigid(words: Words) -> None:
        value = words.word("velocity rigid")
        fix = lmp.system.find_fix(value)
        if fix is None:
            raise LammpsError(f"Fix ID {value} for velocity does not exist")
        opts.rigid = fix

    def read_units(words: Words) -> None:
        units = words.choice(("box", "lattice"), "Unknown velocity units argument: {word}",
                             "velocity units")
        opts.scale = units == "lattice"

    options(Words(words, "velocity"),
            {"dist": read_dist, **{key: read_flag(key) for key in ("sum", "mom", "rot", "bias")},
             "temp": read_temp, "loop": read_loop, "rigid": read_rigid, "units": read_units},
            "Unknown velocity keyword: {word}")
    if opts.bias and opts.temp is None:
        raise LammpsError("Cannot use velocity bias command without temp keyword")
    if opts.bias:
        raise LammpsError("Velocity keyword bias exists in LAMMPS but is not modelled by pylmp "
                          "(no temperature computes with a velocity bias)")
    return opts


class Velocity:
    def __init__(self, lmp, group: str, opts: Options):
        self.lmp = lmp
        self.system = lmp.system
        self.group = group
        self.groupbit = self.system.groups.bit(group)
        self.opts = opts

    def _members(self) -> np.ndarray:
        return (self.system.atoms.mask & self.groupbit) != 0

    # -- create -------------------------------------------------------------------------------
    def create(self, t_desired: float, seed: int) -> None:
        system = self.system
        atoms = system.atoms
        opts = self.opts
        vhold = atoms.v.copy() if opts.sum else None
        temperature = self._temperature_compute()
        self._assign_draws(seed)
        if opts.mom:
            self.zero_momentum()
        if opts.rot:
            self.zero_rotation()
        self.rescale(temperature.compute_scalar(), t_desired)
        if vhold is not None:
            velocity_kernels.add_held(atoms.v, vhold, atoms.mask, self.groupbit)

    def _assign_draws(self, seed: int) -> None:
        """Each group atom's velocity from its three random numbers (compiled:
        pylmp.engine.random_streams draws them, in group-atom storage order)."""
        atoms = self.system.atoms
        gaussian = self.opts.dist == "gaussian"
        dimension = self.system.dimension
        if self.opts.loop == "all":
            natoms = atoms.n
            if natoms > MAXSMALLINT:
                raise LammpsError("Too big a problem to use velocity create loop all")
            if atoms.max_id() != natoms:
                raise LammpsError("Atom IDs must be consecutive for velocity create loop all")
            # one stream over atom IDs 1..N; each atom takes the triple drawn at its ID
            draws = random_streams.stream_triples(_state(seed), natoms, gaussian, 0)
            velocity_kernels.assign_draws_by_id(atoms.v, atoms.rmass, atoms.mask,
                                                self.groupbit, draws, atoms.id, dimension)
            return
        if self.opts.loop == "local":
            # seed + the rank, which is 0
            count = sums.count_group(atoms.mask, self.groupbit)
            draws = random_streams.stream_triples(_state(seed), count, gaussian, WARMUP)
        else:
            # a generator per atom, seeded by its coordinates
            rows = np.flatnonzero(self._members())
            bits = np.ascontiguousarray(atoms.x[rows]).view(np.uint64)
            draws = random_streams.geom_triples(seed, bits, gaussian)
        velocity_kernels.assign_draws(atoms.v, atoms.rmass, atoms.mask, self.groupbit, draws,
                                      dimension)

    def _temperature_compute(self):
        """The temperature compute velocity scales by: the temp keyword's, else a new
        compute temp on the velocity group (Velocity::create)."""
        temperature = self.opts.temp
        if temperature is None:
            cls = lookup_style("compute", "temp")
            temperature = cls(self.lmp, "velocity_temp", self.group, [])
        elif temperature.group != self.group:
            self.lmp.out.warning("Mismatch between velocity and compute groups")
        temperature.init()
        temperature.setup()
        return temperature

    # -- set, scale, ramp, zero -----------------------------------------------------------
    def set(self, words: list[str]) -> None:
        system = self.system
        lattice = current_lattice(system)
        spacing = lattice.spacings if self.opts.scale else (1.0, 1.0, 1.0)
        values: list[float | None] = []
        variable_dims = []
        for d, word in enumerate(words):
            if word == "NULL":
                values.append(None)
            elif word.startswith("v_"):
                values.append(self._variable(word[2:]))
                variable_dims.append(d)
            else:
                values.append(numeric(word) * spacing[d])
        if system.dimension == 2:
            if 2 in variable_dims:
                raise LammpsError("Cannot set variable z velocity for 2d simulation")
            if values[2] is not None and values[2] != 0.0:
                raise LammpsError("Cannot set non-zero z velocity for 2d simulation")
        rows = np.flatnonzero(self._members())
        v = system.atoms.v
        for d, value in enumerate(values):
            if value is None:
                continue
            if isinstance(value, np.ndarray):   # an atom-style variable: its value per atom
                value = value[rows]
            if self.opts.sum:
                v[rows, d] += value
            else:
                v[rows, d] = value

    def _variable(self, name: str):
        """An equal-style variable's value, or an atom-style variable's values for every
        atom (evaluated over the velocity group, as Velocity::set)."""
        variables = getattr(self.lmp, "variables", None)
        if variables is None or not variables.exists(name):
            raise LammpsError("Variable name for velocity set does not exist")
        if getattr(variables, "is_atom_style", lambda _: False)(name):
            return variables.compute_atom(name, self.groupbit)
        if not variables.is_equal_style(name):
            raise LammpsError("Variable for velocity set is invalid style")
        return variables.evaluate(name)

    def scale(self, t_desired: float) -> None:
        temperature = self._temperature_compute()
        self.rescale(temperature.compute_scalar(), t_desired)

    def ramp(self, words: list[str]) -> None:
        system = self.system
        if words[0] not in ("vx", "vy", "vz"):
            raise LammpsError("Illegal velocity command")
        v_dim = "xyz".index(words[0][1])
        if v_dim == 2 and system.dimension == 2:
            raise LammpsError("Velocity ramp in z for a 2d problem")
        if words[3] not in ("x", "y", "z"):
            raise LammpsError("Illegal velocity command")
        c_dim = "xyz".index(words[3])
        spacing = current_lattice(system).spacings if self.opts.scale else (1.0, 1.0, 1.0)
        v_lo = spacing[v_dim] * numeric(words[1])
        v_hi = spacing[v_dim] * numeric(words[2])
        c_lo = spacing[c_dim] * numeric(words[4])
        c_hi = spacing[c_dim] * numeric(words[5])
        rows = np.flatnonzero(self._members())
        atoms = system.atoms
        fraction = (atoms.x[rows, c_dim] - c_lo) / (c_hi - c_lo)
        fraction = np.minimum(np.maximum(fraction, 0.0), 1.0)
        vramp = v_lo + fraction * (v_hi - v_lo)
        if self.opts.sum:
            atoms.v[rows, v_dim] += vramp
        else:
            atoms.v[rows, v_dim] = vramp

    def zero(self, which: str) -> None:
        if which not in ("linear", "angular"):
            raise LammpsError("Illegal velocity command")
        fix = self.opts.rigid
        if fix is None:
            if which == "linear":
                self.zero_momentum()
            else:
                self.zero_rotation()
            return
        # rigid keyword: the fix zeroes its bodies' vcm or angular momentum, then sets the
        # atoms' velocities from them (Velocity::zero)
        if not fix.style_name.startswith("rigid"):
            raise LammpsError("Velocity rigid used with non-rigid fix-ID")
        method = getattr(fix, "zero_momentum" if which == "linear" else "zero_rotation", None)
        if method is None:
            raise LammpsError(f"Velocity rigid with fix {fix.style_name} exists in LAMMPS but "
                              "is not modelled by pylmp")
        if fix.style_name.startswith("rigid/small"):
            fix.setup_pre_neighbor()
        method()

    def rescale(self, t_old: float, t_new: float) -> None:
        if t_old == 0.0:
            raise LammpsError("Attempting to rescale a 0.0 temperature")
        atoms = self.system.atoms
        velocity_kernels.scale_group(atoms.v, atoms.mask, self.groupbit,
                                     math.sqrt(t_new / t_old))

    # -- momentum -----------------------------------------------------------------------------
    def _group_mass(self) -> float:
        atoms = self.system.atoms
        if sums.count_group(atoms.mask, self.groupbit) == 0:
            raise LammpsError("Cannot zero momentum of no atoms")
        return sums.group_mass(atoms.rmass, atoms.mask, self.groupbit)

    def zero_momentum(self) -> None:
        """Velocity::zero_momentum: the group's centre-of-mass velocity (Group::vcm) off."""
        atoms = self.system.atoms
        masstotal = self._group_mass()
        p = velocity_kernels.group_momentum(atoms.v, atoms.rmass, atoms.mask, self.groupbit)
        vcm = p / masstotal if masstotal > 0.0 else p
        velocity_kernels.subtract_group(atoms.v, atoms.mask, self.groupbit, vcm)

    def zero_rotation(self) -> None:
        """Velocity::zero_rotation: the group's rigid rotation about its centre of mass
        (Group::xcm, angmom, inertia, omega) off."""
        remove_rotation(self.system, self.groupbit, self._group_mass())
