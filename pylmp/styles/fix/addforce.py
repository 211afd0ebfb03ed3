"""fix addforce: add a force to each atom of a group (src/fix_addforce.cpp): constants or
equal-style variables, ``every N`` steps, optionally only inside a region. Its scalar is the
potential energy -sum f.x (unwrapped coordinates; fix_modify energy yes adds it to pe), its
vector the total force on those atoms before the addition."""

from __future__ import annotations

import numpy as np

from ... import domain
from ...arguments import Words, options
from ...engine.body_forces import add_force
from ...errors import LammpsError
from ...registry import style
from .component_force import ComponentForceFix
from .potential import PotentialFix


@style("fix", "addforce")
class FixAddForce(ComponentForceFix, PotentialFix):
    dynamic_group_allow = True
    virial_global_flag = True

    def settings(self, args):
        words = Words(args, "fix addforce")
        self.read_components(words.take(3), null=False)
        self.nevery = 1
        self.energy_variable = None
        options(words, {"every": self._read_every, "region": self._read_region,
                        "energy": self._read_energy}, "Unknown fix addforce keyword: {word}")
        self.foriginal = np.zeros(4)

    def _read_every(self, words: Words) -> None:
        self.nevery = words.int("fix addforce every")
        if self.nevery <= 0:
            raise LammpsError(f"Invalid fix addforce every argument: {self.nevery}")

    def _read_energy(self, words: Words) -> None:
        value = words.word("fix addforce energy")
        if not value.startswith("v_"):
            raise LammpsError(f"Invalid fix addforce energy argument: {value}")
        self.energy_variable = value[2:]

    def init(self) -> None:
        self.check_variables(atom_style=True)
        name = self.energy_variable
        if name is not None:
            variables = self.lmp.variables
            if not variables.exists(name):
                raise LammpsError(f"Variable {name} for fix addforce does not exist")
            if not variables.is_atom_style(name):
                raise LammpsError(f"Variable {name} for fix addforce is invalid style")
        self.check_region()

    def post_force(self) -> None:
        system = self.system
        if system.ntimestep % self.nevery:
            return
        if self.variables:
            self.evaluate_variables()
        a = system.atoms
        selected = self.selected()
        if self.atom_components:
            self._add_per_atom(selected)
            return
        x, image, prd = domain.unwrap_operands(system)
        self.foriginal = add_force(x, a.f, image, prd, selected, self.values,
                                   bool(self.variables))

    def _add_per_atom(self, selected) -> None:
        """Atom-style components (fix_addforce.cpp, variable branch): each atom's own force
        from the variables evaluated over the fix group, the energy term by term in atom
        order (or the energy variable's values summed)."""
        a = self.system.atoms
        rows = np.flatnonzero(selected)
        per_atom = np.empty((len(rows), 3))
        for k in range(3):
            name = self.atom_components.get(k)
            per_atom[:, k] = self.lmp.variables.compute_atom(name, self.groupbit)[rows] \
                if name is not None else self.values[k]
        if self.energy_variable is not None:
            terms = self.lmp.variables.compute_atom(self.energy_variable, self.groupbit)[rows]
        else:
            unwrapped = a.x[rows] + a.image[rows] * self.system.box.prd
            terms = -(per_atom * unwrapped).ravel()
        self.foriginal = np.zeros(4)
        if len(rows):
            self.foriginal[0] = np.add.accumulate(terms)[-1]
            self.foriginal[1:] = np.add.accumulate(a.f[rows], axis=0)[-1]
        a.f[rows] += per_atom

    def compute_scalar(self) -> float:
        return float(self.foriginal[0])

    def compute_vector(self, i: int) -> float:
        return float(self.foriginal[i + 1])
