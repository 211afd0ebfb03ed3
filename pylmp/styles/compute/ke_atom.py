"""compute ID group ke/atom: per-atom translational kinetic energy (src/compute_ke_atom.cpp);
atoms outside the group get 0."""

from __future__ import annotations

import numpy as np

from ...registry import style
from .common import LammpsCompute, per_atom_mass


@style("compute", "ke/atom")
class ComputeKEAtom(LammpsCompute):
    peratom_flag = True

    def compute_peratom(self) -> np.ndarray:
        system = self.system
        self.invoked_peratom = system.ntimestep
        v = system.atoms.v
        ke = 0.5 * system.units.mvv2e * per_atom_mass(system) * (
            v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1] + v[:, 2] * v[:, 2])
        ke[(system.atoms.mask & self.groupbit) == 0] = 0.0
        return ke
