"""compute ID group property/atom attr ...: per-atom attributes as a per-atom vector (one
attribute) or array (src/compute_property_atom.cpp); atoms outside the group get 0."""

from __future__ import annotations

import numpy as np

from ...arguments import missing
from ...errors import LammpsError
from ...output.peratom import (
    OTHER_STYLE_ATTRIBUTES,
    custom_attribute,
    custom_reference,
    lookup,
)
from ...registry import style
from .common import LammpsCompute


@style("compute", "property/atom")
class ComputePropertyAtom(LammpsCompute):
    peratom_flag = True

    def settings(self, args):
        if not args:
            raise missing("compute property/atom")
        self.readers = []
        for name in args:
            known = lookup(self.system, name)
            if known is not None:
                self.readers.append(known[1])
                continue
            custom = custom_reference(name)
            if custom is not None:
                self.readers.append(self._custom(*custom))
                continue
            if name in OTHER_STYLE_ATTRIBUTES:
                raise LammpsError(f"Compute property/atom {name} is not available")
            raise LammpsError(f"Invalid keyword {name} for atom style "
                              f"{self.system.atom_style_label()} in compute property/atom command ")
        self.names = list(args)
        self.size_peratom_cols = 0 if len(args) == 1 else len(args)

    def _custom(self, integer, array_prefix, name, index):
        """A custom property (ComputePropertyAtom's i_/d_/i2_/d2_ branch): LAMMPS checks its
        existence and shape, not its type."""
        atoms = self.system.atoms
        if name not in atoms.custom:
            raise LammpsError(f"Compute property/atom property {name} does not exist")
        cols = atoms.custom[name][1]
        if array_prefix and index == 0:
            raise LammpsError(f"Compute property/atom custom array {name} is not indexed")
        if (cols > 0) != (index > 0):
            raise LammpsError(f"Inconsistent request for custom property {name}")
        if index > cols:
            # LAMMPS reads past the array's end here; pylmp refuses
            raise LammpsError(f"Compute property/atom custom array {name} is accessed "
                              "out-of-range")
        return custom_attribute(name, index, integer)[1]

    def compute_peratom(self) -> np.ndarray:
        system = self.system
        self.invoked_peratom = system.ntimestep
        inside = (system.atoms.mask & self.groupbit) != 0
        columns = []
        for read in self.readers:
            col = read(system).astype(np.float64)
            col[~inside] = 0.0
            columns.append(col)
        if self.size_peratom_cols == 0:
            return columns[0]
        return np.column_stack(columns) if columns[0].size else np.zeros((0, len(columns)))
