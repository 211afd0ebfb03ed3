"""region ID block xlo xhi ylo yhi zlo zhi (src/region_block.cpp): an axis-aligned box, faces
included. Bounds may be INF, EDGE or equal-style variables. Faces 1-6 (open) are xlo, xhi,
ylo, yhi, zlo, zhi; iwall 0-5 likewise."""

from __future__ import annotations

import numpy as np

from ...engine import region_kernels as rk
from ...errors import LammpsError
from ...formatting import fmt
from ...registry import style
from .contacts import (
    BIG_DSQ,
    Contacts,
    Face,
    gather,
    on_rows,
    point_contact,
    point_on_segment,
)
from .geometry import BAD_VALUE, GeometricRegion

NAMES = ("xlo", "xhi", "ylo", "yhi", "zlo", "zhi")
# inward normals of faces 0-5 and, per face, the indices (into lo/hi per dim) of its corners
NORMALS = np.array([[-1.0, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1]])
CORNERS = (
    ((0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)),
    ((1, 0, 0), (1, 0, 1), (1, 1, 1), (1, 1, 0)),
    ((0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)),
    ((0, 1, 0), (1, 1, 0), (1, 1, 1), (0, 1, 1)),
    ((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)),
    ((0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)),
)


@style("region", "block")
class BlockRegion(GeometricRegion):
    nargs = 6
    cmax = 6
    kernel_style = rk.BLOCK

    def __init__(self, lmp, region_id, args):
        super().__init__(lmp, region_id, args)
        for k, name in enumerate(NAMES):
            self.bound(args[k], name, k // 2, k % 2 == 1)
        self.start_shape()
        if not self.varshape:
            for d in range(3):
                lo, hi = getattr(self, NAMES[2 * d]), getattr(self, NAMES[2 * d + 1])
                if lo > hi:
                    raise LammpsError(f"Illegal region block {'xyz'[d]}lo: {fmt(lo)} >= "
                                      f"{'xyz'[d]}hi: {fmt(hi)}")
        self.set_extent(self.lo, self.hi)

    def check_shape(self):
        if self.xlo > self.xhi or self.ylo > self.yhi or self.zlo > self.zhi:
            raise LammpsError(BAD_VALUE)

    def derive(self):
        self.lo = np.array([self.xlo, self.ylo, self.zlo])
        self.hi = np.array([self.xhi, self.yhi, self.zhi])
        bounds = (self.lo, self.hi)
        self.corners = np.array([[[bounds[c[d]][d] for d in range(3)] for c in face]
                                 for face in CORNERS])

    def kernel_shape(self, ints, floats):
        floats[rk.BLOCK_LO:rk.BLOCK_LO + 3] = self.lo
        floats[rk.BLOCK_HI:rk.BLOCK_HI + 3] = self.hi
        floats[rk.BLOCK_CORNERS:rk.BLOCK_CORNERS + 72] = self.corners.ravel()

    def contains(self, x):
        return ((x[:, 0] >= self.xlo) & (x[:, 0] <= self.xhi) & (x[:, 1] >= self.ylo)
                & (x[:, 1] <= self.yhi) & (x[:, 2] >= self.zlo) & (x[:, 2] <= self.zhi))

    def surface_interior(self, x, cutoff):
        n = len(x)
        inside = self.contains(x)
        faces = []
        for k in range(6):
            if self.open_faces[k]:
                continue
            d = k // 2
            delta = x[:, d] - self.lo[d] if k % 2 == 0 else self.hi[d] - x[:, d]
            comp = [0.0, 0.0, 0.0]
            comp[d] = delta if k % 2 == 0 else -delta
            faces.append(Face(inside & (delta < cutoff), delta, *comp, 0.0, k))
        return gather(n, faces)

    def surface_exterior(self, x, cutoff):
        lo, hi = self.lo, self.hi
        far = np.zeros(len(x), dtype=bool)
        strictly_in = np.ones(len(x), dtype=bool)
        for d in range(3):
            far |= (x[:, d] <= lo[d] - cutoff) | (x[:, d] >= hi[d] + cutoff)
            strictly_in &= (x[:, d] > lo[d]) & (x[:, d] < hi[d])
        candidates = ~far & ~strictly_in
        if not candidates.any():
            return Contacts.empty()
        subset = on_rows(self.surface_exterior, x, cutoff, candidates)
        if subset is not None:
            return subset
        if not self.openflag:
            nearest = np.clip(x, lo, hi)
        else:
            nearest = np.zeros_like(x)
            mindist = np.full(len(x), BIG_DSQ)
            for k in range(6):
                if self.open_faces[k]:
                    continue
                dsq, point = self._closest_on_face(k, x)
                better = dsq < mindist
                nearest[better] = point[better]
                mindist[better] = dsq[better]
        found = point_contact(x, nearest, 0.0, 0, candidates)
        return found.take(found.r < np.broadcast_to(cutoff, (len(x),))[found.atom])

    def _closest_on_face(self, k, x):
        """RegBlock::find_closest_point: squared distance and point on face k."""
        corners = self.corners[k]
        normal = NORMALS[k]
        xr = x - corners[0]
        dot = xr @ normal
        xproj = xr - dot[:, None] * normal
        size = self.hi - self.lo
        a, b = [d for d in range(3) if d != k // 2]
        on_face = ((xproj[:, a] > 0) & (xproj[:, a] < size[a]) & (xproj[:, b] > 0)
                   & (xproj[:, b] < size[b]))
        dsq = np.where(on_face, dot * dot, BIG_DSQ)
        point = xproj + corners[0]
        for e in range(4):
            p = point_on_segment(corners[e], corners[(e + 1) % 4], x)
            diff = p - x
            d2 = diff[:, 0] * diff[:, 0] + diff[:, 1] * diff[:, 1] + diff[:, 2] * diff[:, 2]
            better = ~on_face & (d2 < dsq)
            point[better] = p[better]
            dsq = np.where(better, d2, dsq)
        return dsq, point
