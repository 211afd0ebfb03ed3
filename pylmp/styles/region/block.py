"""region ID block xlo xhi ylo yhi zlo zhi: an axis-aligned box, faces included."""

from __future__ import annotations

import numpy as np

from ...errors import LammpsError
from ...formatting import fmt
from ...registry import style
from .geometry import GeometricRegion


@style("region", "block")
class BlockRegion(GeometricRegion):
    nargs = 6

    def __init__(self, lmp, region_id, args):
        super().__init__(lmp, region_id, args)
        values = [self.bound(args[k], k // 2, self.scales[k // 2], k % 2 == 1) for k in range(6)]
        self.xlo, self.xhi, self.ylo, self.yhi, self.zlo, self.zhi = values
        for name, lo, hi in (("x", self.xlo, self.xhi), ("y", self.ylo, self.yhi),
                             ("z", self.zlo, self.zhi)):
            if lo > hi:
                raise LammpsError(
                    f"Illegal region block {name}lo: {fmt(lo)} >= {name}hi: {fmt(hi)}")
        self.lo = np.array(values[0::2])
        self.hi = np.array(values[1::2])
        self.set_extent(self.lo, self.hi)

    def contains(self, x):
        return np.all((x >= self.lo) & (x <= self.hi), axis=1)

    def contains_point(self, x, y, z):
        return (self.xlo <= x <= self.xhi and self.ylo <= y <= self.yhi
                and self.zlo <= z <= self.zhi)
