"""fix freeze: zero force and torque on a group each step (src/GRANULAR/fix_freeze.cpp).

Its vector is the total force on the group before zeroing. Granular pair styles treat the
group as immovable (effective mass of a contact = the other grain's mass)."""

from __future__ import annotations

import numpy as np

from ...engine.body_forces import freeze
from ...errors import LammpsError
from ...hooks import POST_FORCE
from ...registry import style
from ..base import Fix


@style("fix", "freeze")
class FixFreeze(Fix):
    hooks = (POST_FORCE,)
    vector_flag = True
    size_vector = 3
    extvector = True

    def settings(self, args):
        if args:
            raise LammpsError("Illegal fix freeze command")
        self.require_sphere("Fix freeze requires atom attribute torque")
        self.foriginal = np.zeros(3)

    def init(self) -> None:
        if sum(1 for f in self.system.fixes if f.style_name == "freeze") > 1:
            raise LammpsError("More than one fix freeze")

    def setup(self) -> None:
        self.post_force()

    def post_force(self) -> None:
        a = self.system.atoms
        self.foriginal = freeze(a.f, a.torque, a.mask, self.groupbit)

    def compute_vector(self, i: int) -> float:
        return float(self.foriginal[i])
