"""fix ID group recenter x y z [shift group] [units box|lattice|fraction]: at the start of each
step, move the atoms of the shift group (default: the fix's group) so that the fix group's
centre of mass sits at (x, y, z) (src/fix_recenter.cpp, 22 Jul 2025). A NULL component is left
alone; INIT takes the centre of mass at each run's init. ``units lattice`` (the default)
scales the target by the lattice spacings, ``fraction`` places it at that fraction of the box.
Its scalar is the distance moved this step, its vector the displacement."""

from __future__ import annotations

import math

import numpy as np

from ...errors import LammpsError
from ...group_motion import group_center_of_mass, group_mass
from ...hooks import INITIAL_INTEGRATE
from ...numeric import numeric
from ...registry import style
from ..base import Fix

SCALES = ("box", "lattice", "fraction")


@style("fix", "recenter")
class FixRecenter(Fix):
    hooks = (INITIAL_INTEGRATE,)
    scalar_flag = True
    vector_flag = True
    size_vector = 3
    extscalar = True
    extvector = True

    def settings(self, args):
        if len(args) < 3:
            raise LammpsError("Illegal fix recenter command: missing argument(s)")
        # per component: None (NULL), "INIT", or a number
        targets: list[float | str | None] = []
        for word in args[:3]:
            if word == "NULL":
                targets.append(None)
            elif word == "INIT":
                targets.append("INIT")
            else:
                targets.append(numeric(word))
        system = self.system
        self.group2bit = self.groupbit
        self.scaleflag = "lattice"
        pos = 3
        while pos < len(args):
            key = args[pos]
            if key not in ("shift", "units"):
                raise LammpsError(f"Unknown fix recenter keyword {key}")
            if pos + 1 >= len(args):
                # LAMMPS reads past its arguments here and aborts; pylmp says what is missing
                raise LammpsError("Illegal fix recenter command: missing argument(s)")
            value = args[pos + 1]
            if key == "shift":
                igroup = system.groups.find(value)
                if igroup < 0:
                    raise LammpsError(
                        f"Group ID {value} requested by fix recenter does not exist")
                self.group2bit = 1 << igroup
            else:
                if value not in SCALES:
                    raise LammpsError(f"Unknown fix recenter units argument {value}")
                self.scaleflag = value
            pos += 2
        scale = [1.0, 1.0, 1.0]
        lattice = system.lattice
        if self.scaleflag == "lattice" and lattice is not None:
            scale = [lattice.xlattice, lattice.ylattice, lattice.zlattice]
        self.targets = [t * s if isinstance(t, float) else t for t, s in zip(targets, scale)]
        a = system.atoms
        if not np.any((a.mask[:a.n] & self.groupbit) != 0):
            raise LammpsError(f"Fix recenter group {self.group} has no atoms")
        self.masstotal = 0.0
        self.initial = np.zeros(3)
        self.shift = np.zeros(3)
        self.distance = 0.0

    def init(self) -> None:
        system = self.system
        fixes = system.fixes
        after = fixes[fixes.index(self) + 1:]
        if any(INITIAL_INTEGRATE in type(fix).hooks for fix in after):
            self.lmp.out.warning("Fix recenter should come after all other integration fixes")
        self.masstotal = group_mass(system, self.groupbit)
        if "INIT" in self.targets:
            self.initial = group_center_of_mass(system, self.groupbit, self.masstotal)

    def initial_integrate(self) -> None:
        system = self.system
        box = system.box
        xcm = group_center_of_mass(system, self.groupbit, self.masstotal)
        shift = np.zeros(3)
        for d, target in enumerate(self.targets):
            if target is None:
                continue
            if target == "INIT":
                goal = self.initial[d]
            elif self.scaleflag == "fraction":
                goal = box.lo[d] + target * (box.hi[d] - box.lo[d])
            else:
                goal = target
            shift[d] = goal - xcm[d]
        self.shift = shift
        self.distance = math.sqrt(shift[0] * shift[0] + shift[1] * shift[1]
                                  + shift[2] * shift[2])
        a = system.atoms
        n = a.n
        rows = (a.mask[:n] & self.group2bit) != 0
        a.x[:n][rows] += shift

    def compute_scalar(self) -> float:
        return self.distance

    def compute_vector(self, i: int) -> float:
        return float(self.shift[i])
