"""compute ID group temp: translational temperature of a group (src/compute_temp.cpp), and
what the temperature computes that are velocity biases share (temp/com, temp/deform,
temp/partial, temp/region)."""

from __future__ import annotations

import numpy as np

from ...engine import sums
from ...errors import LammpsError
from ...registry import style
from .common import LammpsCompute, degrees_of_freedom_of_fixes, per_atom_mass


@style("compute", "temp")
class ComputeTemp(LammpsCompute):
    scalar_flag = True
    vector_flag = True
    size_vector = 6
    extscalar = False
    extvector = True
    tempflag = True

    def settings(self, args):
        super().settings(args)
        self.dof = 0.0
        self.tfactor = 0.0
        self.natoms_temp = 0
        self.dynamic = False
        self.scalar = 0.0
        self.vector = np.zeros(6)

    def setup(self) -> None:
        """At run setup (Modify::setup): decide dynamic, count the degrees of freedom."""
        self.dynamic = bool(self.dynamic_user or self.group in self.system.groups.dynamic)
        self.dof_compute()

    def dof_compute(self) -> None:
        system = self.system
        fix_dof = degrees_of_freedom_of_fixes(system, self.groupbit)
        self.natoms_temp = sums.count_group(system.atoms.mask, self.groupbit)
        self.dof = float(system.dimension * self.natoms_temp)
        self.dof -= self.extra_dof + fix_dof
        units = system.units
        self.tfactor = units.mvv2e / (self.dof * units.boltz) if self.dof > 0.0 else 0.0

    def thermal_velocities(self) -> np.ndarray:
        """The velocities the temperature counts (temp/deform removes the box's streaming)."""
        return self.system.atoms.v

    def kinetic_sum(self) -> float:
        """sum m v.v over the group, of the velocities this temperature counts."""
        return sums.mv2_sum(self.thermal_velocities(), per_atom_mass(self.system),
                            self.system.atoms.mask, self.groupbit)

    def kinetic_tensor(self) -> np.ndarray:
        """The six m vi vj sums (xx yy zz xy xz yz) of those velocities."""
        return sums.mv2_tensor(self.thermal_velocities(), per_atom_mass(self.system),
                               self.system.atoms.mask, self.groupbit)

    def compute_scalar(self) -> float:
        system = self.system
        self.invoked_scalar = system.ntimestep
        t = self.kinetic_sum()
        if self.dynamic:
            self.dof_compute()
        if self.dof < 0.0 and self.natoms_temp > 0:
            raise LammpsError("Temperature compute degrees of freedom < 0")
        self.scalar = t * self.tfactor
        return self.scalar

    def compute_vector(self) -> np.ndarray:
        system = self.system
        self.invoked_vector = system.ntimestep
        self.vector = self.kinetic_tensor() * system.units.mvv2e
        return self.vector


class VelocityBiasTemp(ComputeTemp):
    """A temperature that is also a velocity bias (Compute::tempbias): fix_modify temp and
    velocity ... temp remove its bias from the group's atoms and restore it after. The default
    bias takes no degrees of freedom (Compute::dof_remove) and is what ``velocity_bias`` gives
    at each atom."""

    tempbias = 1

    def dof_remove(self, i: int) -> int:
        return 0

    def remove_bias_all(self) -> None:
        """Subtract the bias from the group's atoms (kept for restore)."""
        atoms = self.system.atoms
        self.ingroup = (atoms.mask & self.groupbit) != 0
        self.vbiasall = self.velocity_bias()
        atoms.v[self.ingroup] -= self.vbiasall[self.ingroup]

    def restore_bias_all(self) -> None:
        """Add back what remove_bias_all took (v - b + b: rounding as LAMMPS's)."""
        self.system.atoms.v[self.ingroup] += self.vbiasall[self.ingroup]
