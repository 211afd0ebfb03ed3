"""region ID plane px py pz nx ny nz (src/region_plane.cpp): the half-space on the normal's
side of the plane, the plane itself included; no bounding box. The point's coordinates may be
equal-style variables, the normal's three components all or none."""

from __future__ import annotations

import math

from ...engine import region_kernels as rk
from ...errors import LammpsError
from ...formatting import fmt
from ...registry import style
from .contacts import Face, gather
from .geometry import GeometricRegion


@style("region", "plane")
class PlaneRegion(GeometricRegion):
    nargs = 6
    kernel_style = rk.PLANE

    def __init__(self, lmp, region_id, args):
        super().__init__(lmp, region_id, args)
        for d, attr in enumerate(("xp", "yp", "zp")):
            self.param(args[d], attr, self.scales[d])
        variable = [w.startswith("v_") for w in args[3:6]]
        if any(variable) and not all(variable):
            raise LammpsError("The components of the normal vector should be either all "
                              "variables or all constants")
        for d, attr in enumerate(("nx", "ny", "nz")):
            self.param(args[3 + d], attr, self.scales[d])
        self.start_shape()
        rsq = self.nx * self.nx + self.ny * self.ny + self.nz * self.nz
        if rsq == 0.0:
            raise LammpsError(f"Illegal region plane normal vector: {fmt(self.nx)} "
                              f"{fmt(self.ny)} {fmt(self.nz)}")
        self.bboxflag = False

    def derive(self):
        length = math.sqrt(self.nx * self.nx + self.ny * self.ny + self.nz * self.nz)
        self.normal = [self.nx / length, self.ny / length, self.nz / length] if length else \
            [self.nx, self.ny, self.nz]

    def kernel_shape(self, ints, floats):
        floats[rk.PARAMS:rk.PARAMS + 6] = (self.xp, self.yp, self.zp, *self.normal)

    def _dot(self, x):
        n = self.normal
        return (x[:, 0] - self.xp) * n[0] + (x[:, 1] - self.yp) * n[1] + (x[:, 2] - self.zp) * n[2]

    def contains(self, x):
        return self._dot(x) >= 0.0

    def surface_interior(self, x, cutoff):
        dot = self._dot(x)
        n = self.normal
        return gather(len(x), [Face((dot < cutoff) & (dot >= 0.0), dot, dot * n[0], dot * n[1],
                                    dot * n[2], 0.0, 0)])

    def surface_exterior(self, x, cutoff):
        dot = -self._dot(x)
        n = self.normal
        return gather(len(x), [Face((dot < cutoff) & (dot >= 0.0), dot, -dot * n[0],
                                    -dot * n[1], -dot * n[2], 0.0, 0)])
