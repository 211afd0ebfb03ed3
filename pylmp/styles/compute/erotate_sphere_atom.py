"""compute ID group erotate/sphere/atom: per-atom rotational kinetic energy of spheres
(src/compute_erotate_sphere_atom.cpp); atoms outside the group get 0."""

from __future__ import annotations

import numpy as np

from ...registry import style
from .common import LammpsCompute
from .erotate_sphere import INERTIA


@style("compute", "erotate/sphere/atom")
class ComputeERotateSphereAtom(LammpsCompute):
    peratom_flag = True
    # LAMMPS 22 Jul 2025 spells its own style name with a doubled slash here
    illegal_command = "Illegal compute erotate/sphere//atom command"
    requires_sphere = True

    def compute_peratom(self) -> np.ndarray:
        system = self.system
        self.invoked_peratom = system.ntimestep
        atoms = system.atoms
        w = atoms.omega
        erot = (w[:, 0] * w[:, 0] + w[:, 1] * w[:, 1] + w[:, 2] * w[:, 2]) \
            * atoms.radius * atoms.radius * atoms.rmass
        erot *= 0.5 * system.units.mvv2e * INERTIA
        erot[(atoms.mask & self.groupbit) == 0] = 0.0
        return erot
