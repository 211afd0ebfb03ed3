"""compute ID group com: the group's center of mass in unwrapped coordinates, a global vector
of 3 (src/compute_com.cpp). The group's mass is taken at each run's init, as LAMMPS takes
it, so atoms added during a run enter the sum but not the mass until the next run."""

from __future__ import annotations

import numpy as np

from ...group_motion import group_center_of_mass
from ...registry import style
from .common import GroupMassAtInit, LammpsCompute


@style("compute", "com")
class ComputeCOM(GroupMassAtInit, LammpsCompute):
    vector_flag = True
    size_vector = 3

    def settings(self, args):
        super().settings(args)
        self.vector = np.zeros(3)

    def compute_vector(self) -> np.ndarray:
        system = self.system
        self.invoked_vector = system.ntimestep
        self.refresh_mass(self.group in system.groups.dynamic)
        self.vector = group_center_of_mass(system, self.groupbit, self.masstotal)
        return self.vector
