"""fix setforce: set force components of a group to constants or equal-style variables
(src/fix_setforce.cpp); NULL leaves a component alone; ``region`` restricts the atoms each step.
Its vector is the total force on the affected atoms before they were set."""

from __future__ import annotations

import numpy as np

from ...arguments import Words, options
from ...engine.body_forces import set_force
from ...registry import style
from .component_force import ComponentForceFix


@style("fix", "setforce")
class FixSetForce(ComponentForceFix):
    dynamic_group_allow = True

    def settings(self, args):
        words = Words(args, "fix setforce")
        self.read_components(words.take(3), null=True)
        options(words, {"region": self._read_region}, "Unknown fix setforce keyword: {word}")
        self.foriginal = np.zeros(3)

    def init(self) -> None:
        self.check_variables(atom_style=True)
        self.check_region()

    def post_force(self) -> None:
        if self.variables:
            self.evaluate_variables()
        a = self.system.atoms
        selected = self.selected()
        if not self.atom_components:
            self.foriginal = set_force(a.f, selected, self.values, self.set_component)
            return
        # atom-style components: each atom's own value, from the variable over the fix group
        variables = self.lmp.variables
        per_atom = {k: variables.compute_atom(name, self.groupbit)
                    for k, name in self.atom_components.items()}
        uniform = self.set_component.copy()
        for k in per_atom:
            uniform[k] = False
        self.foriginal = set_force(a.f, selected, self.values, uniform)
        for k, values in per_atom.items():
            a.f[selected, k] = values[selected]

    def compute_vector(self, i: int) -> float:
        return float(self.foriginal[i])
