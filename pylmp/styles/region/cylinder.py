"""region ID cylinder dim c1 c2 radius lo hi: a right circular cylinder along x, y or z,
surface and end caps included."""

from __future__ import annotations

import math

import numpy as np

from ...errors import LammpsError
from ...formatting import fmt
from ...numeric import numeric
from ...registry import style
from .geometry import GeometricRegion

# the axis's index and the two transverse coordinates c1, c2 refer to
AXES = {"x": (0, 1, 2), "y": (1, 0, 2), "z": (2, 0, 1)}


@style("region", "cylinder")
class CylinderRegion(GeometricRegion):
    nargs = 6

    def __init__(self, lmp, region_id, args):
        super().__init__(lmp, region_id, args)
        if args[0] not in AXES:
            raise LammpsError(f"Illegal region cylinder axis: {args[0]}")
        self.axis = args[0]
        a, d1, d2 = AXES[self.axis]
        self.dims = (a, d1, d2)
        self.c1 = self.scales[d1] * numeric(args[1])
        self.c2 = self.scales[d2] * numeric(args[2])
        self.radius = numeric(args[3]) * self.scales[d1]
        self.lo = self.bound(args[4], a, self.scales[a], False)
        self.hi = self.bound(args[5], a, self.scales[a], True)
        if self.radius <= 0.0:
            raise LammpsError(f"Illegal radius {fmt(self.radius)} in region cylinder command")
        lo, hi = [0.0] * 3, [0.0] * 3
        lo[a], hi[a] = self.lo, self.hi
        lo[d1], hi[d1] = self.c1 - self.radius, self.c1 + self.radius
        lo[d2], hi[d2] = self.c2 - self.radius, self.c2 + self.radius
        self.set_extent(lo, hi)

    def contains(self, x):
        a, d1, d2 = self.dims
        del1 = x[:, d1] - self.c1
        del2 = x[:, d2] - self.c2
        dist = np.sqrt(del1 * del1 + del2 * del2)
        return (dist <= self.radius) & (x[:, a] >= self.lo) & (x[:, a] <= self.hi)

    def contains_point(self, x, y, z):
        a, d1, d2 = self.dims
        p = (x, y, z)
        del1, del2 = p[d1] - self.c1, p[d2] - self.c2
        return (math.sqrt(del1 * del1 + del2 * del2) <= self.radius
                and self.lo <= p[a] <= self.hi)
