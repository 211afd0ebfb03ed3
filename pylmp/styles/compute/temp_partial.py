"""compute ID group temp/partial xflag yflag zflag: the temperature of the chosen velocity
components only, with the degrees of freedom scaled to them (src/compute_temp_partial.cpp);
as a bias it zeroes the components left out (fix_modify temp, velocity ... temp)."""

from __future__ import annotations

import numpy as np

from ...engine import sums
from ...errors import LammpsError
from ...numeric import inumeric
from ...registry import style
from .common import degrees_of_freedom_of_fixes, per_atom_mass
from .temp import VelocityBiasTemp


@style("compute", "temp/partial")
class ComputeTempPartial(VelocityBiasTemp):
    def settings(self, args):
        if len(args) != 3:
            raise LammpsError("Illegal compute temp/partial command")
        flags = [inumeric(w) for w in args]
        if any(f not in (0, 1) for f in flags):
            raise LammpsError("Illegal compute temp/partial command")
        if flags[2] and self.system.dimension == 2:
            raise LammpsError("Compute temp/partial cannot use vz for 2d systemx")
        super().settings([])
        self.flags = np.array(flags, dtype=np.float64)
        self.nper = sum(flags)

    def dof_compute(self) -> None:
        system = self.system
        fix_dof = degrees_of_freedom_of_fixes(system, self.groupbit)
        self.natoms_temp = sums.count_group(system.atoms.mask, self.groupbit)
        self.dof = float(self.nper * self.natoms_temp)
        self.dof -= (1.0 * self.nper / system.dimension) * (self.extra_dof + fix_dof)
        units = system.units
        self.tfactor = units.mvv2e / (self.dof * units.boltz) if self.dof > 0.0 else 0.0

    def kinetic_sum(self) -> float:
        return self._sums()[0]

    def kinetic_tensor(self) -> np.ndarray:
        return self._sums()[1:]

    def _sums(self) -> np.ndarray:
        a = self.system.atoms
        return sums.partial_mv2(a.v, per_atom_mass(self.system), a.mask, self.groupbit,
                                self.flags)

    def dof_remove(self, i: int) -> int:
        return self.system.dimension - self.nper

    def remove_bias_all(self) -> None:
        a = self.system.atoms
        self.ingroup = (a.mask & self.groupbit) != 0
        self.vbiasall = np.zeros_like(a.v)
        for k in range(3):
            if not self.flags[k]:
                self.vbiasall[self.ingroup, k] = a.v[self.ingroup, k]
                a.v[self.ingroup, k] = 0.0

    def restore_bias_all(self) -> None:
        a = self.system.atoms
        for k in range(3):
            if not self.flags[k]:
                a.v[self.ingroup, k] += self.vbiasall[self.ingroup, k]
