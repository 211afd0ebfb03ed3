"""region ID cone dim c1 c2 radlo radhi lo hi (src/region_cone.cpp): a truncated cone along x,
y or z, surface and end caps included. Every argument may be an equal-style variable; lo/hi
may be INF or EDGE. Faces (open, iwall): 1/0 = lo cap, 2/1 = hi cap, 3/2 = side."""

from __future__ import annotations

import math

import numpy as np

from ...engine import region_kernels as rk
from ...errors import LammpsError
from ...registry import style
from .contacts import (
    BIG_DSQ,
    Contacts,
    Face,
    closest,
    gather,
    on_rows,
    point_contact,
    point_on_segment,
)
from .cylinder import axial_frame
from .geometry import BAD_VALUE, GeometricRegion


@style("region", "cone")
class ConeRegion(GeometricRegion):
    nargs = 7
    cmax = 3
    max_open_face = 3
    kernel_style = rk.CONE

    def __init__(self, lmp, region_id, args):
        super().__init__(lmp, region_id, args)
        axial_frame(self, args)
        a, d1, d2 = self.dims
        self.param(args[3], "radiuslo", self.scales[d1])
        self.param(args[4], "radiushi", self.scales[d1])
        self.bound(args[5], "lo", a, False)
        self.bound(args[6], "hi", a, True)
        self.start_shape()
        if self.radiuslo < 0.0:
            raise LammpsError("Illegal lower radius in region cone command")
        if self.radiushi < 0.0:
            raise LammpsError("Illegal upper radius in region cone command")
        if self.radiuslo == 0.0 and self.radiushi == 0.0:
            raise LammpsError("Illegal radius in region cone command")
        if self.hi <= self.lo:
            raise LammpsError("Illegal cone length in region cone command")
        lo, hi = [0.0] * 3, [0.0] * 3
        lo[a], hi[a] = self.lo, self.hi
        lo[d1], hi[d1] = self.c1 - self.maxradius, self.c1 + self.maxradius
        lo[d2], hi[d2] = self.c2 - self.maxradius, self.c2 + self.maxradius
        self.set_extent(lo, hi)

    def check_shape(self):
        if self.radiuslo < 0.0 or self.radiushi < 0.0 or (
                self.radiuslo == 0.0 and self.radiushi == 0.0):
            raise LammpsError(BAD_VALUE)

    def derive(self):
        self.maxradius = max(self.radiuslo, self.radiushi)

    def kernel_shape(self, ints, floats):
        ints[rk.AXIS:rk.AXIS + 3] = self.dims
        # LAMMPS's y-axis cone puts the end caps' delta in z (see surface_interior)
        ints[rk.CAP_DIM] = 2 if self.axis == "y" else self.dims[0]
        length, rise = self.hi - self.lo, self.radiushi - self.radiuslo
        floats[rk.PARAMS:rk.PARAMS + 8] = (self.c1, self.c2, self.radiuslo, self.radiushi,
                                           self.lo, self.hi, self.maxradius,
                                           length / math.sqrt(length * length + rise * rise))

    def _radius_at(self, z):
        return self.radiuslo + (z - self.lo) * (self.radiushi - self.radiuslo) / (self.hi - self.lo)

    def _radial(self, x):
        a, d1, d2 = self.dims
        del1 = x[:, d1] - self.c1
        del2 = x[:, d2] - self.c2
        return x[:, a], del1, del2, np.sqrt(del1 * del1 + del2 * del2)

    def _ring_point(self, del1, del2, r, radius, z):
        """Points at distance ``radius`` from the axis, in the half-plane of (del1, del2), at
        axial coordinate z (rows)."""
        a, d1, d2 = self.dims
        out = np.empty((len(r), 3))
        with np.errstate(invalid="ignore", divide="ignore"):
            out[:, d1] = self.c1 + del1 * radius / r
            out[:, d2] = self.c2 + del2 * radius / r
        out[:, a] = z
        return out

    def contains(self, x):
        z, _, _, r = self._radial(x)
        return (r <= self._radius_at(z)) & (z >= self.lo) & (z <= self.hi)

    def surface_interior(self, x, cutoff):
        z, del1, del2, r = self._radial(x)
        a = self.dims[0]
        inside = ~((r > self._radius_at(z)) | (z < self.lo) | (z > self.hi))
        faces = []
        if not self.open_faces[2]:
            surflo = self._ring_point(del1, del2, r, self.radiuslo, self.lo)
            surfhi = self._ring_point(del1, del2, r, self.radiushi, self.hi)
            xs = point_on_segment(surflo, surfhi, x)
            d = x - xs
            delta = np.sqrt(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2])
            faces.append(Face(inside & (r > 0.0) & (delta < cutoff), delta, d[:, 0], d[:, 1],
                              d[:, 2], -2.0 * self._radius_at(xs[:, a]), 2))
        # LAMMPS's y-axis cone puts the end caps' delta in z (region_cone.cpp); kept for parity
        cap_dim = 2 if self.axis == "y" else a
        for face, delta, sign in ((0, z - self.lo, 1.0), (1, self.hi - z, -1.0)):
            if self.open_faces[face]:
                continue
            comp = [0.0, 0.0, 0.0]
            comp[cap_dim] = sign * delta
            faces.append(Face(inside & (delta < cutoff), delta, *comp, 0.0, face))
        return gather(len(x), faces)

    def surface_exterior(self, x, cutoff):
        z, del1, del2, r = self._radial(x)
        candidates = ~((r >= self.maxradius + cutoff) | (z <= self.lo - cutoff)
                       | (z >= self.hi + cutoff))
        candidates &= ~((r < self._radius_at(z)) & (z > self.lo) & (z < self.hi))
        if not candidates.any():
            return Contacts.empty()
        subset = on_rows(self.surface_exterior, x, cutoff, candidates)
        if subset is not None:
            return subset
        corner1 = self._ring_point(del1, del2, r, self.radiuslo, self.lo)
        corner2 = self._ring_point(del1, del2, r, self.radiushi, self.hi)
        axis_lo = self._ring_point(del1, del2, r, 0.0, self.lo)
        axis_hi = self._ring_point(del1, del2, r, 0.0, self.hi)
        a, d1, d2 = self.dims
        axis_lo[:, d1] = axis_hi[:, d1] = self.c1
        axis_lo[:, d2] = axis_hi[:, d2] = self.c2
        nearest = np.zeros_like(x)
        dsq = np.full(len(x), BIG_DSQ)
        # LAMMPS's curvature of the contact: -2 R at the nearest point of the side (negative
        # although the side is convex from outside), 0 when an end cap is nearer
        crad = np.zeros(len(x))
        for face, (p, q) in ((2, (corner1, corner2)), (0, (corner1, axis_lo)),
                             (1, (corner2, axis_hi))):
            if not self.open_faces[face]:
                before = dsq.copy()
                closest(x, point_on_segment(p, q, x), nearest, dsq)
                if face == 2:
                    crad = -2.0 * self._radius_at(nearest[:, a])
                else:
                    crad = np.where(dsq < before, 0.0, crad)
        found = point_contact(x, nearest, crad, 0, candidates)
        with np.errstate(invalid="ignore"):
            return found.take(found.r < np.broadcast_to(cutoff, (len(x),))[found.atom])
