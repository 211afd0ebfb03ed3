"""compute ID group temp/sphere: temperature of finite-size spheres, translation plus rotation
(src/compute_temp_sphere.cpp). ``dof all`` (default) counts 3 translational and 3 rotational
degrees of freedom per sphere (2 and 1 in 2d), 3 (2) per point particle; ``dof rotate`` only the
rotational ones and sets extra/dof to 0. ``bias ID`` removes another temperature compute's
velocity bias while summing. The moment of inertia is that of a solid sphere, 0.4 m r^2."""

from __future__ import annotations

import numpy as np

from ...arguments import Words, options
from ...engine.jit import kernel
from ...errors import LammpsError
from ...registry import style
from .common import LammpsCompute, degrees_of_freedom_of_fixes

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


@kernel
def _tensor_sum(v, omega, radius, rmass, mask, groupbit, rotate_only):
    t = np.zeros(6)
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            if not rotate_only:
                m = rmass[i]
                t[0] += m * v[i, 0] * v[i, 0]
                t[1] += m * v[i, 1] * v[i, 1]
                t[2] += m * v[i, 2] * v[i, 2]
                t[3] += m * v[i, 0] * v[i, 1]
                t[4] += m * v[i, 0] * v[i, 2]
                t[5] += m * v[i, 1] * v[i, 2]
            inertia = INERTIA * rmass[i] * radius[i] * radius[i]
            t[0] += inertia * omega[i, 0] * omega[i, 0]
            t[1] += inertia * omega[i, 1] * omega[i, 1]
            t[2] += inertia * omega[i, 2] * omega[i, 2]
            t[3] += inertia * omega[i, 0] * omega[i, 1]
            t[4] += inertia * omega[i, 0] * omega[i, 2]
            t[5] += inertia * omega[i, 1] * omega[i, 2]
    return t


@style("compute", "temp/sphere")
class ComputeTempSphere(LammpsCompute):
    scalar_flag = True
    vector_flag = True
    size_vector = 6
    extscalar = False
    extvector = True
    tempflag = True
    tempbias = 0

    def settings(self, args):
        self.id_bias = None
        self.rotate_only = False
        options(Words(args, "compute temp/sphere"),
                {"bias": self._read_bias, "dof": self._read_dof},
                "Unknown compute temp/sphere keyword {word}")
        # the rotational temperature alone keeps its translational degrees of freedom
        if self.rotate_only:
            self.extra_dof = 0.0
        if self.system.atom_style != "sphere":
            raise LammpsError("Compute temp/sphere requires atom style sphere")
        self.tbias = None
        self.dof = 0.0
        self.tfactor = 0.0
        self.natoms_temp = 0
        self.dynamic = False
        self.scalar = 0.0
        self.vector = np.zeros(6)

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

    def setup(self) -> None:
        self.dynamic = bool(self.dynamic_user or self.group in self.system.groups.dynamic)
        self.dof_compute()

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

    def compute_scalar(self) -> float:
        system = self.system
        self.invoked_scalar = system.ntimestep
        if self.tempbias:
            if self.tbias.invoked_scalar != system.ntimestep:
                self.tbias.compute_scalar()
            self.tbias.remove_bias_all()
        a = system.atoms
        t = _scalar_sum(a.v, a.omega, a.radius, a.rmass, a.mask, self.groupbit,
                        self.rotate_only)
        if self.tempbias:
            self.tbias.restore_bias_all()
        if self.dynamic:
            self.dof_compute()
        if self.dof < 0.0 and self.natoms_temp > 0:
            raise LammpsError("Temperature compute degrees of freedom < 0")
        self.scalar = t * self.tfactor
        return self.scalar

    def compute_vector(self) -> np.ndarray:
        system = self.system
        self.invoked_vector = system.ntimestep
        if self.tempbias:
            if self.tbias.invoked_vector != system.ntimestep:
                self.tbias.compute_vector()
            self.tbias.remove_bias_all()
        a = system.atoms
        t = _tensor_sum(a.v, a.omega, a.radius, a.rmass, a.mask, self.groupbit,
                        self.rotate_only)
        if self.tempbias:
            self.tbias.restore_bias_all()
        self.vector = t * system.units.mvv2e
        return self.vector

    # a temperature compute's bias interface, passed through to the bias compute
    def dof_remove(self, i: int) -> int:
        return self.tbias.dof_remove(i) if self.tbias is not None else 0

    def remove_bias_all(self) -> None:
        if self.tbias is not None:
            self.tbias.remove_bias_all()

    def restore_bias_all(self) -> None:
        if self.tbias is not None:
            self.tbias.restore_bias_all()
