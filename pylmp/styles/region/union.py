"""region ID union N reg-ID1 reg-ID2 ... and region ID intersect N ... (src/region_union.cpp,
src/region_intersect.cpp): points matching any (all) of the sub-regions, each with its own
side, open faces and motion. A surface contact of one sub-region counts if the contact point
lies outside every other sub-region (union) or inside all of them (intersect); its iwall is
offset by the cmax of the sub-regions before it."""

from __future__ import annotations

import numpy as np

from ...arguments import missing
from ...engine import region_kernels as rk
from ...errors import LammpsError
from ...numeric import inumeric
from ...registry import style
from .contacts import Contacts, merge
from .geometry import GeometricRegion


class CombinedRegion(GeometricRegion):
    """What union and intersect share: the sub-region list and the delegated updates; a style
    says how its sub-regions' matches combine and their bounding boxes' corners."""

    def __init__(self, lmp, region_id, args):
        name = self.style_name
        if len(args) < 3:
            raise missing(f"region {name}")
        n = inumeric(args[0])
        if n < 2:
            raise LammpsError(f"Illegal region {name} n: {n}")
        if len(args) < n + 1:
            raise missing(f"region {name}")
        self.nargs = n + 1
        super().__init__(lmp, region_id, args)
        self.idsub = args[1:n + 1]
        self.regions = [self._find(rid) for rid in self.idsub]
        self.varshape = any(r.varshape for r in self.regions)
        self.dynamic = any(r.dynamic for r in self.regions)
        self.cmax = sum(r.cmax for r in self.regions)
        self.bboxflag = self.interior and all(r.bboxflag for r in self.regions)
        if self.bboxflag:
            self.extent_lo, self.extent_hi = self.combined_extent()

    def _find(self, rid):
        found = self.system.regions.get(rid)
        if found is None:
            raise LammpsError(f"Region {self.style_name} region {rid} does not exist")
        return found

    def init(self):
        self.vel_timestep = -1
        self.regions = [self._find(rid) for rid in self.idsub]
        for region in self.regions:
            region.init()

    def dynamic_check(self):
        return any(r.dynamic_check() for r in self.regions)

    def prematch(self):
        for region in self.regions:
            region.prematch()
        self._matched_step = self.system.ntimestep

    def shape_update(self):
        for region in self.regions:
            region.shape_update()

    def pretransform(self):
        for region in self.regions:
            region.pretransform()

    def inverse_transform(self, x):
        return x

    def set_velocity(self):
        for region in self.regions:
            region.set_velocity()

    def kernel_program(self):
        """The sub-regions' rows, combined; None when a sub-region is itself combined."""
        rows = []
        for region in self.regions:
            if region.kernel_style is None:
                return None
            rows.append(region.kernel_rows())
        key = tuple((region, region._kernel_key) for region in self.regions)
        if key != self._kernel_key:
            self._kernel_rows = (np.concatenate([ints for ints, _ in rows]),
                                 np.concatenate([floats for _, floats in rows]))
            self._kernel_key = key
        ints, floats = self._kernel_rows
        return self.kernel_kind, self.interior, self.openflag, ints, floats, 16 * len(rows)

    def combined_extent(self):
        extents = [region.extent() for region in self.regions]
        return (self.lower.reduce([lo for lo, _ in extents]),
                self.upper.reduce([hi for _, hi in extents]))

    def contains(self, x):
        return self.combine.reduce([region.match_points(x) for region in self.regions])

    def surface_interior(self, x, cutoff) -> Contacts:
        return self._filtered(x, cutoff, flip=False, **self.interior_rule)

    def surface_exterior(self, x, cutoff) -> Contacts:
        return self._filtered(x, cutoff, flip=True, keep_if_inside=True, open_blocks=False)

    def velocity_contact(self, x, contacts):
        # LAMMPS's union/intersect never move themselves: their walls have no velocity
        return np.zeros((len(contacts), 3))

    def _filtered(self, x, cutoff, flip: bool, keep_if_inside: bool, open_blocks: bool):
        """Each sub-region's contacts (its own side, or flipped) kept when the contact point's
        relation to every other sub-region is as asked; per point in sub-region order."""
        parts = []
        offset = 0
        for i, region in enumerate(self.regions):
            side = (not region.interior) if flip else region.interior
            found = region.surface(x, cutoff, interior=side)
            if len(found):
                xs = x[found.atom] - found.delta
                keep = np.ones(len(found), dtype=bool)
                for j, other in enumerate(self.regions):
                    if j == i:
                        continue
                    inside = other.match_points(xs)
                    if open_blocks:
                        inside &= not other.openflag
                    keep &= inside if keep_if_inside else ~inside
                found = found.take(keep)
                found.iwall = found.iwall + offset
                parts.append(found)
            offset += region.cmax
        return merge(parts)


@style("region", "union")
class UnionRegion(CombinedRegion):
    kernel_kind = rk.UNION
    # a point in any sub-region; the bounding box around all of theirs; an interior contact
    # counts outside every other sub-region that is not open
    combine, lower, upper = np.logical_or, np.minimum, np.maximum
    interior_rule = {"keep_if_inside": False, "open_blocks": True}


@style("region", "intersect")
class IntersectRegion(CombinedRegion):
    kernel_kind = rk.INTERSECT
    # a point in every sub-region; the bounding box of their overlap; an interior contact
    # counts inside all the others
    combine, lower, upper = np.logical_and, np.maximum, np.minimum
    interior_rule = {"keep_if_inside": True, "open_blocks": False}
