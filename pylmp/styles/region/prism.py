"""region ID prism xlo xhi ylo yhi zlo zhi xy xz yz (src/region_prism.cpp): a parallelepiped
(a triclinic box), faces included. Every argument may be an equal-style variable; the bounds
may be INF or EDGE. Open faces 1-6 are the faces that are xlo, xhi, ylo, yhi, zlo, zhi when
untilted; iwall numbers faces LAMMPS's internal way: 0/1 = z lo/hi, 2/3 = y lo/hi,
4/5 = x lo/hi."""

from __future__ import annotations

import numpy as np

from ...engine import region_kernels as rk
from ...errors import LammpsError
from ...formatting import fmt
from ...registry import style
from .block import NAMES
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
from .geometry import BIG, GeometricRegion

# the three corners of the two triangles of each face (inward by the right-hand rule)
TRIANGLES = ((0, 1, 3), (0, 3, 2), (4, 7, 5), (4, 6, 7), (0, 4, 5), (0, 5, 1), (2, 7, 6),
             (2, 3, 7), (2, 6, 4), (2, 4, 0), (1, 5, 7), (1, 7, 3))
# user face k (xlo, xhi, ylo, yhi, zlo, zhi) is internal face OPEN_MAP[k]
OPEN_MAP = (4, 5, 2, 3, 0, 1)


def _cross(u, v):
    return np.array([u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                     u[0] * v[1] - u[1] * v[0]])


def _dot_rows(a, b):
    return a[:, 0] * b[..., 0] + a[:, 1] * b[..., 1] + a[:, 2] * b[..., 2]


