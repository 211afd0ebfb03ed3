"""fix momentum: every N steps, zero the group's linear momentum (per chosen component) and/or
angular momentum, optionally rescaling velocities to keep the kinetic energy
(src/fix_momentum.cpp). The angular part uses the group's unwrapped positions (Group::xcm,
angmom, inertia, omega), in LAMMPS's order: kinetic energy before, linear, angular, rescale."""

from __future__ import annotations

import math

import numpy as np

from ...arguments import TerseWords, Words, options
from ...engine import sums
from ...errors import LammpsError
from ...group_motion import group_vcm, remove_rotation
from ...hooks import END_OF_STEP
from ...registry import style
from ..base import Fix

ILLEGAL = "Illegal fix momentum command"


@style("fix", "momentum")
class FixMomentum(Fix):
    dynamic_group_allow = True
    hooks = (END_OF_STEP,)

    def settings(self, args):
        words = TerseWords(args, ILLEGAL)
        self.nevery = words.int()
        if self.nevery <= 0:
            raise LammpsError(ILLEGAL)
        self.linear = self.angular = self.rescale = False
        self.flags = [1, 1, 1]
        options(words, {"linear": self._read_linear, "angular": self._read_angular,
                        "rescale": self._read_rescale}, ILLEGAL)
        if not (self.linear or self.angular):
            raise LammpsError(ILLEGAL)
        if self.linear and any(flag not in (0, 1) for flag in self.flags):
            raise LammpsError(ILLEGAL)
        self.dynamic = False
        self.masstotal = 0.0

    def _read_linear(self, words: Words) -> None:
        words.need(3)
        self.linear = True
        self.flags = [words.int() for _ in range(3)]

    def _read_angular(self, words: Words) -> None:
        self.angular = True

    def _read_rescale(self, words: Words) -> None:
        self.rescale = True

    def init(self) -> None:
        system = self.system
        a = system.atoms
        self.dynamic = self.group in system.groups.dynamic
        if not self.dynamic and sums.count_group(a.mask, self.groupbit) == 0:
            raise LammpsError("Fix momentum group has no atoms")
        self.masstotal = sums.group_mass(a.rmass, a.mask, self.groupbit)

    def end_of_step(self) -> None:
        system = self.system
        if system.ntimestep % self.nevery:
            return
        a = system.atoms
        if self.dynamic:
            self.masstotal = sums.group_mass(a.rmass, a.mask, self.groupbit)
        masstotal = self.masstotal
        if masstotal == 0.0:
            return
        ekin_old = sums.mv2_sum(a.v, a.rmass, a.mask, self.groupbit) if self.rescale else 0.0
        rows = np.flatnonzero((a.mask & self.groupbit) != 0)
        if self.linear:
            vcm = group_vcm(a, rows, masstotal)
            for k in range(3):
                if self.flags[k]:
                    a.v[rows, k] -= vcm[k]
        if self.angular:
            remove_rotation(system, self.groupbit, masstotal)
        if self.rescale:
            ekin_new = sums.mv2_sum(a.v, a.rmass, a.mask, self.groupbit)
            factor = math.sqrt(ekin_old / ekin_new) if ekin_new != 0.0 else 1.0
            a.v[rows] *= factor
