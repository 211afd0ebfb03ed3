"""fix nve/sphere: velocity-Verlet for finite-size spheres, translation and spin
(src/fix_nve_sphere.cpp)."""

from __future__ import annotations

import numpy as np

from ...engine.integrate import nve_sphere_final, nve_sphere_initial
from ...errors import LammpsError
from ...hooks import FINAL_INTEGRATE, INITIAL_INTEGRATE
from ...registry import style
from ..base import Fix
from .nve import FTM2V

SPHERE_INERTIA = 0.4   # I = 2/5 m r^2
DISC_INERTIA = 0.5     # I = 1/2 m r^2


@style("fix", "nve/sphere")
class FixNVESphere(Fix):
    hooks = (INITIAL_INTEGRATE, FINAL_INTEGRATE)
    time_integrate = True

    def __init__(self, lmp, fix_id, group, args):
        super().__init__(lmp, fix_id, group, args)
        self.inertia = SPHERE_INERTIA
        i = 0
        while i < len(args):
            if args[i] == "update":
                if i + 2 > len(args):
                    raise LammpsError(
                        "Illegal fix nve/sphere update command: missing argument(s)")
                if args[i + 1] not in ("dipole", "dipole/dlm"):
                    raise LammpsError(
                        f"Unknown keyword in fix nve/sphere update command: {args[i + 1]}")
                # atom_style sphere has no dipole moment, the only style pylmp models
                raise LammpsError("Fix nve/sphere update dipole requires atom attribute mu")
            if args[i] == "disc":
                if self.system.dimension != 2:
                    raise LammpsError("Fix nve/sphere disc requires 2d simulation")
                self.inertia = DISC_INERTIA
                i += 1
                continue
            raise LammpsError(f"Unknown keyword in fix nve/sphere command: {args[i]}")
        if self.system.atom_style != "sphere":
            raise LammpsError("Fix nve/sphere requires atom attribute omega")

    def init(self) -> None:
        a = self.system.atoms
        if np.any((a.mask & self.groupbit).astype(bool) & (a.radius == 0.0)):
            raise LammpsError("Fix nve/sphere requires extended particles")
        self.dtv = self.system.dt
        self.dtf = 0.5 * self.system.dt * FTM2V

    def initial_integrate(self) -> None:
        a = self.system.atoms
        nve_sphere_initial(a.x, a.v, a.f, a.omega, a.torque, a.radius, a.rmass, a.mask,
                           self.groupbit, self.dtv, self.dtf, self.inertia)

    def final_integrate(self) -> None:
        a = self.system.atoms
        nve_sphere_final(a.v, a.f, a.omega, a.torque, a.radius, a.rmass, a.mask,
                         self.groupbit, self.dtf, self.inertia)
