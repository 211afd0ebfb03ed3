"""fix aveforce fx fy fz [region ID]: each step, every atom of the group (in the region) gets
the mean force of those atoms, plus the given component; NULL leaves a component alone
(src/fix_aveforce.cpp, 22 Jul 2025). The values may be equal-style variables (v_name), which
are evaluated only on steps with atoms to set. Its vector is the summed force before the
change, as a piston or a confining plate made of grains reports it."""

from __future__ import annotations

import numpy as np

from ... import virial_steps
from ...arguments import Words, options
from ...engine.body_forces import set_mean_force, sum_selected_force
from ...errors import LammpsError
from ...hooks import POST_FORCE
from ...registry import style
from ..base import Fix
from .setforce import force_components


@style("fix", "aveforce")
class FixAveForce(Fix):
    hooks = (POST_FORCE,)
    vector_flag = True
    size_vector = 3
    extvector = True
    respa_level_support = True

    def settings(self, args):
        if len(args) < 3:
            raise LammpsError("Illegal fix aveforce command")
        self.values, self.set_component, self.variables = force_components(args[:3])
        self.region_id = None
        options(Words(args, "fix aveforce", pos=3), {"region": self._read_region},
                "Illegal fix aveforce command")
        self.foriginal = np.zeros(4)

    def _read_region(self, words: Words) -> None:
        if not words:
            raise LammpsError("Illegal fix aveforce command")
        self.region_id = words.word()
        self.find_region(self.region_id)

    def init(self) -> None:
        variables = self.lmp.variables
        for name in self.variables.values():
            if not variables.exists(name):
                raise LammpsError("Variable name for fix aveforce does not exist")
            if not variables.is_equal_style(name):
                raise LammpsError("Variable for fix aveforce is invalid style")
        if self.region_id is not None:
            self.find_region(self.region_id)

    def setup(self) -> None:
        self.post_force()

    def post_force(self) -> None:
        system = self.system
        a = system.atoms
        selected = (a.mask & self.groupbit) != 0
        if self.region_id is not None:
            selected &= self.find_region(self.region_id).inside(a.x)
        self.foriginal = sum_selected_force(a.f, selected)
        if int(self.foriginal[3]) == 0:
            return
        if self.variables:
            virial_steps.clearstep_compute(system)   # the variables may invoke computes
            for k, name in self.variables.items():
                self.values[k] = self.lmp.variables.evaluate(name)
            virial_steps.addstep_compute(system, system.ntimestep + 1)
        set_mean_force(a.f, selected, self.foriginal, self.values, self.set_component)

    def compute_vector(self, i: int) -> float:
        return float(self.foriginal[i])
