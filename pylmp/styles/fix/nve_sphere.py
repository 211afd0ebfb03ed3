"""fix nve/sphere: velocity-Verlet for finite-size spheres, translation and spin
(src/fix_nve_sphere.cpp)."""

from __future__ import annotations

import numpy as np

from ...arguments import Words, options
from ...engine import integrate, jit
from ...errors import LammpsError
from ...hooks import FINAL_INTEGRATE, INITIAL_INTEGRATE
from ...registry import style
from ..base import Fix
from .nve import FTM2V

SPHERE_INERTIA = 0.4   # I = 2/5 m r^2
DISC_INERTIA = 0.5     # I = 1/2 m r^2


@style("fix", "nve/sphere")
class FixNVESphere(Fix):
    dynamic_group_allow = True
    hooks = (INITIAL_INTEGRATE, FINAL_INTEGRATE)
    time_integrate = True

    def settings(self, args):
        self.inertia = SPHERE_INERTIA
        options(Words(args, "fix nve/sphere"),
                {"update": self._read_update, "disc": self._read_disc},
                "Unknown keyword in fix nve/sphere command: {word}")
        if self.system.atom_style != "sphere":
            raise LammpsError("Fix nve/sphere requires atom attribute omega")

    @staticmethod
    def _read_update(words: Words) -> None:
        words.choice(("dipole", "dipole/dlm"),
                     "Unknown keyword in fix nve/sphere update command: {word}",
                     "fix nve/sphere update")
        # atom_style sphere has no dipole moment, the only style pylmp models
        raise LammpsError("Fix nve/sphere update dipole requires atom attribute mu")

    def _read_disc(self, words: Words) -> None:
        if self.system.dimension != 2:
            raise LammpsError("Fix nve/sphere disc requires 2d simulation")
        self.inertia = DISC_INERTIA

    def init(self) -> None:
        a = self.system.atoms
        if np.any((a.mask & self.groupbit).astype(bool) & (a.radius == 0.0)):
            raise LammpsError("Fix nve/sphere requires extended particles")
        self.reset_dt()

    def reset_dt(self) -> None:
        """FixNVE::reset_dt (also each run's init)."""
        self.dtv = self.system.dt
        self.dtf = 0.5 * self.system.dt * FTM2V

    def initial_integrate(self) -> None:
        a = self.system.atoms
        kernel = (integrate.nve_sphere_initial_serial if jit.threaded_for(a.n) is None
                  else integrate.nve_sphere_initial)
        kernel(a.x, a.v, a.f, a.omega, a.torque, a.radius, a.rmass, a.mask, self.groupbit,
               self.dtv, self.dtf, self.inertia)

    def final_integrate(self) -> None:
        a = self.system.atoms
        kernel = (integrate.nve_sphere_final_serial if jit.threaded_for(a.n) is None
                  else integrate.nve_sphere_final)
        kernel(a.v, a.f, a.omega, a.torque, a.radius, a.rmass, a.mask, self.groupbit,
               self.dtf, self.inertia)
