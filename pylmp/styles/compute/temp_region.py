"""compute ID group temp/region region-ID: the temperature of the group's atoms inside a region,
its degrees of freedom counted afresh at every call (dimension per atom inside, less
compute_modify extra/dof; no fix's constraints) (src/compute_temp_region.cpp, 22 Jul 2025).
As a bias (fix_modify temp) it zeroes the velocity of the group's atoms outside the region,
which then count no degrees of freedom."""

from __future__ import annotations

import numpy as np

from ...engine import sums
from ...errors import LammpsError
from ...registry import style
from .common import per_atom_mass
from .temp import VelocityBiasTemp


@style("compute", "temp/region")
class ComputeTempRegion(VelocityBiasTemp):
    def settings(self, args):
        if len(args) != 1:
            raise LammpsError("Illegal compute temp/region command")
        self.region_id = args[0]
        self.find_region(self.region_id)
        super().settings([])
        self.count = 0

    def init(self) -> None:
        super().init()
        self.find_region(self.region_id)

    def setup(self) -> None:
        self.dynamic = bool(self.dynamic_user or self.group in self.system.groups.dynamic)
        self.dof = 0.0

    def _selected(self) -> np.ndarray:
        """1 for the group's atoms inside the region (a mask for the group-sum kernels)."""
        a = self.system.atoms
        n = a.n
        inside = ((a.mask[:n] & self.groupbit) != 0) & \
            self.find_region(self.region_id).inside(a.x[:n])
        self.count = int(np.count_nonzero(inside))
        return inside.astype(a.mask.dtype)

    def dof_compute(self) -> None:
        """The degrees of freedom of the atoms the last sum counted."""
        self.natoms_temp = self.count
        self.dof = self.system.dimension * float(self.count) - self.extra_dof

    def kinetic_sum(self) -> float:
        a = self.system.atoms
        n = a.n
        selected = self._selected()
        return sums.mv2_sum(a.v[:n], per_atom_mass(self.system)[:n], selected, 1)

    def kinetic_tensor(self) -> np.ndarray:
        a = self.system.atoms
        n = a.n
        selected = self._selected()
        return sums.mv2_tensor(a.v[:n], per_atom_mass(self.system)[:n], selected, 1)

    def compute_scalar(self) -> float:
        system = self.system
        self.invoked_scalar = system.ntimestep
        t = self.kinetic_sum()
        self.dof_compute()
        if self.dof < 0.0 and self.count > 0:
            raise LammpsError("Temperature compute degrees of freedom < 0")
        units = system.units
        # LAMMPS divides here (no tfactor): mvv2e * t / (dof * boltz)
        self.scalar = units.mvv2e * t / (self.dof * units.boltz) if self.dof > 0 else 0.0
        return self.scalar

    def dof_remove(self, i: int) -> int:
        """An atom outside the region loses all its degrees of freedom to the bias."""
        if i < 0:
            # compute temp/sphere asks dof_remove(-1) of a uniform bias; LAMMPS counts a
            # temp/region bias atom by atom there, which pylmp's temp/sphere does not
            raise LammpsError("compute temp/sphere with a temp/region bias exists in LAMMPS "
                              "but is not modelled by pylmp")
        x = self.system.atoms.x[i]
        return 0 if self.find_region(self.region_id).match(x[0], x[1], x[2]) else 1

    def velocity_bias(self) -> np.ndarray:
        """The velocity of the group's atoms outside the region, zero elsewhere."""
        a = self.system.atoms
        outside = ((a.mask & self.groupbit) != 0) & \
            ~self.find_region(self.region_id).inside(a.x)
        bias = np.zeros_like(a.v)
        bias[outside] = a.v[outside]
        return bias
