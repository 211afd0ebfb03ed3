"""fix ID group oneway N region-ID direction: every N steps, the atoms of the group inside the
region whose velocity component along ``direction`` (x y z, -x -y -z, upper case too) points
the other way have that component reversed, so they pass the region one way only
(src/EXTRA-FIX/fix_oneway.cpp, 22 Jul 2025)."""

from __future__ import annotations

from ...errors import LammpsError
from ...hooks import END_OF_STEP
from ...numeric import inumeric
from ...registry import style
from ..base import Fix

# direction word -> (velocity component, +1 for the positive direction, -1 for the negative)
DIRECTIONS = {f"{sign}{name}": (dim, -1 if sign else 1)
              for dim, axis in enumerate("xyz") for name in (axis, axis.upper())
              for sign in ("", "-")}


@style("fix", "oneway")
class FixOneWay(Fix):
    dynamic_group_allow = True
    hooks = (END_OF_STEP,)

    def settings(self, args):
        if len(args) < 3:
            raise LammpsError("Illegal fix oneway command")
        self.nevery = inumeric(args[0])
        if self.nevery < 1:
            raise LammpsError("Illegal fix oneway command")
        self.region_id = args[1]
        self.find_region(self.region_id)
        if args[2] not in DIRECTIONS:
            # LAMMPS keeps no direction and then indexes past the velocity; pylmp refuses
            raise LammpsError("Illegal fix oneway command")
        self.dim, self.sign = DIRECTIONS[args[2]]
        self.global_freq = self.nevery

    def init(self) -> None:
        self.find_region(self.region_id)

    def end_of_step(self) -> None:
        system = self.system
        if system.ntimestep % self.nevery:
            return
        a = system.atoms
        n = a.n
        region = self.find_region(self.region_id)
        selected = ((a.mask[:n] & self.groupbit) != 0) & region.inside(a.x[:n])
        v = a.v[:n, self.dim]
        wrong = selected & (self.sign * v < 0.0)
        v[wrong] = -v[wrong]
