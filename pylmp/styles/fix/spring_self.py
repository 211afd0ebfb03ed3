"""fix spring/self K [xyz|xy|xz|yz|x|y|z]: tie each atom of the group to where it was when the
fix was defined (its unwrapped position) with a spring of stiffness K, along the chosen
dimensions (src/fix_spring_self.cpp, 22 Jul 2025). K may be an equal-style variable
(evaluated every step; negative values are an error) or an atom-style one (a stiffness per
atom). The scalar is the springs' energy, part of thermo pe with ``fix_modify energy yes``.
The tether points are per-atom data that follow the atoms and are kept in restart files."""

from __future__ import annotations

import numpy as np

from ... import domain, virial_steps
from ...engine.body_forces import tether_force
from ...errors import LammpsError
from ...formatting import fmt
from ...numeric import numeric
from ...registry import style
from .potential import PotentialFix

DIMS = {"xyz": (1, 1, 1), "xy": (1, 1, 0), "xz": (1, 0, 1), "yz": (0, 1, 1),
        "x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}


@style("fix", "spring/self")
class FixSpringSelf(PotentialFix):
    stores_per_atom = True

    def settings(self, args):
        if not 1 <= len(args) <= 2:
            raise LammpsError("Illegal fix spring/self command")
        self.kvar = args[0][2:] if args[0].startswith("v_") else None
        self.k = 0.0
        if self.kvar is None:
            self.k = numeric(args[0])
            if self.k <= 0.0:
                raise LammpsError("Illegal force constant for fix spring/self command")
        if len(args) == 2 and args[1] not in DIMS:
            raise LammpsError("Illegal fix spring/self command")
        self.dims = np.array(DIMS[args[1] if len(args) == 2 else "xyz"], dtype=np.bool_)
        system = self.system
        a = system.atoms
        self.column = a.extra_name(f"spring/self {self.id}")
        original = a.add_extra(self.column, np.float64, 3)
        n = a.n
        inside = (a.mask[:n] & self.groupbit) != 0
        original[:] = 0.0
        x, image, prd = domain.unwrap_operands(system)
        original[inside] = (x + image * prd)[inside]
        self.espring = 0.0
        self.kstyle = "constant"

    def _original(self) -> np.ndarray:
        a = self.system.atoms
        return a.extra[self.column][: a.n]

    def init(self) -> None:
        if self.kvar is not None:
            self.kstyle = self.variable_style(
                self.kvar, f"Variable {self.kvar} for fix spring/self does not exist",
                f"Variable {self.kvar} for fix spring/self is invalid style")

    def setup(self) -> None:
        self.post_force()

    def post_force(self) -> None:
        system = self.system
        a = system.atoms
        n = a.n
        kper = np.zeros(0)
        if self.kstyle != "constant":
            variables = self.lmp.variables
            virial_steps.clearstep_compute(system)
            if self.kstyle == "equal":
                self.k = variables.evaluate(self.kvar)
                if self.k < 0.0:
                    raise LammpsError(f"Evaluation of {self.kvar} gave bad value "
                                      f"{fmt(self.k)} for fix spring/self")
            else:
                kper = np.asarray(variables.compute_atom(self.kvar, self.groupbit),
                                  dtype=np.float64)
            virial_steps.addstep_compute(system, system.ntimestep + 1)
        selected = (a.mask[:n] & self.groupbit) != 0
        x, image, prd = domain.unwrap_operands(system)
        self.espring = tether_force(x, image, prd, a.f[:n], selected,
                                    self._original(), self.k, kper, self.kstyle == "atom",
                                    self.dims)

    def compute_scalar(self) -> float:
        return self.espring

    def restart_peratom_values(self) -> np.ndarray:
        return self._original().copy()

    def restart_peratom_restore(self, stored: np.ndarray) -> None:
        self._original()[:] = stored

    def unfix(self) -> None:
        self.system.atoms.extra.pop(self.column, None)
