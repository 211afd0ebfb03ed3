"""compute ID group temp/com: the temperature after subtracting the group's center-of-mass
velocity from each atom's (src/compute_temp_com.cpp); a bias for thermostats and velocity
(fix_modify temp, velocity ... temp). The group's mass is taken at each run's init."""

from __future__ import annotations

import numpy as np

from ...group_motion import group_vcm
from ...registry import style
from .common import GroupMassAtInit
from .temp import VelocityBiasTemp


@style("compute", "temp/com")
class ComputeTempCOM(GroupMassAtInit, VelocityBiasTemp):
    illegal_command = "Illegal compute temp command"

    def settings(self, args):
        super().settings(args)
        self.vbias = np.zeros(3)

    def thermal_velocities(self) -> np.ndarray:
        """Each velocity less the group's center-of-mass velocity (computed now)."""
        a = self.system.atoms
        self.refresh_mass(self.dynamic)
        rows = np.flatnonzero((a.mask[:a.n] & self.groupbit) != 0)
        self.vbias = group_vcm(a, rows, self.masstotal)
        return a.v - self.vbias

    def velocity_bias(self) -> np.ndarray:
        """The center-of-mass velocity the last temperature found, at every atom."""
        return np.broadcast_to(self.vbias, self.system.atoms.v.shape)
