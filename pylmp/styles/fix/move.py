"""fix move: prescribed motion of a group (src/fix_move.cpp, doc/src/fix_move.rst).

Styles ``linear Vx Vy Vz``, ``wiggle Ax Ay Az period``, ``rotate Px Py Pz Rx Ry Rz period``,
``transrot Vx Vy Vz Px Py Pz Rx Ry Rz period`` and ``variable v_dx v_dy v_dz v_vx v_vy v_vz``;
keywords ``units box|lattice`` (default lattice: velocities, amplitudes and the rotation point
scale by the lattice spacings) and ``update dipole`` (needs a dipole moment, which atom_style
sphere lacks). Motion is measured from the unwrapped positions and the step at the fix's
creation (``time_origin``); a NULL component (and a variable component with neither variable)
is integrated as fix nve does. Rotation sets the spin of finite-size spheres to the rotation's.
The per-atom array is the original unwrapped position. Atom-style variables are not modelled
by pylmp's variable command, so every variable here is equal-style.
"""

from __future__ import annotations

import math
import struct

import numpy as np

from ...arguments import Words, options
from ...engine import motion
from ...errors import LammpsError
from ...formatting import fmt
from ...hooks import FINAL_INTEGRATE, INITIAL_INTEGRATE
from ...numeric import numeric
from ...registry import style
from ..base import Fix
from .nve import FTM2V

MY_2PI = 6.28318530717958647692
STYLE_WORDS = {"linear": 3, "wiggle": 4, "rotate": 7, "transrot": 10, "variable": 6}
# LAMMPS checks transrot's word count against rotate's (11 words), so a short transrot line
# fails on its first missing number instead
CHECKED_WORDS = {"linear": 3, "wiggle": 4, "rotate": 7, "transrot": 7, "variable": 6}


def _word(args: list[str], i: int) -> str | None:
    return args[i] if i < len(args) else None


