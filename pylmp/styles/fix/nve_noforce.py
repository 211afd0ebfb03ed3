"""fix ID group nve/noforce: positions advanced by their velocities, the velocities left as
they are, whatever the forces (src/fix_nve_noforce.cpp)."""

from __future__ import annotations

from ...arguments import missing
from ...hooks import INITIAL_INTEGRATE
from ...registry import style
from ..base import Fix


@style("fix", "nve/noforce")
class FixNVENoforce(Fix):
    hooks = (INITIAL_INTEGRATE,)
    time_integrate = True

    def settings(self, args):
        if args:
            raise missing("fix nve/noforce")

    def init(self) -> None:
        self.dtv = self.system.dt

    reset_dt = init

    def initial_integrate(self) -> None:
        atoms = self.system.atoms
        chosen = (atoms.mask[: atoms.n] & self.groupbit) != 0
        x = atoms.x[: atoms.n]
        x[chosen] += self.dtv * atoms.v[: atoms.n][chosen]
