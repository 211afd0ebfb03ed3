"""region ID sphere x y z radius (src/region_sphere.cpp): a ball, surface included. Centre and
radius may be equal-style variables (a varying radius moves the surface: varflag contacts)."""

from __future__ import annotations

import numpy as np

from ...engine import region_kernels as rk
from ...errors import LammpsError
from ...formatting import fmt
from ...registry import style
from .contacts import Face, gather
from .geometry import GeometricRegion, GrowingRadius


@style("region", "sphere")
class SphereRegion(GrowingRadius, GeometricRegion):
    nargs = 4
    kernel_style = rk.SPHERE

    def __init__(self, lmp, region_id, args):
        super().__init__(lmp, region_id, args)
        self.param(args[0], "xc", self.xscale)
        self.param(args[1], "yc", self.yscale)
        self.param(args[2], "zc", self.zscale)
        self.param(args[3], "radius", self.xscale)
        self.start_shape()
        if self.radius < 0.0:
            raise LammpsError(f"Illegal region sphere radius: {fmt(self.radius)}")
        r = self.radius
        self.set_extent((self.xc - r, self.yc - r, self.zc - r),
                        (self.xc + r, self.yc + r, self.zc + r))
        self.rprev = self.radius
        self.xcenter = np.zeros(3)

    def kernel_shape(self, ints, floats):
        floats[rk.PARAMS:rk.PARAMS + 4] = (self.xc, self.yc, self.zc, self.radius)

    def _offsets(self, x):
        dx = x[:, 0] - self.xc
        dy = x[:, 1] - self.yc
        dz = x[:, 2] - self.zc
        return dx, dy, dz, np.sqrt(dx * dx + dy * dy + dz * dz)

    def contains(self, x):
        return self._offsets(x)[3] <= self.radius

    def surface_interior(self, x, cutoff):
        dx, dy, dz, r = self._offsets(x)
        delta = self.radius - r
        keep = ~((r > self.radius) | (r == 0.0)) & (delta < cutoff)
        with np.errstate(invalid="ignore", divide="ignore"):
            scale = 1.0 - self.radius / r
        return gather(len(x), [Face(keep, delta, dx * scale, dy * scale, dz * scale,
                                    -self.radius, 0, True)])

    def surface_exterior(self, x, cutoff):
        dx, dy, dz, r = self._offsets(x)
        delta = r - self.radius
        keep = ~(r < self.radius) & (delta < cutoff)
        with np.errstate(invalid="ignore", divide="ignore"):
            scale = 1.0 - self.radius / r
        return gather(len(x), [Face(keep, delta, dx * scale, dy * scale, dz * scale,
                                    self.radius, 0, True)])

    def centre(self):
        return (self.xc, self.yc, self.zc)
