"""region ID sphere x y z radius: a ball, surface included."""

from __future__ import annotations

import math

import numpy as np

from ...errors import LammpsError
from ...formatting import fmt
from ...numeric import numeric
from ...registry import style
from .geometry import GeometricRegion


@style("region", "sphere")
class SphereRegion(GeometricRegion):
    nargs = 4

    def __init__(self, lmp, region_id, args):
        super().__init__(lmp, region_id, args)
        self.xc = self.xscale * numeric(args[0])
        self.yc = self.yscale * numeric(args[1])
        self.zc = self.zscale * numeric(args[2])
        self.radius = self.xscale * numeric(args[3])
        if self.radius < 0.0:
            raise LammpsError(f"Illegal region sphere radius: {fmt(self.radius)}")
        r = self.radius
        self.set_extent((self.xc - r, self.yc - r, self.zc - r),
                        (self.xc + r, self.yc + r, self.zc + r))

    def contains(self, x):
        dx = x[:, 0] - self.xc
        dy = x[:, 1] - self.yc
        dz = x[:, 2] - self.zc
        return np.sqrt(dx * dx + dy * dy + dz * dz) <= self.radius

    def contains_point(self, x, y, z):
        dx, dy, dz = x - self.xc, y - self.yc, z - self.zc
        return math.sqrt(dx * dx + dy * dy + dz * dz) <= self.radius
