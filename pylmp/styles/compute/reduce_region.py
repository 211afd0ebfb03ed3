"""compute ID group reduce/region region-ID mode input ... (src/compute_reduce_region.cpp):
compute reduce over the atoms of the group that are also inside the region, the region
tested at each evaluation (a moving region follows its motion)."""

from __future__ import annotations

import numpy as np

from ...engine import sums
from ...errors import LammpsError
from ...registry import style
from .reduce import ComputeReduce


@style("compute", "reduce/region")
class ComputeReduceRegion(ComputeReduce):
    def __init__(self, lmp, compute_id, group, args):
        if not args:
            raise LammpsError("Illegal compute reduce/region command: missing argument(s)")
        self.region_id = args[0]
        if self.region_id not in lmp.system.regions:
            raise LammpsError(f"Region {self.region_id} for compute reduce/region does "
                              "not exist")
        super().__init__(lmp, compute_id, group, args[1:])

    def init(self) -> None:
        super().init()
        if self.region_id not in self.system.regions:
            raise LammpsError(f"Region {self.region_id} for compute reduce/region does "
                              "not exist")

    def _mask(self) -> np.ndarray:
        """The atoms' masks with those outside the region cleared."""
        atoms = self.system.atoms
        inside = np.asarray(self.system.regions[self.region_id].inside(atoms.x), dtype=bool)
        return np.where(inside, atoms.mask, 0).astype(atoms.mask.dtype)

    def _one(self, m: int) -> tuple[float, int]:
        if self.local_inputs:   # local rows belong to no atom: no region test
            return super()._one(m)
        return sums.combine(self._column(self.inputs[m]), self._mask(), self.groupbit,
                            self.mode)

    def _count(self, m: int = 0) -> int:
        if self.local_inputs:
            return super()._count(m)
        return sums.count_group(self._mask(), self.groupbit)
