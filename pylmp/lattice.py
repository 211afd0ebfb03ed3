"""The lattice command's geometry (LAMMPS's Lattice class): basis atoms, primitive vectors,
orientation, origin and the spacings used by ``units lattice``.

Coordinates are transformed with LAMMPS's order of floating-point operations so lattice sites
land on the same doubles as in LAMMPS."""

from __future__ import annotations

import math

from .arguments import Words, missing, options
from .errors import LammpsError
from .formatting import fmt, fmt8
from .numeric import numeric

BIG = 1.0e30

BASES = {
    "sc": [(0.0, 0.0, 0.0)],
    "bcc": [(0.0, 0.0, 0.0), (0.5, 0.5, 0.5)],
    "fcc": [(0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (0.5, 0.0, 0.5), (0.0, 0.5, 0.5)],
    "hcp": [(0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (0.5, 5.0 / 6.0, 0.5), (0.0, 1.0 / 3.0, 0.5)],
    "diamond": [(0.0, 0.0, 0.0), (0.0, 0.5, 0.5), (0.5, 0.0, 0.5), (0.5, 0.5, 0.0),
                (0.25, 0.25, 0.25), (0.25, 0.75, 0.75), (0.75, 0.25, 0.75),
                (0.75, 0.75, 0.25)],
    "sq": [(0.0, 0.0, 0.0)],
    "sq2": [(0.0, 0.0, 0.0), (0.5, 0.5, 0.0)],
    "hex": [(0.0, 0.0, 0.0), (0.5, 0.5, 0.0)],
    "custom": [],
}
STYLES_3D = ("sc", "bcc", "fcc", "hcp", "diamond")
STYLES_2D = ("sq", "sq2", "hex")


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


class Lattice:
    """``lattice style scale keyword values ...``; style ``none`` only sets the spacings."""

    def __init__(self, args: list[str], dimension: int, units_style: str):
        if not args:
            raise missing("lattice")
        self.style = args[0]
        if self.style not in BASES and self.style != "none":
            raise LammpsError(f"Unknown lattice keyword: {self.style}")
        self.basis: list[tuple[float, float, float]] = []
        if self.style == "none":
            if len(args) != 2:
                raise LammpsError(
                    f"Illegal lattice command: expected 2 arguments but found {len(args)}")
            self.xlattice = self.ylattice = self.zlattice = numeric(args[1])
            if self.xlattice <= 0.0:
                raise LammpsError(f"Invalid lattice none argument: {args[1]}")
            return
        if self.style in (STYLES_3D if dimension == 2 else STYLES_2D):
            raise LammpsError("Lattice style incompatible with simulation dimension")
        if len(args) < 2:
            raise missing("lattice")
        self.scale = numeric(args[1])
        if self.scale <= 0.0:
            raise LammpsError(f"Invalid lattice {args[0]} argument: {args[1]}")
        self.basis = list(BASES[self.style])
        self.origin = [0.0, 0.0, 0.0]
        orient = {"x": [1, 0, 0], "y": [0, 1, 0], "z": [0, 0, 1]}
        a = {"a1": [1.0, 0.0, 0.0], "a2": [0.0, 1.0, 0.0], "a3": [0.0, 0.0, 1.0]}
        if self.style == "hex":
            a["a2"][1] = math.sqrt(3.0)
        if self.style == "hcp":
            a["a2"][1] = math.sqrt(3.0)
            a["a3"][2] = math.sqrt(8.0 / 3.0)
        spacing = None

        def read_origin(words: Words) -> None:
            values = words.floats(3, "lattice origin")
            for v in values:
                if v < 0.0 or v >= 1.0:
                    raise LammpsError(f"Invalid lattice origin argument: {fmt(v)}")
            self.origin = values

        def read_spacing(words: Words) -> None:
            nonlocal spacing
            spacing = words.floats(3, "lattice spacing")

        def custom_only(key: str):
            def read(words: Words) -> None:
                values = words.floats(3, f"lattice {key}")
                if self.style != "custom":
                    raise LammpsError(
                        f"Invalid {key} option in lattice command for non-custom style")
                if key == "basis":
                    for v in values:
                        if v < 0.0 or v >= 1.0:
                            raise LammpsError(f"Invalid lattice basis argument: {fmt(v)}")
                    self.basis.append(tuple(values))
                else:
                    a[key] = values
            return read

        def read_orient(words: Words) -> None:
            words.need(4, "lattice orient")
            axis = words.choice(orient, "Unknown lattice orient argument: {word}")
            orient[axis] = [words.int() for _ in range(3)]

        options(Words(args, "lattice", pos=2),
                {"origin": read_origin, "spacing": read_spacing, "orient": read_orient,
                 **{key: custom_only(key) for key in ("a1", "a2", "a3", "basis")}},
                "Unknown lattice keyword: {word}")
        self.a1, self.a2, self.a3 = a["a1"], a["a2"], a["a3"]
        ox, oy, oz = orient["x"], orient["y"], orient["z"]
        if not self.basis:
            raise LammpsError("No basis atoms in lattice")
        if _dot(ox, oy) or _dot(oy, oz) or _dot(ox, oz):
            raise LammpsError("Lattice orient vectors are not orthogonal")
        if _dot(_cross(ox, oy), oz) <= 0:
            raise LammpsError("Lattice orient vectors are not right-handed")
        for p, q in ((self.a1, self.a2), (self.a2, self.a3), (self.a1, self.a3)):
            c = _cross(p, q)
            if _dot(c, c) == 0.0:
                raise LammpsError("Lattice primitive vectors are collinear")
        if dimension == 2 and (self.origin[2] != 0.0 or ox[2] != 0 or oy[2] != 0
                               or oz[0] != 0 or oz[1] != 0 or self.a1[2] != 0.0
                               or self.a2[2] != 0.0 or self.a3[0] != 0.0 or self.a3[1] != 0.0):
            raise LammpsError("Lattice settings are not compatible with 2d simulation")
        if spacing is not None and min(spacing) <= 0.0:
            raise LammpsError("Lattice spacings are invalid")
        if units_style == "lj":
            volume = _dot(self.a1, _cross(self.a2, self.a3))
            self.scale = math.pow(len(self.basis) / volume / self.scale, 1.0 / dimension)
        self._setup_transform(ox, oy, oz)
        if spacing is None:
            self.xlattice = self.ylattice = self.zlattice = 0.0
            lo = [BIG, BIG, BIG]
            hi = [-BIG, -BIG, -BIG]
            for corner in ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (1.0, 1.0, 0.0),
                           (0.0, 0.0, 1.0), (1.0, 0.0, 1.0), (0.0, 1.0, 1.0), (1.0, 1.0, 1.0)):
                self.bbox(False, corner, lo, hi)
            self.xlattice, self.ylattice, self.zlattice = (hi[d] - lo[d] for d in range(3))
        else:
            self.xlattice, self.ylattice, self.zlattice = (s * self.scale for s in spacing)

    @property
    def nbasis(self) -> int:
        return len(self.basis)

    @property
    def spacings(self) -> tuple[float, float, float]:
        return self.xlattice, self.ylattice, self.zlattice

    def message(self) -> str:
        return (f"Lattice spacing in x,y,z = {fmt8(self.xlattice)} {fmt8(self.ylattice)} "
                f"{fmt8(self.zlattice)}")

    def _setup_transform(self, ox, oy, oz) -> None:
        a1, a2, a3 = self.a1, self.a2, self.a3
        p = [[a1[0], a2[0], a3[0]], [a1[1], a2[1], a3[1]], [a1[2], a2[2], a3[2]]]
        det = (p[0][0] * p[1][1] * p[2][2] + p[0][1] * p[1][2] * p[2][0]
               + p[0][2] * p[1][0] * p[2][1] - p[0][0] * p[1][2] * p[2][1]
               - p[0][1] * p[1][0] * p[2][2] - p[0][2] * p[1][1] * p[2][0])
        if det == 0.0:
            raise LammpsError("Degenerate lattice primitive vectors")
        inv = [[0.0] * 3 for _ in range(3)]
        inv[0][0] = (p[1][1] * p[2][2] - p[1][2] * p[2][1]) / det
        inv[1][0] = (p[1][2] * p[2][0] - p[1][0] * p[2][2]) / det
        inv[2][0] = (p[1][0] * p[2][1] - p[1][1] * p[2][0]) / det
        inv[0][1] = (p[0][2] * p[2][1] - p[0][1] * p[2][2]) / det
        inv[1][1] = (p[0][0] * p[2][2] - p[0][2] * p[2][0]) / det
        inv[2][1] = (p[0][1] * p[2][0] - p[0][0] * p[2][1]) / det
        inv[0][2] = (p[0][1] * p[1][2] - p[0][2] * p[1][1]) / det
        inv[1][2] = (p[0][2] * p[1][0] - p[0][0] * p[1][2]) / det
        inv[2][2] = (p[0][0] * p[1][1] - p[0][1] * p[1][0]) / det
        self.primitive, self.priminv = p, inv
        rows = []
        for o in (ox, oy, oz):
            length = math.sqrt(float(_dot(o, o)))
            if length == 0.0:
                raise LammpsError("Zero-length lattice orient vector")
            rows.append([o[0] / length, o[1] / length, o[2] / length])
        self.rotaterow = rows
        self.rotatecol = [[rows[j][i] for j in range(3)] for i in range(3)]

    def lattice2box(self, x: float, y: float, z: float) -> tuple[float, float, float]:
        p, r, s = self.primitive, self.rotaterow, self.scale
        x1 = (p[0][0] * x + p[0][1] * y + p[0][2] * z) * s
        y1 = (p[1][0] * x + p[1][1] * y + p[1][2] * z) * s
        z1 = (p[2][0] * x + p[2][1] * y + p[2][2] * z) * s
        xn = r[0][0] * x1 + r[0][1] * y1 + r[0][2] * z1
        yn = r[1][0] * x1 + r[1][1] * y1 + r[1][2] * z1
        zn = r[2][0] * x1 + r[2][1] * y1 + r[2][2] * z1
        o = self.origin
        return xn + self.xlattice * o[0], yn + self.ylattice * o[1], zn + self.zlattice * o[2]

    def box2lattice(self, x: float, y: float, z: float) -> tuple[float, float, float]:
        o, c, q, s = self.origin, self.rotatecol, self.priminv, self.scale
        x -= self.xlattice * o[0]
        y -= self.ylattice * o[1]
        z -= self.zlattice * o[2]
        x1 = (c[0][0] * x + c[0][1] * y + c[0][2] * z) / s
        y1 = (c[1][0] * x + c[1][1] * y + c[1][2] * z) / s
        z1 = (c[2][0] * x + c[2][1] * y + c[2][2] * z) / s
        return (q[0][0] * x1 + q[0][1] * y1 + q[0][2] * z1,
                q[1][0] * x1 + q[1][1] * y1 + q[1][2] * z1,
                q[2][0] * x1 + q[2][1] * y1 + q[2][2] * z1)

    def bbox(self, to_lattice: bool, point, lo: list, hi: list) -> None:
        """Grow lo/hi by ``point`` converted box->lattice (to_lattice) or lattice->box."""
        q = self.box2lattice(*point) if to_lattice else self.lattice2box(*point)
        for d in range(3):
            lo[d] = min(q[d], lo[d])
            hi[d] = max(q[d], hi[d])


class _DefaultLattice:
    """LAMMPS's initial ``lattice none 1.0``: unit spacings, no basis."""

    style = "none"
    basis: list = []
    nbasis = 0
    xlattice = ylattice = zlattice = 1.0
    spacings = (1.0, 1.0, 1.0)


DEFAULT_LATTICE = _DefaultLattice()


def current_lattice(system):
    """The lattice ``units lattice`` scales by: the last lattice command's, else none 1.0."""
    return system.lattice if system.lattice is not None else DEFAULT_LATTICE
