"""fix ID group temp/rescale N Tstart Tstop window fraction: every N steps, where the group's
temperature is further than ``window`` from the target (ramped from Tstart to Tstop over the
run, or v_name), scale the velocities to move it ``fraction`` of the way there
(src/fix_temp_rescale.cpp). The scalar is the energy removed, also thermo's ecouple."""

from __future__ import annotations

import math

from ...arguments import missing
from ...errors import LammpsError
from ...numeric import inumeric, numeric
from ...registry import style
from .temp_control import TempControlFix


@style("fix", "temp/rescale")
class FixTempRescale(TempControlFix):
    dynamic_group_allow = True
    def settings(self, args):
        if len(args) < 5:
            raise missing("fix temp/rescale")
        self.nevery = inumeric(args[0])
        if self.nevery <= 0:
            raise LammpsError(f"Invalid fix temp/rescale every argument: {self.nevery}")
        self.global_freq = self.nevery
        self.read_start(args[1])
        self.t_stop = numeric(args[2])
        self.t_window = numeric(args[3])
        self.fraction = numeric(args[4])
        self.make_temperature()

    def end_of_step(self) -> None:
        if self.system.ntimestep % self.nevery:
            return
        t_current = self.current()
        if t_current is None or abs(t_current - self.t_target) <= self.t_window:
            return
        self.t_target = t_current - self.fraction * (t_current - self.t_target)
        factor = math.sqrt(self.t_target / t_current)
        efactor = 0.5 * self.system.units.boltz * self.temperature.dof
        self.energy += (t_current - self.t_target) * efactor
        self.scale_velocities(factor)
