"""fix nve/limit xmax: velocity-Verlet for point masses that caps each atom's move per step at
xmax (its speed at xmax/dt after each half kick), the usual way to relax an overlapping
initial pack of grains (src/fix_nve_limit.cpp, 22 Jul 2025). Its scalar is how many times a
speed was capped since the run began, over both half steps."""

from __future__ import annotations

from ...arguments import missing
from ...engine.integrate import drift, nve_limit_kick
from ...hooks import FINAL_INTEGRATE, INITIAL_INTEGRATE
from ...numeric import numeric
from ...registry import style
from ..base import Fix
from .nve import FTM2V


@style("fix", "nve/limit")
class FixNVELimit(Fix):
    dynamic_group_allow = True
    hooks = (INITIAL_INTEGRATE, FINAL_INTEGRATE)
    time_integrate = True
    scalar_flag = True
    extscalar = True

    def settings(self, args):
        if len(args) != 1:
            raise missing("fix nve/limit")
        self.xlimit = numeric(args[0])
        self.ncount = 0

    def init(self) -> None:
        self.reset_dt()
        self.ncount = 0

    def reset_dt(self) -> None:
        dt = self.system.dt
        self.dtv = dt
        self.dtf = 0.5 * dt * FTM2V
        self.vlimitsq = (self.xlimit / self.dtv) * (self.xlimit / self.dtv)

    def _selected(self):
        a = self.system.atoms
        return (a.mask[:a.n] & self.groupbit) != 0

    def initial_integrate(self) -> None:
        a = self.system.atoms
        n = a.n
        selected = self._selected()
        self.ncount += nve_limit_kick(a.v[:n], a.f[:n], a.rmass[:n], selected, self.dtf,
                                      self.vlimitsq)
        drift(a.x[:n], a.v[:n], selected, self.dtv)

    def final_integrate(self) -> None:
        a = self.system.atoms
        n = a.n
        self.ncount += nve_limit_kick(a.v[:n], a.f[:n], a.rmass[:n], self._selected(),
                                      self.dtf, self.vlimitsq)

    def compute_scalar(self) -> float:
        return float(self.ncount)
