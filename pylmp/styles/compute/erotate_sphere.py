"""compute ID group erotate/sphere: rotational kinetic energy of finite-size spheres
(src/compute_erotate_sphere.cpp): 1/2 I w^2 with I = 0.4 m r^2."""

from __future__ import annotations

from ...engine import sums
from ...registry import style
from .common import LammpsCompute

INERTIA = 0.4   # moment of inertia prefactor of a solid sphere


@style("compute", "erotate/sphere")
class ComputeERotateSphere(LammpsCompute):
    scalar_flag = True
    extscalar = True
    requires_sphere = True

    def compute_scalar(self) -> float:
        system = self.system
        self.invoked_scalar = system.ntimestep
        atoms = system.atoms
        e = sums.erotate_sum(atoms.omega, atoms.radius, atoms.rmass, atoms.mask, self.groupbit)
        self.scalar = e * (0.5 * system.units.mvv2e * INERTIA)
        return self.scalar
