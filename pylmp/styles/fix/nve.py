"""fix nve: velocity-Verlet for point masses (src/fix_nve.cpp), with per-atom masses."""

from __future__ import annotations

from ...engine.integrate import nve_final, nve_initial
from ...errors import LammpsError
from ...hooks import FINAL_INTEGRATE, INITIAL_INTEGRATE
from ...registry import style
from ..base import Fix

# force->ftm2v is 1 in every unit style pylmp models (lj, si, cgs)
FTM2V = 1.0


@style("fix", "nve")
class FixNVE(Fix):
    dynamic_group_allow = True
    hooks = (INITIAL_INTEGRATE, FINAL_INTEGRATE)
    time_integrate = True

    def settings(self, args):
        if args:
            raise LammpsError("Unsupported additional arguments for fix nve")

    def init(self) -> None:
        self.reset_dt()

    def reset_dt(self) -> None:
        """FixNVE::reset_dt (also each run's init)."""
        self.dtv = self.system.dt
        self.dtf = 0.5 * self.system.dt * FTM2V

    def initial_integrate(self) -> None:
        a = self.system.atoms
        nve_initial(a.x, a.v, a.f, a.rmass, a.mask, self.groupbit, self.dtv, self.dtf)

    def final_integrate(self) -> None:
        a = self.system.atoms
        nve_final(a.v, a.f, a.rmass, a.mask, self.groupbit, self.dtf)
