"""What every region style shares: the optional keywords (side, units, move, rotate, open),
the lattice scaling of ``units lattice``, INF/EDGE bounds, and matching points.

``contains(x)`` (per style) answers LAMMPS's Region::inside for an (n, 3) array: on the surface
counts as inside. ``inside(x)`` and ``match(x, y, z)`` are Region::match: the answer for the
region's side."""

from __future__ import annotations

import numpy as np

from ...errors import LammpsError
from ...lattice import current_lattice
from ...numeric import numeric
from ..base import Region

BIG = 1.0e20


class GeometricRegion(Region):
    """A region style with ``nargs`` positional arguments followed by keyword options."""

    nargs = 0

    def __init__(self, lmp, region_id: str, args: list[str]):
        super().__init__(lmp, region_id, args)
        if len(args) < self.nargs:
            raise LammpsError("Illegal region command: missing argument(s)")
        self.bboxflag = False
        self.extent_lo = np.zeros(3)
        self.extent_hi = np.zeros(3)
        self._options(args[self.nargs:])
        self.scales = current_lattice(self.system).spacings if self.scaleflag else (1.0, 1.0, 1.0)
        self.xscale, self.yscale, self.zscale = self.scales

    def _options(self, words: list[str]) -> None:
        self.interior = True
        self.scaleflag = True
        i = 0
        while i < len(words):
            key = words[i]
            if key == "units":
                if i + 2 > len(words):
                    raise LammpsError("Illegal region units command: missing argument(s)")
                if words[i + 1] not in ("box", "lattice"):
                    raise LammpsError(f"Unknown region units: {words[i + 1]}")
                self.scaleflag = words[i + 1] == "lattice"
                i += 2
            elif key == "side":
                if i + 2 > len(words):
                    raise LammpsError("Illegal region side command: missing argument(s)")
                if words[i + 1] not in ("in", "out"):
                    raise LammpsError(f"Unknown region side setting: {words[i + 1]}")
                self.interior = words[i + 1] == "in"
                i += 2
            elif key in ("move", "rotate", "open"):
                raise LammpsError(
                    f"Region keyword {key} exists in LAMMPS but is not modelled by pylmp "
                    "(regions here are static and closed)")
            else:
                raise LammpsError(f"Unknown region command argument: {key}")

    def bound(self, word: str, dim: int, scale: float, upper: bool) -> float:
        """A lo/hi bound: a number (scaled), INF (+-BIG) or EDGE (the box face)."""
        if word in ("INF", "EDGE"):
            box = self.system.box
            if not box.defined:
                raise LammpsError("Cannot use region INF or EDGE when box does not exist")
            if word == "INF":
                return BIG if upper else -BIG
            return float(box.hi[dim] if upper else box.lo[dim])
        return scale * numeric(word)

    def set_extent(self, lo, hi) -> None:
        """The bounding box of an interior region (none for side out)."""
        self.bboxflag = self.interior
        if self.interior:
            self.extent_lo = np.array(lo, dtype=np.float64)
            self.extent_hi = np.array(hi, dtype=np.float64)

    def extent(self) -> tuple[np.ndarray, np.ndarray]:
        if not self.bboxflag:
            raise LammpsError(f"Region {self.id} does not have a bounding box")
        return self.extent_lo, self.extent_hi

    # -- matching ---------------------------------------------------------------------------
    def contains(self, x: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def contains_point(self, x: float, y: float, z: float) -> bool:
        raise NotImplementedError

    def inside(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=np.float64).reshape(-1, 3)
        raw = self.contains(x)
        return raw if self.interior else ~raw

    def match(self, x: float, y: float, z: float) -> bool:
        return self.contains_point(x, y, z) == self.interior
