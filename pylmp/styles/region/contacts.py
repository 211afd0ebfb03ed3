"""Contacts between points and a region's surface: LAMMPS's Region::Contact list, for many
points at once (src/region.h, src/region.cpp).

A ``Contacts`` holds one row per contact, sorted by the queried point and, within a point, in
the order LAMMPS's ``surface()`` lists them (so ``iwall`` and the history slots of
fix wall/gran/region line up with LAMMPS's):

  atom     (m,) int64    row of the queried point array the contact belongs to
  r        (m,) float64  distance from the point to the contact point on the surface
  delta    (m, 3)        point minus contact point (LAMMPS's delx, dely, delz), box frame
  radius   (m,) float64  radius of curvature at the contact: 0 for a flat face, > 0 convex
                         (seen from the point), < 0 concave (inside a sphere: -R, inside a
                         cylinder or cone: -2R)
  iwall    (m,) int64    which face: the style's face index (block 0..5, cylinder/cone 0 = lo
                         cap, 1 = hi cap, 2 = side, ...); union/intersect add the sub-region's
                         offset (sum of earlier sub-regions' cmax)
  varflag  (m,) bool     the face moves with the region's variable shape (sphere/cylinder
                         radius), so Region.velocity_contact adds the shape's velocity
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

BIG_DSQ = 1.0e20   # LAMMPS's BIG: the starting 'nearest so far' squared distance


@dataclass
class Contacts:
    atom: np.ndarray
    r: np.ndarray
    delta: np.ndarray
    radius: np.ndarray
    iwall: np.ndarray
    varflag: np.ndarray

    def __len__(self) -> int:
        return len(self.atom)

    @staticmethod
    def empty() -> Contacts:
        return Contacts(np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 3)), np.zeros(0),
                        np.zeros(0, np.int64), np.zeros(0, bool))

    def count(self, npoints: int) -> np.ndarray:
        """Contacts per queried point, (npoints,) int64 (LAMMPS's surface() return value)."""
        return np.bincount(self.atom, minlength=npoints)

    def take(self, keep: np.ndarray) -> Contacts:
        return Contacts(self.atom[keep], self.r[keep], self.delta[keep], self.radius[keep],
                        self.iwall[keep], self.varflag[keep])


class Face(NamedTuple):
    """Candidate contacts on one face for all n points: scalars broadcast over the points."""
    mask: np.ndarray
    r: object
    dx: object
    dy: object
    dz: object
    radius: object
    iwall: int
    varflag: bool = False


def gather(n: int, faces: list[Face]) -> Contacts:
    """The contacts of the faces whose mask is set, per point in the faces' order (LAMMPS adds
    a point's contacts face by face)."""
    if not faces or n == 0:
        return Contacts.empty()
    mask = np.stack([np.broadcast_to(f.mask, (n,)) for f in faces], axis=1)
    rows, cols = np.nonzero(mask)

    def column(values):
        return np.stack([np.broadcast_to(np.asarray(v, dtype=np.float64), (n,))
                         for v in values], axis=1)[rows, cols]

    delta = np.stack([column([f.dx for f in faces]), column([f.dy for f in faces]),
                      column([f.dz for f in faces])], axis=1)
    iwall = np.array([f.iwall for f in faces], dtype=np.int64)[cols]
    varflag = np.array([f.varflag for f in faces], dtype=bool)[cols]
    return Contacts(rows.astype(np.int64), column([f.r for f in faces]), delta,
                    column([f.radius for f in faces]), iwall, varflag)


def merge(parts: list[Contacts]) -> Contacts:
    """Contacts from several sources, per point in the order of ``parts`` (stable)."""
    parts = [p for p in parts if len(p)]
    if not parts:
        return Contacts.empty()
    if len(parts) == 1:
        return parts[0]
    joined = Contacts(*(np.concatenate([getattr(p, f) for p in parts])
                        for f in ("atom", "r", "delta", "radius", "iwall", "varflag")))
    return joined.take(np.argsort(joined.atom, kind="stable"))


def point_contact(x: np.ndarray, nearest: np.ndarray, radius, iwall: int,
                  keep: np.ndarray, varflag: bool = False) -> Contacts:
    """Region::add_contact for the rows in ``keep``: delta = x - nearest, r = |delta|; a contact
    counts only if r < cutoff (the caller folds that into keep)."""
    rows = np.flatnonzero(keep)
    delta = x[rows] - nearest[rows]
    r = np.sqrt(delta[:, 0] * delta[:, 0] + delta[:, 1] * delta[:, 1] + delta[:, 2] * delta[:, 2])
    radius = np.broadcast_to(np.asarray(radius, dtype=np.float64), (len(x),))[rows]
    return Contacts(rows.astype(np.int64), r, delta, radius.copy(),
                    np.full(len(rows), iwall, np.int64), np.full(len(rows), varflag))


def point_on_segment(a, b, c: np.ndarray) -> np.ndarray:
    """Region::point_on_line_segment: the point of segment a-b nearest to each c (rows); a and
    b are (3,) or (n, 3). A NaN projection stays NaN, as in LAMMPS."""
    a = np.broadcast_to(np.asarray(a, dtype=np.float64), c.shape)
    b = np.broadcast_to(np.asarray(b, dtype=np.float64), c.shape)
    ba = b - a
    ca = c - a
    with np.errstate(invalid="ignore", divide="ignore"):
        t = ((ca[:, 0] * ba[:, 0] + ca[:, 1] * ba[:, 1] + ca[:, 2] * ba[:, 2])
             / (ba[:, 0] * ba[:, 0] + ba[:, 1] * ba[:, 1] + ba[:, 2] * ba[:, 2]))
        inner = a + t[:, None] * ba
    return np.where((t <= 0.0)[:, None], a, np.where((t >= 1.0)[:, None], b, inner))


def closest(x: np.ndarray, candidate: np.ndarray, nearest: np.ndarray,
            dsq: np.ndarray) -> None:
    """RegCone/RegPrism::closest, in place: take ``candidate`` where it is nearer than dsq
    (``not rsq >= dsq``, so a NaN distance replaces, as LAMMPS's test does)."""
    d = x - candidate
    rsq = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2]
    with np.errstate(invalid="ignore"):
        better = ~(rsq >= dsq)
    nearest[better] = candidate[better]
    dsq[better] = rsq[better]


def on_rows(method, x: np.ndarray, cutoff, candidates: np.ndarray) -> Contacts | None:
    """Run ``method(x, cutoff)`` on the candidate rows only, when they are not all rows (the
    nearest-point searches are costly; most points are far from the surface); None when
    every row is a candidate, so the caller carries on."""
    if candidates.all():
        return None
    rows = np.flatnonzero(candidates)
    found = method(x[rows], np.broadcast_to(cutoff, (len(x),))[rows])
    found.atom = rows[found.atom]
    return found
