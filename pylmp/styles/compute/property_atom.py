"""compute ID group property/atom attr ...: per-atom attributes as a per-atom vector (one
attribute) or array (src/compute_property_atom.cpp); atoms outside the group get 0."""

from __future__ import annotations

import numpy as np

from ...arguments import missing
from ...errors import LammpsError
from ...output.peratom import ATTRIBUTES, OTHER_STYLE_ATTRIBUTES, attribute
from ...registry import style
from .common import LammpsCompute


@style("compute", "property/atom")
class ComputePropertyAtom(LammpsCompute):
    peratom_flag = True

    def settings(self, args):
        if not args:
            raise missing("compute property/atom")
        for name in args:
            if name in ATTRIBUTES:
                continue
            if name in OTHER_STYLE_ATTRIBUTES:
                raise LammpsError(f"Compute property/atom {name} is not available")
            raise LammpsError(f"Invalid keyword {name} for atom style "
                              f"{self.system.atom_style} in compute property/atom command ")
        self.names = list(args)
        self.size_peratom_cols = 0 if len(args) == 1 else len(args)

    def compute_peratom(self) -> np.ndarray:
        system = self.system
        self.invoked_peratom = system.ntimestep
        inside = (system.atoms.mask & self.groupbit) != 0
        columns = []
        for name in self.names:
            col = attribute(system, name).astype(np.float64)
            col[~inside] = 0.0
            columns.append(col)
        if self.size_peratom_cols == 0:
            return columns[0]
        return np.column_stack(columns) if columns[0].size else np.zeros((0, len(columns)))