@style("region", "prism")
class PrismRegion(GeometricRegion):
    nargs = 9
    cmax = 6
    kernel_style = rk.PRISM

    def __init__(self, lmp, region_id, args):
        super().__init__(lmp, region_id, args)
        for k, name in enumerate(NAMES):
            self.bound(args[k], name, k // 2, k % 2 == 1)
        self.param(args[6], "xy", self.xscale)
        self.param(args[7], "xz", self.xscale)
        self.param(args[8], "yz", self.yscale)
        user_open = list(self.open_faces)
        self.open_faces = [user_open[OPEN_MAP.index(i)] for i in range(6)]
        self.start_shape()
        for d in range(3):
            lo, hi = getattr(self, NAMES[2 * d]), getattr(self, NAMES[2 * d + 1])
            if lo >= hi:
                raise LammpsError(f"Illegal region prism {'xyz'[d]}lo: {fmt(lo)} >= "
                                  f"{'xyz'[d]}hi: {fmt(hi)}")
        for tilt, dims in (("xy", "xy"), ("xz", "xz"), ("yz", "yz")):
            for d in dims:
                i = "xyz".index(d)
                if getattr(self, tilt) != 0.0 and getattr(self, NAMES[2 * i]) == -BIG \
                        and getattr(self, NAMES[2 * i + 1]) == BIG:
                    raise LammpsError(f"Illegal region prism non-zero {tilt} tilt with "
                                      f"infinite {d} size")
        xlo = min(self.xlo, self.xlo + self.xy)
        xlo = min(xlo, xlo + self.xz)
        xhi = max(self.xhi, self.xhi + self.xy)
        xhi = max(xhi, xhi + self.xz)
        self.set_extent((xlo, min(self.ylo, self.ylo + self.yz), self.zlo),
                        (xhi, max(self.yhi, self.yhi + self.yz), self.zhi))

    def box_parameters(self):
        """create_box on a prism: its lower and upper bounds and its tilts (xy, xz, yz)."""
        lo = np.array([self.xlo, self.ylo, self.zlo], dtype=np.float64)
        hi = np.array([self.xhi, self.yhi, self.zhi], dtype=np.float64)
        return lo, hi, (float(self.xy), float(self.xz), float(self.yz))

    def derive(self):
        # numpy scalars: a flat prism (rejected after this) divides to inf, not an exception
        h00, h01, h02 = np.float64(self.xhi - self.xlo), self.xy, self.xz
        h11, h12, h22 = np.float64(self.yhi - self.ylo), self.yz, np.float64(self.zhi - self.zlo)
        with np.errstate(divide="ignore", invalid="ignore"):
            self.hinv = tuple(float(v) for v in (
                1.0 / h00, -h01 / (h00 * h11), (h01 * h12 - h02 * h11) / (h00 * h11 * h22),
                1.0 / h11, -h12 / (h11 * h22), 1.0 / h22))
        a = np.array([h00, 0.0, 0.0])
        b = np.array([self.xy, h11, 0.0])
        c = np.array([self.xz, self.yz, h22])
        c0 = np.array([self.xlo, self.ylo, self.zlo])
        self.corners = np.array([c0, c0 + a, c0 + b, c0 + a + b, c0 + c, c0 + a + c,
                                 c0 + b + c, c0 + a + b + c])
        self.clo, self.chi = self.corners[0], self.corners[7]
        faces = [_cross(a, b), _cross(b, a), _cross(c, a), _cross(a, c), _cross(b, c),
                 _cross(c, b)]
        with np.errstate(divide="ignore", invalid="ignore"):
            self.face = np.array([f / np.sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2])
                                  for f in faces])

    def kernel_shape(self, ints, floats):
        floats[rk.PRISM_LO:rk.PRISM_LO + 3] = (self.xlo, self.ylo, self.zlo)
        floats[rk.PRISM_HINV:rk.PRISM_HINV + 6] = self.hinv
        floats[rk.PRISM_CORNERS:rk.PRISM_CORNERS + 24] = self.corners.ravel()
        floats[rk.PRISM_FACE:rk.PRISM_FACE + 18] = self.face.ravel()

    def contains(self, x):
        i00, i01, i02, i11, i12, i22 = self.hinv
        dx, dy, dz = x[:, 0] - self.xlo, x[:, 1] - self.ylo, x[:, 2] - self.zlo
        a = i00 * dx + i01 * dy + i02 * dz
        b = i11 * dy + i12 * dz
        c = i22 * dz
        return (a >= 0.0) & (a <= 1.0) & (b >= 0.0) & (b <= 1.0) & (c >= 0.0) & (c <= 1.0)

    def _face_dots(self, x):
        """Signed distance to each face plane, positive inside: (n, 6)."""
        out = np.empty((len(x), 6))
        for i in range(6):
            corner = self.chi if i % 2 else self.clo
            f = self.face[i]
            out[:, i] = ((x[:, 0] - corner[0]) * f[0] + (x[:, 1] - corner[1]) * f[1]
                         + (x[:, 2] - corner[2]) * f[2])
        return out

    def surface_interior(self, x, cutoff):
        dots = self._face_dots(x)
        inside = ~(dots < 0.0).any(axis=1)
        faces = []
        for i in range(6):
            if self.open_faces[i]:
                continue
            dot, f = dots[:, i], self.face[i]
            faces.append(Face(inside & (dot < cutoff), dot, dot * f[0], dot * f[1], dot * f[2],
                              0.0, i))
        return gather(len(x), faces)

    def surface_exterior(self, x, cutoff):
        dots = self._face_dots(x)
        far = (dots <= -np.broadcast_to(cutoff, (len(x),))[:, None]).any(axis=1)
        strictly_in = (dots > 0.0).all(axis=1)
        candidates = ~far & ~strictly_in
        if not candidates.any():
            return Contacts.empty()
        subset = on_rows(self.surface_exterior, x, cutoff, candidates)
        if subset is not None:
            return subset
        nearest = self._find_nearest(x)
        found = point_contact(x, nearest, 0.0, 0, candidates)
        return found.take(found.r < np.broadcast_to(cutoff, (len(x),))[found.atom])

    def _find_nearest(self, x):
        """RegPrism::find_nearest: over the triangles of the closed faces, the projection of x
        if it falls in the triangle, else the nearest point of its edges."""
        nearest = np.zeros_like(x)
        dsq = np.full(len(x), BIG_DSQ)
        corners = self.corners
        for itri, (i, j, k) in enumerate(TRIANGLES):
            iface = itri // 2
            if self.open_faces[iface]:
                continue
            norm = self.face[iface]
            dot = _dot_rows(x - corners[i], norm)
            xproj = x - dot[:, None] * norm
            inside = self._inside_tri(xproj, corners[i], corners[j], corners[k], norm)
            if inside.any():
                sub = np.flatnonzero(inside)
                n_sub, d_sub = nearest[sub], dsq[sub]
                closest(x[sub], xproj[sub], n_sub, d_sub)
                nearest[sub], dsq[sub] = n_sub, d_sub
            out = np.flatnonzero(~inside)
            if len(out):
                n_out, d_out = nearest[out], dsq[out]
                xo, po = x[out], xproj[out]
                for p, q in ((i, j), (j, k), (i, k)):
                    closest(xo, point_on_segment(corners[p], corners[q], po), n_out, d_out)
                nearest[out], dsq[out] = n_out, d_out
        return nearest

    @staticmethod
    def _inside_tri(x, v1, v2, v3, norm):
        ok = np.ones(len(x), dtype=bool)
        for p, q in ((v1, v2), (v2, v3), (v3, v1)):
            edge = q - p
            pvec = x - p
            cross = np.stack([edge[1] * pvec[:, 2] - edge[2] * pvec[:, 1],
                              edge[2] * pvec[:, 0] - edge[0] * pvec[:, 2],
                              edge[0] * pvec[:, 1] - edge[1] * pvec[:, 0]], axis=1)
            ok &= ~(_dot_rows(cross, norm) < 0.0)
        return ok
