"""compute ID group gyration: the group's radius of gyration about its center of mass (scalar)
and the mass-weighted gyration tensor (vector xx yy zz xy xz yz), in unwrapped coordinates
(src/compute_gyration.cpp, Group::gyration). As LAMMPS does, the group's mass is taken at
each run's init."""

from __future__ import annotations

import math

import numpy as np

from ... import domain
from ...engine import sums
from ...group_motion import group_center_of_mass
from ...registry import style
from .common import GroupMassAtInit, LammpsCompute


@style("compute", "gyration")
class ComputeGyration(GroupMassAtInit, LammpsCompute):
    scalar_flag = True
    vector_flag = True
    size_vector = 6

    def settings(self, args):
        super().settings(args)
        self.scalar = 0.0
        self.vector = np.zeros(6)

    def _sums(self) -> np.ndarray:
        system = self.system
        a = system.atoms
        n = a.n
        cm = group_center_of_mass(system, self.groupbit, self.masstotal)
        x, image, prd = domain.unwrap_operands(system)
        return sums.gyration_sums(x, image, prd, a.rmass[:n], a.mask[:n], self.groupbit, cm)

    def compute_scalar(self) -> float:
        system = self.system
        self.invoked_scalar = system.ntimestep
        self.refresh_mass(self.group in system.groups.dynamic)
        rg = self._sums()[0]
        self.scalar = math.sqrt(rg / self.masstotal) if self.masstotal > 0.0 else 0.0
        return self.scalar

    def compute_vector(self) -> np.ndarray:
        self.invoked_vector = self.system.ntimestep
        tensor = self._sums()[1:]
        self.vector = tensor / self.masstotal if self.masstotal > 0.0 else tensor
        return self.vector
