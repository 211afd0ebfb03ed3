"""fix lineforce x y z: after the other forces, keeps only the component of each atom's force along
the direction (x y z), so the atoms move on lines (src/fix_lineforce.cpp)."""

from __future__ import annotations

import math

import numpy as np

from ...engine.body_forces import project_force
from ...errors import LammpsError
from ...hooks import POST_FORCE
from ...numeric import numeric
from ...registry import style
from ..base import Fix


@style("fix", "lineforce")
class FixLineForce(Fix):
    dynamic_group_allow = True
    hooks = (POST_FORCE,)
    onto_line = True   # keep the force along the direction (planeforce: remove it)

    def settings(self, args):
        if len(args) != 3:
            raise LammpsError(f"Illegal fix {self.style_name} command")
        xdir, ydir, zdir = (numeric(w) for w in args)
        length = math.sqrt(xdir * xdir + ydir * ydir + zdir * zdir)
        if length == 0.0:
            raise LammpsError(f"Illegal fix {self.style_name} command")
        self.direction = np.array([xdir / length, ydir / length, zdir / length])

    def setup(self) -> None:
        self.post_force()

    def post_force(self) -> None:
        a = self.system.atoms
        n = a.n
        project_force(a.f[:n], (a.mask[:n] & self.groupbit) != 0, self.direction,
                      self.onto_line)
