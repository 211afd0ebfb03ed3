"""fix setforce: set force components of a group to constants or equal-style variables
(src/fix_setforce.cpp); NULL leaves a component alone; ``region`` restricts the atoms each step.
Its vector is the total force on the affected atoms before they were set."""

from __future__ import annotations

import numpy as np

from ... import virial_steps
from ...arguments import Words, missing, options
from ...engine.body_forces import set_force
from ...errors import LammpsError
from ...hooks import POST_FORCE
from ...numeric import numeric
from ...registry import style
from ..base import Fix


def force_components(words: list[str]) -> tuple[np.ndarray, np.ndarray, dict[int, str]]:
    """The fx fy fz words of fix setforce and fix aveforce: (constant values, which
    components are set, component -> variable name for v_name words); NULL leaves one alone."""
    values = np.zeros(3)
    chosen = np.zeros(3, dtype=np.bool_)
    variables: dict[int, str] = {}
    for k, word in enumerate(words):
        if word.startswith("v_"):
            variables[k] = word[2:]
            chosen[k] = True
        elif word != "NULL":
            values[k] = numeric(word)
            chosen[k] = True
    return values, chosen, variables


@style("fix", "setforce")
class FixSetForce(Fix):
    hooks = (POST_FORCE,)
    vector_flag = True
    size_vector = 3
    extvector = True
    respa_level_support = True

    def settings(self, args):
        if len(args) < 3:
            raise missing("fix setforce")
        self.values, self.set_component, self.variables = force_components(args[:3])
        self.region_id = None
        options(Words(args, "fix setforce", pos=3), {"region": self._read_region},
                "Unknown fix setforce keyword: {word}")
        self.foriginal = np.zeros(3)

    def _read_region(self, words: Words) -> None:
        self.region_id = words.word("fix setforce region")
        self.find_region(self.region_id)

    def init(self) -> None:
        self.atom_components = {}
        for k, name in self.variables.items():
            if not self.lmp.variables.exists(name):
                raise LammpsError(f"Variable {name} for fix setforce does not exist")
            if self.lmp.variables.is_atom_style(name):
                self.atom_components[k] = name
            elif not self.lmp.variables.is_equal_style(name):
                raise LammpsError(f"Variable {name} for fix setforce is invalid style")
        if self.region_id is not None:
            self.find_region(self.region_id)

    def setup(self) -> None:
        self.post_force()

    def post_force(self) -> None:
        if self.variables:
            system = self.system
            variables = self.lmp.variables
            virial_steps.clearstep_compute(system)   # the variables may invoke computes
            for k, name in self.variables.items():
                if k not in self.atom_components:
                    self.values[k] = variables.evaluate(name)
            virial_steps.addstep_compute(system, system.ntimestep + 1)
        a = self.system.atoms
        selected = (a.mask & self.groupbit) != 0
        if self.region_id is not None:
            selected &= self.find_region(self.region_id).inside(a.x)
        if not self.atom_components:
            self.foriginal = set_force(a.f, selected, self.values, self.set_component)
            return
        # atom-style components: each atom's own value, from the variable over the fix group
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
