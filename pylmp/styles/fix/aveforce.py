"""fix aveforce fx fy fz [region ID]: each step, every atom of the group (in the region) gets
the mean force of those atoms, plus the given component; NULL leaves a component alone
(src/fix_aveforce.cpp, 22 Jul 2025). The values may be equal-style variables (v_name), which
are evaluated only on steps with atoms to set. Its vector is the summed force before the
change, as a piston or a confining plate made of grains reports it."""

from __future__ import annotations

import numpy as np

from ...arguments import Words, options
from ...engine.body_forces import set_mean_force, sum_selected_force
from ...errors import LammpsError
from ...registry import style
from .component_force import ComponentForceFix


@style("fix", "aveforce")
class FixAveForce(ComponentForceFix):
    dynamic_group_allow = True

    def settings(self, args):
        if len(args) < 3:
            raise LammpsError("Illegal fix aveforce command")
        self.read_components(args[:3], null=True)
        options(Words(args, "fix aveforce", pos=3), {"region": self._read_region},
                "Illegal fix aveforce command")
        self.foriginal = np.zeros(4)

    def _read_region(self, words: Words) -> None:
        if not words:
            raise LammpsError("Illegal fix aveforce command")
        super()._read_region(words)

    def init(self) -> None:
        self.check_variables(atom_style=False,
                             unknown="Variable name for fix aveforce does not exist",
                             invalid="Variable for fix aveforce is invalid style")
        self.check_region()

    def post_force(self) -> None:
        a = self.system.atoms
        selected = self.selected()
        self.foriginal = sum_selected_force(a.f, selected)
        if int(self.foriginal[3]) == 0:
            return
        if self.variables:
            self.evaluate_variables()
        set_mean_force(a.f, selected, self.foriginal, self.values, self.set_component)

    def compute_vector(self, i: int) -> float:
        return float(self.foriginal[i])
