"""fix gravity: a uniform acceleration on a group (src/fix_gravity.cpp).

magnitude chute angle | spherical phi theta | vector x y z, each value a number or an
equal-style variable (v_name) evaluated every step; optional ``disable``. The direction is
computed as LAMMPS's set_acceleration does (degrees to radians by MY_PI/180, the 2d forms in
the xy plane), so forces agree bit for bit. The scalar is the group's potential energy in the
field, added to thermo pe by ``fix_modify energy yes``.
"""

from __future__ import annotations

import math

import numpy as np

from ... import virial_steps
from ...engine.body_forces import add_gravity
from ...errors import LammpsError
from ...hooks import POST_FORCE
from ...numeric import numeric
from ...registry import style
from .potential import PotentialFix
from .wall_gran import FixWallGran

MY_PI = 3.14159265358979323846
_ARGS = {"chute": ("vert",), "spherical": ("phi", "theta"), "vector": ("xdir", "ydir", "zdir")}


@style("fix", "gravity")
class FixGravity(PotentialFix):
    dynamic_group_allow = True

    def settings(self, args):
        if len(args) < 2:
            raise LammpsError("Illegal fix gravity command")
        # parameter name -> variable name, for the values given as v_name
        self.variables: dict[str, str] = {}
        self.magnitude = self.vert = self.phi = self.theta = 0.0
        self.xdir = self.ydir = self.zdir = 0.0
        self._value("magnitude", args[0])
        self.style = args[1]
        names = _ARGS.get(self.style)
        if names is None:
            raise LammpsError("Illegal fix gravity command")
        if len(args) < 2 + len(names):
            raise LammpsError("Illegal fix gravity command")
        for name, word in zip(names, args[2:]):
            self._value(name, word)
        self.disable = False
        for word in args[2 + len(names):]:
            if word != "disable":
                raise LammpsError("Illegal fix gravity command")
            self.disable = True
        self.degree2rad = MY_PI / 180.0
        self.egrav = 0.0
        self.xgrav = self.ygrav = self.zgrav = 0.0
        self.varflag = bool(self.variables)
        if not self.varflag:
            self.set_acceleration()

    def _value(self, name: str, word: str) -> None:
        if word.startswith("v_"):
            self.variables[name] = word[2:]
        else:
            setattr(self, name, numeric(word))

    def init(self) -> None:
        for name in self.variables.values():
            if not self.lmp.variables.exists(name):
                raise LammpsError("Variable name for fix gravity does not exist")
            if not self.lmp.variables.is_equal_style(name):
                raise LammpsError("Variable for fix gravity is invalid style")

    def setup(self) -> None:
        self.post_force()

    def post_force(self) -> None:
        if self.varflag:
            system = self.system
            virial_steps.clearstep_compute(system)   # the variables may invoke computes
            for param, name in self.variables.items():
                setattr(self, param, self.lmp.variables.evaluate(name))
            virial_steps.addstep_compute(system, system.ntimestep + 1)
            self.set_acceleration()
        if self.disable:
            return
        a = self.system.atoms
        self.egrav = add_gravity(a.x, a.f, a.rmass, a.mask, self.groupbit,
                                 self.xacc, self.yacc, self.zacc)

    def fused_with(self, hook: str, following):
        """The plan's call for this fix's post_force and that of the fix just after it, in
        one sweep over the atoms where the two can share it (a fix wall/gran without the
        contacts keyword on a plane: it adds m g, then the wall's force, to each atom, as the
        two fixes in turn do); None otherwise. Constant gravity only."""
        if (hook != POST_FORCE or self.varflag or self.disable
                or type(following) is not FixWallGran or not following.sweeps):
            return None
        acceleration = np.array([self.xacc, self.yacc, self.zacc])
        groupbit = self.groupbit

        def gravity_then_wall() -> None:
            self.egrav = following.sweep(True, groupbit, acceleration)

        return gravity_then_wall

    def set_acceleration(self) -> None:
        two_d = self.system.dimension == 2
        if self.style in ("chute", "spherical"):
            if self.style == "chute":
                self.phi = 0.0
                self.theta = 180.0 - self.vert
            if two_d:
                self.xgrav = math.sin(self.degree2rad * self.theta)
                self.ygrav = math.cos(self.degree2rad * self.theta)
                self.zgrav = 0.0
            else:
                self.xgrav = (math.sin(self.degree2rad * self.theta)
                              * math.cos(self.degree2rad * self.phi))
                self.ygrav = (math.sin(self.degree2rad * self.theta)
                              * math.sin(self.degree2rad * self.phi))
                self.zgrav = math.cos(self.degree2rad * self.theta)
        else:
            if two_d:
                length = math.sqrt(self.xdir * self.xdir + self.ydir * self.ydir)
                self.zgrav = 0.0
            else:
                length = math.sqrt(self.xdir * self.xdir + self.ydir * self.ydir
                                   + self.zdir * self.zdir)
                self.zgrav = _divide(self.zdir, length)
            self.xgrav = _divide(self.xdir, length)
            self.ygrav = _divide(self.ydir, length)
        self.xacc = self.magnitude * self.xgrav
        self.yacc = self.magnitude * self.ygrav
        self.zacc = self.magnitude * self.zgrav

    def compute_scalar(self) -> float:
        return self.egrav


def _divide(a: float, b: float) -> float:
    """a / b with IEEE results for b = 0 (a zero vector gives NaN directions, as in LAMMPS)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return float(np.float64(a) / np.float64(b))
