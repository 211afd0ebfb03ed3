"""compute ID group temp/sphere: temperature of finite-size spheres, translation plus rotation
(src/compute_temp_sphere.cpp). ``dof all`` (default) counts 3 translational and 3 rotational
degrees of freedom per sphere (2 and 1 in 2d), 3 (2) per point particle; ``dof rotate`` only the
rotational ones and sets extra/dof to 0. ``bias ID`` removes another temperature compute's
velocity bias while summing. The moment of inertia is that of a solid sphere, 0.4 m r^2."""

from __future__ import annotations

import numpy as np

from ...arguments import Words, options
from ...engine import sums
from ...engine.jit import kernel
from ...errors import LammpsError
from ...registry import style
from .common import degrees_of_freedom_of_fixes
from .temp import ComputeTemp

INERTIA = 0.4


@kernel
def _dof_count(radius, mask, groupbit, dimension, rotate_only):
    count = 0
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            if radius[i] == 0.0:
                if not rotate_only:
                    count += 3 if dimension == 3 else 2
            elif dimension == 3:
                count += 3 if rotate_only else 6
            else:
                count += 1 if rotate_only else 3
    return count


@kernel
def _scalar_sum(v, omega, radius, rmass, mask, groupbit, rotate_only):
    t = 0.0
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            if not rotate_only:
                t += (v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1] + v[i, 2] * v[i, 2]) * rmass[i]
            t += ((omega[i, 0] * omega[i, 0] + omega[i, 1] * omega[i, 1]
                   + omega[i, 2] * omega[i, 2]) * INERTIA * rmass[i] * radius[i] * radius[i])
    return t


@style("compute", "temp/sphere")
class ComputeTempSphere(ComputeTemp):
    tempbias = 0
    requires_sphere = True

    def settings(self, args):
        self.id_bias = None
        self.tbias = None
        self.rotate_only = False
        options(Words(args, "compute temp/sphere"),
                {"bias": self._read_bias, "dof": self._read_dof},
                "Unknown compute temp/sphere keyword {word}")
        # the rotational temperature alone keeps its translational degrees of freedom
        if self.rotate_only:
            self.extra_dof = 0.0
        super().settings([])

    def _read_bias(self, words: Words) -> None:
        self.tempbias = 1
        self.id_bias = words.word("compute temp/sphere bias")

    def _read_dof(self, words: Words) -> None:
        mode = words.choice(("rotate", "all"), "Unknown compute temp/sphere dof keyword {word}",
                            "compute temp/sphere dof")
        self.rotate_only = mode == "rotate"

    def init(self) -> None:
        super().init()
        if self.tempbias:
            bias = self.system.computes.get(self.id_bias)
            if bias is None:
                raise LammpsError(f"Could not find compute {self.id_bias} for temperature bias")
            if not bias.tempflag:
                raise LammpsError("Bias compute does not calculate temperature")
            if not getattr(bias, "tempbias", 0):
                raise LammpsError("Bias compute does not calculate a velocity bias")
            if bias.group != self.group:
                raise LammpsError("Bias compute group does not match compute group")
            # (LAMMPS counts a temp/region bias atom by atom; pylmp has no temp/region)
            self.tbias = bias
            bias.init()
            bias.setup()

    def velocity_bias(self):
        """remove_bias passes to the bias compute: its per-atom velocity bias."""
        return self.tbias.velocity_bias()

    def dof_compute(self) -> None:
        system = self.system
        a = system.atoms
        fix_dof = degrees_of_freedom_of_fixes(system, self.groupbit)
        self.natoms_temp = int(np.count_nonzero(a.mask & self.groupbit))
        self.dof = float(_dof_count(a.radius, a.mask, self.groupbit, system.dimension,
                                    self.rotate_only))
        if self.tempbias and not self.rotate_only:
            self.dof -= self.tbias.dof_remove(-1) * self.natoms_temp
        self.dof -= self.extra_dof + fix_dof
        units = system.units
        self.tfactor = units.mvv2e / (self.dof * units.boltz) if self.dof > 0 else 0.0

    def kinetic_sum(self) -> float:
        if self.tempbias and self.tbias.invoked_scalar != self.system.ntimestep:
            self.tbias.compute_scalar()
        a = self.system.atoms
        return self._without_bias(_scalar_sum, a.v, a.omega, a.radius, a.rmass, a.mask,
                                  self.groupbit, self.rotate_only)

    def kinetic_tensor(self) -> np.ndarray:
        """The six sums LAMMPS adds atom by atom, m v_a v_b then I w_a w_b: one pass of
        compute temp's tensor sum over rows interleaving each atom's velocity (weight m, none
        with dof rotate) and angular velocity (weight I), in that order."""
        if self.tempbias and self.tbias.invoked_vector != self.system.ntimestep:
            self.tbias.compute_vector()
        return self._without_bias(self._interleaved_tensor)

    def _interleaved_tensor(self) -> np.ndarray:
        a = self.system.atoms
        n = a.v.shape[0]
        rows = np.empty((2 * n, 3))
        rows[0::2] = a.v
        rows[1::2] = a.omega
        weights = np.empty(2 * n)
        weights[0::2] = a.rmass
        weights[1::2] = INERTIA * a.rmass * a.radius * a.radius
        mask = np.repeat(a.mask, 2)
        if self.rotate_only:
            mask[0::2] = 0
        return sums.mv2_tensor(rows, weights, mask, self.groupbit)

    def _without_bias(self, total, *args):
        """``total(*args)`` with the bias compute's velocity bias removed, if there is one."""
        if not self.tempbias:
            return total(*args)
        self.tbias.remove_bias_all()
        result = total(*args)
        self.tbias.restore_bias_all()
        return result

    # a temperature compute's bias interface, passed through to the bias compute
    def dof_remove(self, i: int) -> int:
        return self.tbias.dof_remove(i) if self.tbias is not None else 0

    def remove_bias_all(self) -> None:
        if self.tbias is not None:
            self.tbias.remove_bias_all()

    def restore_bias_all(self) -> None:
        if self.tbias is not None:
            self.tbias.restore_bias_all()
