"""fix ID group temp/berendsen Tstart Tstop Tdamp: every step, scale the group's velocities by
lambda = sqrt(1 + dt/Tdamp (Ttarget/T - 1)), the target ramped from Tstart to Tstop over the
run or v_name (src/fix_temp_berendsen.cpp). The scalar is the energy removed, also thermo's
ecouple."""

from __future__ import annotations

import math

from ...errors import LammpsError
from ...numeric import numeric
from ...registry import style
from .temp_control import TempControlFix


@style("fix", "temp/berendsen")
class FixTempBerendsen(TempControlFix):
    dynamic_group_allow = True
    missing_temp = "fix_modify"
    def settings(self, args):
        if len(args) != 3:
            raise LammpsError("Illegal fix temp/berendsen command: expected 6 arguments but "
                              f"found {len(args) + 3}")
        self.nevery = 1
        self.read_start(args[0])
        self.t_stop = numeric(args[1])
        self.t_period = numeric(args[2])
        if self.t_period <= 0.0:
            raise LammpsError("Fix temp/berendsen Tdamp period must be > 0.0")
        self.make_temperature()

    def end_of_step(self) -> None:
        t_current = self.current()
        if t_current is None:
            return
        dt = self.system.dt
        lamda = math.sqrt(1.0 + dt / self.t_period * (self.t_target / t_current - 1.0))
        efactor = 0.5 * self.system.units.boltz * self.temperature.dof
        self.energy += t_current * (1.0 - lamda * lamda) * efactor
        self.scale_velocities(lamda)
