"""region ID cylinder dim c1 c2 radius lo hi (src/region_cylinder.cpp): a right circular
cylinder along x, y or z, side and end caps included. c1, c2 and radius may be equal-style
variables; lo/hi may be INF or EDGE. Faces (open, iwall): 1/0 = lo cap, 2/1 = hi cap,
3/2 = side."""

from __future__ import annotations

import numpy as np

from ...engine import region_kernels as rk
from ...errors import LammpsError
from ...formatting import fmt
from ...registry import style
from .contacts import BIG_DSQ, Contacts, Face, gather, on_rows, point_contact
from .geometry import GeometricRegion, GrowingRadius

# the axis's index and the two transverse coordinates c1, c2 refer to
AXES = {"x": (0, 1, 2), "y": (1, 0, 2), "z": (2, 0, 1)}


def axial_frame(region, args):
    """Axis, c1, c2 (scaled by their dimensions) and the dims tuple of cylinder and cone."""
    if args[0] not in AXES:
        raise LammpsError(f"Illegal region {region.style_name} axis: {args[0]}")
    region.axis = args[0]
    region.dims = AXES[args[0]]
    _, d1, d2 = region.dims
    region.param(args[1], "c1", region.scales[d1])
    region.param(args[2], "c2", region.scales[d2])


@style("region", "cylinder")
class CylinderRegion(GrowingRadius, GeometricRegion):
    nargs = 6
    cmax = 3
    max_open_face = 3
    kernel_style = rk.CYLINDER

    def __init__(self, lmp, region_id, args):
        super().__init__(lmp, region_id, args)
        axial_frame(self, args)
        a, d1, _ = self.dims
        self.param(args[3], "radius", self.scales[d1])
        self.bound(args[4], "lo", a, False, variables=False)
        self.bound(args[5], "hi", a, True, variables=False)
        self.start_shape()
        if self.radius <= 0.0:
            raise LammpsError(f"Illegal radius {fmt(self.radius)} in region cylinder command")
        lo, hi = [0.0] * 3, [0.0] * 3
        lo[a], hi[a] = self.lo, self.hi
        lo[d1], hi[d1] = self.c1 - self.radius, self.c1 + self.radius
        lo[self.dims[2]], hi[self.dims[2]] = self.c2 - self.radius, self.c2 + self.radius
        self.set_extent(lo, hi)
        self.rprev = self.radius
        self.xcenter = np.zeros(3)

    def kernel_shape(self, ints, floats):
        ints[rk.AXIS:rk.AXIS + 3] = self.dims
        floats[rk.PARAMS:rk.PARAMS + 5] = (self.c1, self.c2, self.radius, self.lo, self.hi)

    def _radial(self, x):
        a, d1, d2 = self.dims
        del1 = x[:, d1] - self.c1
        del2 = x[:, d2] - self.c2
        return x[:, a], del1, del2, np.sqrt(del1 * del1 + del2 * del2)

    def _vector(self, along, c1, c2):
        """Components (x, y, z) from an axial and two transverse parts."""
        a, d1, d2 = self.dims
        out = [0.0, 0.0, 0.0]
        out[a], out[d1], out[d2] = along, c1, c2
        return out

    def contains(self, x):
        z, _, _, r = self._radial(x)
        return (r <= self.radius) & (z >= self.lo) & (z <= self.hi)

    def surface_interior(self, x, cutoff):
        z, del1, del2, r = self._radial(x)
        inside = ~((r > self.radius) | (z < self.lo) | (z > self.hi))
        faces = []
        if not self.open_faces[2]:
            delta = self.radius - r
            with np.errstate(invalid="ignore", divide="ignore"):
                scale = 1.0 - self.radius / r
            faces.append(Face(inside & (delta < cutoff) & (r > 0.0), delta,
                              *self._vector(0.0, del1 * scale, del2 * scale),
                              -2.0 * self.radius, 2, True))
        if not self.open_faces[0]:
            delta = z - self.lo
            faces.append(Face(inside & (delta < cutoff), delta, *self._vector(delta, 0.0, 0.0),
                              0.0, 0))
        if not self.open_faces[1]:
            delta = self.hi - z
            faces.append(Face(inside & (delta < cutoff), delta,
                              *self._vector(-delta, 0.0, 0.0), 0.0, 1))
        return gather(len(x), faces)

    def surface_exterior(self, x, cutoff):
        z, del1, del2, r = self._radial(x)
        R, lo, hi = self.radius, self.lo, self.hi
        candidates = ~((r >= R + cutoff) | (z <= lo - cutoff) | (z >= hi + cutoff))
        candidates &= ~((r < R) & (z > lo) & (z < hi))
        if not candidates.any():
            return Contacts.empty()
        subset = on_rows(self.surface_exterior, x, cutoff, candidates)
        if subset is not None:
            return subset
        a, d1, d2 = self.dims
        with np.errstate(invalid="ignore", divide="ignore"):
            rim1 = self.c1 + del1 * R / r
            rim2 = self.c2 + del2 * R / r
        nearest = np.full_like(x, np.nan)    # NaN: no closed face found, no contact
        if not self.openflag:
            nearest[:, d1] = np.where(r > R, rim1, x[:, d1])
            nearest[:, d2] = np.where(r > R, rim2, x[:, d2])
            nearest[:, a] = np.clip(z, lo, hi)
        else:
            # the nearest of the closed faces: side, lo cap, hi cap (first wins a tie)
            dr = r - R
            dr2 = dr * dr
            best = np.full(len(x), BIG_DSQ)
            inner = r < R
            if not self.open_faces[2]:
                dz = np.where(z < lo, lo - z, np.where(z > hi, z - hi, 0.0))
                best = dr2 + dz * dz
                nearest[:, a] = np.clip(z, lo, hi)
                nearest[:, d1] = rim1
                nearest[:, d2] = rim2
            for face, cap in ((0, lo), (1, hi)):
                if self.open_faces[face]:
                    continue
                dz = cap - z
                dsq = np.where(inner, dz * dz, dr2 + dz * dz)
                better = dsq < best
                if self.open_faces[2]:
                    # LAMMPS takes a cap's rim point from the (open, so never computed) side:
                    # its contact is garbage there; observed: none
                    better &= inner
                nearest[better, a] = cap
                nearest[better, d1] = np.where(inner, x[:, d1], rim1)[better]
                nearest[better, d2] = np.where(inner, x[:, d2], rim2)[better]
                best = np.where(better, dsq, best)
        # curvature 2R (convex) only from the curved side of a cylinder without open faces;
        # a cap's contact, and any contact of one with open faces, counts as flat (LAMMPS's
        # crad and varflag)
        curved = (r > R) if not self.openflag else np.zeros(len(x), dtype=bool)
        found = point_contact(x, nearest, np.where(curved, 2.0 * R, 0.0), 0, candidates)
        found.varflag = curved[found.atom]
        return found.take(found.r < np.broadcast_to(cutoff, (len(x),))[found.atom])

    def centre(self):
        return self._vector(0.0, self.c1, self.c2)

    @property
    def axis_dim(self):
        return self.dims[0]
