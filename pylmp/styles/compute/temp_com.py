"""compute ID group temp/com: the temperature after subtracting the group's center-of-mass
velocity from each atom's (src/compute_temp_com.cpp); a bias for thermostats and velocity
(fix_modify temp, velocity ... temp). The group's mass is taken at each run's init."""

from __future__ import annotations

import numpy as np

from ...errors import LammpsError
from ...group_motion import group_mass, group_vcm
from ...registry import style
from .temp import ComputeTemp


@style("compute", "temp/com")
class ComputeTempCOM(ComputeTemp):
    tempbias = 1

    def settings(self, args):
        if args:
            raise LammpsError("Illegal compute temp command")
        super().settings(args)
        self.masstotal = 0.0
        self.vbias = np.zeros(3)

    def init(self) -> None:
        super().init()
        self.masstotal = group_mass(self.system, self.groupbit)

    def thermal_velocities(self) -> np.ndarray:
        """Each velocity less the group's center-of-mass velocity (computed now)."""
        a = self.system.atoms
        if self.dynamic:
            self.masstotal = group_mass(self.system, self.groupbit)
        rows = np.flatnonzero((a.mask[:a.n] & self.groupbit) != 0)
        self.vbias = group_vcm(a, rows, self.masstotal)
        return a.v - self.vbias

    def dof_remove(self, i: int) -> int:
        return 0

    def remove_bias_all(self) -> None:
        a = self.system.atoms
        self.ingroup = (a.mask & self.groupbit) != 0
        a.v[self.ingroup] -= self.vbias

    def restore_bias_all(self) -> None:
        self.system.atoms.v[self.ingroup] += self.vbias