@style("fix", "move")
class FixMove(Fix):
    hooks = (INITIAL_INTEGRATE, FINAL_INTEGRATE)
    time_integrate = True
    peratom_flag = True
    size_peratom_cols = 3
    peratom_freq = 1

    def settings(self, args):
        system = self.system
        if not args:
            raise LammpsError("Illegal fix move command: missing argument(s)")
        mstyle = args[0]
        if mstyle not in STYLE_WORDS:
            raise LammpsError(f"Unknown fix move mode {mstyle}")
        self.mstyle = mstyle
        if len(args) < 1 + CHECKED_WORDS[mstyle]:
            raise LammpsError(f"Illegal fix move {mstyle} command: missing argument(s)")
        # components: None for NULL (linear, wiggle), the value otherwise
        self.components: list[float | None] = [None, None, None]
        self.point = np.zeros(3)
        axis = np.zeros(3)
        self.period = 0.0
        self.variables: list[str | None] = [None] * 6   # dx dy dz vx vy vz
        if mstyle in ("linear", "wiggle"):
            self.components = [None if w == "NULL" else numeric(w) for w in args[1:4]]
            if mstyle == "wiggle":
                self.period = self._period(args[4], "wiggle")
        elif mstyle == "rotate":
            self.point[:] = [numeric(w) for w in args[1:4]]
            axis[:] = [numeric(w) for w in args[4:7]]
            self.period = self._period(args[7], "rotate")
        elif mstyle == "transrot":
            self.components = [numeric(_word(args, k)) for k in (1, 2, 3)]
            self.point[:] = [numeric(_word(args, k)) for k in (4, 5, 6)]
            axis[:] = [numeric(_word(args, k)) for k in (7, 8, 9)]
            self.period = self._period(_word(args, 10), "rotate")
        else:
            for k, w in enumerate(args[1:7]):
                if w == "NULL":
                    continue
                if not w.startswith("v_"):
                    raise LammpsError("Argument must be either NULL or variable reference")
                self.variables[k] = w[2:]
        self.scaleflag = True
        options(Words(args, "fix move", pos=1 + STYLE_WORDS[mstyle]),
                {"units": self._read_units, "update": self._read_update},
                "Unknown fix move keyword {word}")
        scaleflag = self.scaleflag
        if system.dimension == 2:
            vz = self.components[2]
            if mstyle in ("linear", "transrot") and vz is not None and vz != 0.0:
                raise LammpsError("Fix move cannot set linear z motion for 2d problem")
            if mstyle == "wiggle" and vz is not None and vz != 0.0:
                raise LammpsError("Fix move cannot set wiggle z motion for 2d problem")
            if mstyle in ("rotate", "transrot") and (axis[0] != 0.0 or axis[1] != 0.0):
                raise LammpsError("Fix move cannot rotate around non z-axis for 2d problem")
            if mstyle == "variable" and (self.variables[2] or self.variables[5]):
                raise LammpsError("Fix move cannot define z or vz variable for 2d problem")
        if scaleflag and mstyle != "variable":
            lattice = system.lattice
            scale = ([lattice.xlattice, lattice.ylattice, lattice.zlattice]
                     if lattice is not None else [1.0, 1.0, 1.0])
            if mstyle in ("linear", "wiggle", "transrot"):
                self.components = [None if c is None else c * s
                                   for c, s in zip(self.components, scale)]
            if mstyle in ("rotate", "transrot"):
                self.point *= np.array(scale)
        self.omega_rotate = MY_2PI / self.period if self.period else 0.0
        self.runit = np.zeros(3)
        if mstyle in ("rotate", "transrot"):
            length = math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2])
            if length == 0.0:
                raise LammpsError("Zero length rotation vector with fix move")
            self.runit[:] = axis / length
        self.modes = self._modes()
        # xoriginal follows the atoms through sorts and deletions; known marks the atoms whose
        # origin is set (atoms created later are zero-filled, so unknown until seen)
        atoms = system.atoms
        if system.box.triclinic:
            raise LammpsError("Fix move in a triclinic box exists in LAMMPS but is not "
                              "modelled by pylmp")
        self.xorig_name = atoms.extra_name(f"fix move {self.id} xoriginal")
        self.known_name = atoms.extra_name(f"fix move {self.id} known")
        xorig = atoms.add_extra(self.xorig_name, np.float64, 3)
        known = atoms.add_extra(self.known_name, np.bool_)
        motion.unmap(atoms.x, atoms.image, system.box.prd, xorig, atoms.mask, self.groupbit)
        known[:] = True
        self.time_origin = system.ntimestep
        self.dt = self.dtv = self.dtf = 0.0

    def _read_units(self, words: Words) -> None:
        units = words.choice(("box", "lattice"), "Unknown fix move units setting {word}",
                             "fix move units")
        self.scaleflag = units == "lattice"

    def _read_update(self, words: Words) -> None:
        # LAMMPS's own spelling
        words.choice(("dipole",), "Unkown fix move update argument {word}", "fix move update")
        if self.mstyle not in ("rotate", "transrot"):
            raise LammpsError("Fix move keyword update dipole requires style rotate or transrot")
        # atom_style sphere, the only style pylmp models, has no dipole moment
        raise LammpsError("Fix move keyword update dipole requires atom attribute mu")

    @staticmethod
    def _period(word: str | None, name: str) -> float:
        period = numeric(word)
        if period <= 0.0:
            raise LammpsError(f"Illegal fix move {name} period {fmt(period)}")
        return period

    def _modes(self) -> np.ndarray:
        """Each component's integration in initial_integrate (pylmp.engine.motion modes)."""
        modes = np.full(3, motion.NVE, dtype=np.int64)
        for k in range(3):
            if self.mstyle in ("linear", "wiggle"):
                if self.components[k] is not None:
                    modes[k] = motion.SET
            elif self.mstyle == "variable":
                dvar, vvar = self.variables[k], self.variables[k + 3]
                if dvar and vvar:
                    modes[k] = motion.SET
                elif dvar:
                    modes[k] = motion.SET_X
                elif vvar:
                    modes[k] = motion.SET_V
            else:
                modes[k] = motion.SET
        return modes

    def init(self) -> None:
        system = self.system
        self.dt = self.dtv = system.dt
        self.dtf = 0.5 * system.dt * FTM2V
        variables = self.lmp.variables
        for name in self.variables:
            if name is None:
                continue
            if not variables.exists(name):
                raise LammpsError(f"Variable name {name} for fix move does not exist")
            if not variables.is_equal_style(name):
                raise LammpsError(f"Variable name {name} for fix move is invalid style")

    def reset_dt(self) -> None:
        if not self.system.first_run:
            raise LammpsError("Resetting timestep size is not allowed with fix move")

    def setup(self) -> None:
        # atoms made between runs (create_atoms, read_data add) were in group all alone when
        # LAMMPS gave them their origin: groups assigned since then do not count
        self._originate_new_atoms(between_runs=True)

    def initial_integrate(self) -> None:
        system = self.system
        a = system.atoms
        box = system.box
        xorig = a.extra[self.xorig_name][: a.n]
        periodic = box.periodic
        delta = (system.ntimestep - self.time_origin) * self.dt
        if self.mstyle in ("rotate", "transrot"):
            arg = self.omega_rotate * delta
            shift = np.zeros(3)
            vtrans = np.zeros(3)
            if self.mstyle == "transrot":
                vtrans[:] = self.components
                shift[:] = [c * delta for c in self.components]
            motion.move_rotate(a.x, a.v, a.omega, a.radius, a.mask, self.groupbit, xorig,
                               self.point, self.runit, self.omega_rotate, math.cos(arg),
                               math.sin(arg), shift, vtrans, box.prd, periodic)
            return
        disp = np.zeros(3)
        vel = np.zeros(3)
        if self.mstyle == "linear":
            for k, c in enumerate(self.components):
                if c is not None:
                    vel[k] = c
                    disp[k] = c * delta
        elif self.mstyle == "wiggle":
            arg = self.omega_rotate * delta
            sine, cosine = math.sin(arg), math.cos(arg)
            for k, c in enumerate(self.components):
                if c is not None:
                    vel[k] = c * self.omega_rotate * cosine
                    disp[k] = c * sine
        else:
            values = [None if name is None else self.lmp.variables.evaluate(name)
                      for name in self.variables]
            for k in range(3):
                if values[k] is not None:
                    disp[k] = values[k]
                if values[k + 3] is not None:
                    vel[k] = values[k + 3]
        motion.move_components(a.x, a.v, a.f, a.rmass, a.mask, self.groupbit, xorig,
                               self.modes, disp, vel, self.dtv, self.dtf, box.prd, periodic)

    def final_integrate(self) -> None:
        # atoms inserted this step (fix pour's pre_exchange) still stand where they were made
        self._originate_new_atoms()
        if self.mstyle in ("rotate", "transrot"):
            return
        a = self.system.atoms
        free = np.where(self.modes == motion.NVE, self.dtf, 0.0)
        if free.any():
            motion.move_final(a.v, a.f, a.rmass, a.mask, self.groupbit, free)

    def _originate_new_atoms(self, between_runs: bool = False) -> None:
        """FixMove::set_arrays for atoms created since the last look (each step, so fix pour's
        grains are seen on the step they are made): the origin is the position now, backed up
        to the time origin along the prescribed motion; atoms outside the group get 0."""
        system = self.system
        a = system.atoms
        known = a.extra[self.known_name][: a.n]
        if known.all():
            return
        new = ~known
        in_group = new & ((a.mask & self.groupbit) != 0)
        if between_runs and self.groupbit != 1:
            in_group[:] = False
        xorig = a.extra[self.xorig_name][: a.n]
        xorig[new] = 0.0
        known[new] = True
        if not in_group.any() or system.ntimestep == self.time_origin:
            if in_group.any():
                xorig[in_group] = a.x[in_group] + a.image[in_group] * system.box.prd
            return
        if self.mstyle == "variable":
            raise LammpsError("Cannot add atoms with fix move style variable")
        x = a.x[in_group]
        unwrapped = x + a.image[in_group] * system.box.prd
        delta = (system.ntimestep - self.time_origin) * system.dt
        if self.mstyle in ("linear", "wiggle"):
            sine = math.sin(self.omega_rotate * delta)
            for k, c in enumerate(self.components):
                if c is not None:
                    unwrapped[:, k] -= c * delta if self.mstyle == "linear" else c * sine
        else:
            arg = -self.omega_rotate * delta
            d = x - self.point
            runit = self.runit
            ddotr = d[:, 0] * runit[0] + d[:, 1] * runit[1] + d[:, 2] * runit[2]
            c = ddotr[:, None] * runit
            av = d - c
            b = np.stack([runit[1] * av[:, 2] - runit[2] * av[:, 1],
                          runit[2] * av[:, 0] - runit[0] * av[:, 2],
                          runit[0] * av[:, 1] - runit[1] * av[:, 0]], axis=1)
            # LAMMPS backs transrot up by its rotation alone, not its translation
            unwrapped = self.point + c + (av * math.cos(arg) + b * math.sin(arg))
        xorig[in_group] = unwrapped

    # restart data as LAMMPS's FixMove writes it: the time origin (one double), and per atom
    # the original unwrapped position (restart_global/restart_peratom)
    def restart_global_state(self) -> bytes:
        return struct.pack("d", float(self.time_origin))

    def restart_global_restore(self, data: bytes) -> None:
        self.time_origin = int(struct.unpack_from("d", data)[0])

    def restart_peratom_values(self) -> np.ndarray:
        return self.compute_peratom()

    def restart_peratom_restore(self, values: np.ndarray) -> None:
        if values.shape[1] >= 3:
            self.compute_peratom()[:] = values[:, :3]

    def compute_peratom(self) -> np.ndarray:
        a = self.system.atoms
        return a.extra[self.xorig_name][: a.n]

    def unfix(self) -> None:
        self.system.atoms.extra.pop(self.xorig_name, None)
        self.system.atoms.extra.pop(self.known_name, None)
