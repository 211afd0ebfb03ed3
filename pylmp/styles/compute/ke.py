"""compute ID group ke: translational kinetic energy of a group (src/compute_ke.cpp)."""

from __future__ import annotations

from ...engine import sums
from ...registry import style
from .common import LammpsCompute, per_atom_mass


@style("compute", "ke")
class ComputeKE(LammpsCompute):
    scalar_flag = True
    extscalar = True

    def compute_scalar(self) -> float:
        system = self.system
        self.invoked_scalar = system.ntimestep
        atoms = system.atoms
        ke = sums.mv2_sum(atoms.v, per_atom_mass(system), atoms.mask, self.groupbit)
        self.scalar = ke * (0.5 * system.units.mvv2e)
        return self.scalar
