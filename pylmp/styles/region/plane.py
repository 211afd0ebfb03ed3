"""region ID plane px py pz nx ny nz: the half-space on the normal's side of the plane (the
plane itself included); it has no bounding box."""

from __future__ import annotations

import math

from ...errors import LammpsError
from ...formatting import fmt
from ...numeric import numeric
from ...registry import style
from .geometry import GeometricRegion


@style("region", "plane")
class PlaneRegion(GeometricRegion):
    nargs = 6

    def __init__(self, lmp, region_id, args):
        super().__init__(lmp, region_id, args)
        self.xp = self.xscale * numeric(args[0])
        self.yp = self.yscale * numeric(args[1])
        self.zp = self.zscale * numeric(args[2])
        n = [self.scales[d] * numeric(args[3 + d]) for d in range(3)]
        rsq = n[0] * n[0] + n[1] * n[1] + n[2] * n[2]
        if rsq == 0.0:
            raise LammpsError(
                f"Illegal region plane normal vector: {fmt(n[0])} {fmt(n[1])} {fmt(n[2])}")
        self.normal = [c / math.sqrt(rsq) for c in n]

    def contains(self, x):
        n = self.normal
        dot = (x[:, 0] - self.xp) * n[0] + (x[:, 1] - self.yp) * n[1] + (x[:, 2] - self.zp) * n[2]
        return dot >= 0.0

    def contains_point(self, x, y, z):
        n = self.normal
        return (x - self.xp) * n[0] + (y - self.yp) * n[1] + (z - self.zp) * n[2] >= 0.0
