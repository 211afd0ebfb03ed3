"""What fix addforce, setforce and aveforce share (src/fix_addforce.cpp, src/fix_setforce.cpp,
src/fix_aveforce.cpp, 22 Jul 2025): three force components, each a number, a variable
(v_name, evaluated on the steps the force is applied) or, for setforce and aveforce, NULL
(the component is left alone); the atoms of the group, optionally only those in a region,
every post_force and at setup; a vector of the force those atoms had before the change."""

from __future__ import annotations

import numpy as np

from ... import virial_steps
from ...arguments import Words
from ...hooks import POST_FORCE
from ...numeric import numeric
from ..base import Fix


class ComponentForceFix(Fix):
    hooks = (POST_FORCE,)
    vector_flag = True
    size_vector = 3
    extvector = True
    respa_level_support = True

    region_id: str | None = None
    atom_components: dict[int, str] = {}

    def read_components(self, words: list[str], null: bool) -> None:
        """The fx fy fz words: ``values`` (the constants), ``set_component`` (False for NULL,
        allowed if ``null``, else read as a number) and ``variables`` (component -> name of
        a v_name word)."""
        self.values = np.zeros(3)
        self.set_component = np.zeros(3, dtype=np.bool_)
        self.variables: dict[int, str] = {}
        for k, word in enumerate(words):
            if word.startswith("v_"):
                self.variables[k] = word[2:]
            elif null and word == "NULL":
                continue
            else:
                self.values[k] = numeric(word)
            self.set_component[k] = True

    def _read_region(self, words: Words) -> None:
        self.region_id = words.word(f"fix {self.style_name} region")
        self.find_region(self.region_id)

    def check_variables(self, atom_style: bool, unknown: str | None = None,
                        invalid: str | None = None) -> None:
        """Run init: each v_name exists and is equal-style, or atom-style where the fix
        allows it (``atom_components`` then holds those); ``unknown`` and ``invalid`` are
        the messages, formatted with ``{name}`` (default: LAMMPS's messages that name it)."""
        what = f"fix {self.style_name}"
        unknown = unknown or f"Variable {{name}} for {what} does not exist"
        invalid = invalid or f"Variable {{name}} for {what} is invalid style"
        self.atom_components = {}
        for k, name in self.variables.items():
            if self.variable_style(name, unknown.format(name=name), invalid.format(name=name),
                                   atom_style) == "atom":
                self.atom_components[k] = name

    def check_region(self) -> None:
        if self.region_id is not None:
            self.find_region(self.region_id)

    def evaluate_variables(self) -> None:
        """This step's values of the equal-style components (they may invoke computes, so
        between the clearing and re-adding of the computes' steps)."""
        system = self.system
        virial_steps.clearstep_compute(system)
        for k, name in self.variables.items():
            if k not in self.atom_components:
                self.values[k] = self.lmp.variables.evaluate(name)
        virial_steps.addstep_compute(system, system.ntimestep + 1)

    def selected(self) -> np.ndarray:
        """Which atoms the force acts on this step: the group's, inside the region if any."""
        a = self.system.atoms
        chosen = (a.mask & self.groupbit) != 0
        if self.region_id is not None:
            chosen &= self.find_region(self.region_id).inside(a.x)
        return chosen

    def setup(self) -> None:
        self.post_force()
