"""What every region style shares (src/region.cpp): the optional keywords (units, side, move,
rotate, open), lattice scaling, INF/EDGE bounds, shape arguments given as equal-style
variables, the per-step motion (move/rotate from variables, applied inversely to the tested
point), matching, the surface contact list and the wall velocity at a contact.

A style defines ``contains(x)`` (LAMMPS's per-style ``inside``: surface included) and
``surface_interior`` / ``surface_exterior`` over points already in the region's own frame;
this class adds the motion, the side and the open faces around them.
"""

from __future__ import annotations

import math

import numpy as np

from ...arguments import Words, missing
from ...engine import region_kernels as rk
from ...errors import LammpsError
from ...lattice import current_lattice
from ...numeric import inumeric, numeric
from ..base import Region
from .contacts import Contacts, merge

BIG = 1.0e20
BAD_VALUE = "Variable evaluation in region gave bad value"


class GeometricRegion(Region):
    """A region style with ``nargs`` positional arguments followed by keyword options."""

    nargs = 0
    cmax = 1                 # most contacts a point can have (offsets union/intersect iwall)
    max_open_face = 6        # open faces above this are illegal for the style

    def __init__(self, lmp, region_id: str, args: list[str]):
        super().__init__(lmp, region_id, args)
        if len(args) < self.nargs:
            raise missing("region")
        self.varshape = False
        self._shape_vars: list[tuple[str, str, float]] = []
        self.dx = self.dy = self.dz = 0.0
        self.theta = 0.0
        self.v = np.zeros(3)
        self.omega = np.zeros(3)
        self.rpoint = np.zeros(3)
        self.prev = np.zeros(5)
        self.vel_timestep = -1
        self._matched_step = None
        self._kernel_key = None
        self._kernel_rows = None
        self.extent_lo = np.zeros(3)
        self.extent_hi = np.zeros(3)
        self.options(args[self.nargs:])
        for face in range(self.max_open_face, 6):
            if self.open_faces[face]:
                raise LammpsError(
                    f"Illegal region {self.style_name} open face: {face + 1}")

    # -- keywords (Region::options) ----------------------------------------------------------
    def options(self, words: list[str]) -> None:
        self.interior = True
        self.scaleflag = True
        self.moveflag = self.rotateflag = False
        self.openflag = False
        self.open_faces = [False] * 6
        self.move_vars: list[str | None] = [None, None, None]
        self.theta_var: str | None = None
        w = Words(words, "region")
        while w:
            key = w.word()
            if key == "units":
                w.need(1, "region units")
                self.scaleflag = w.choice(("box", "lattice"), "Unknown region units: {word}") \
                    == "lattice"
            elif key == "side":
                w.need(1, "region side")
                self.interior = w.choice(("in", "out"),
                                         "Unknown region side setting: {word}") == "in"
            elif key == "move":
                w.need(3, "region move")
                for dim, word in enumerate(w.take(3)):
                    if word == "NULL":
                        continue
                    if not word.startswith("v_"):
                        raise LammpsError(
                            f"Illegal region move {'xyz'[dim]} displacement variable: {word}")
                    self.move_vars[dim] = word[2:]
                self.moveflag = True
            elif key == "rotate":
                w.need(7, "region rotate")
                word = w.word()
                if not word.startswith("v_"):
                    raise LammpsError("Illegal region command")
                self.theta_var = word[2:]
                self.point = np.array(w.floats(3))
                self.rotate_axis = np.array(w.floats(3))
                self.rotateflag = True
            elif key == "open":
                w.need(1, "region open")
                face = inumeric(w.word())
                if face < 1 or face > 6:
                    raise LammpsError(f"Illegal region open face index: {face}")
                self.open_faces[face - 1] = True
                self.openflag = True
            else:
                raise LammpsError(f"Unknown region command argument: {key}")
        if (self.moveflag or self.rotateflag) and self.style_name in ("union", "intersect"):
            raise LammpsError("Region union or intersect cannot be dynamic")
        self.scales = current_lattice(self.system).spacings if self.scaleflag else (1.0, 1.0, 1.0)
        self.xscale, self.yscale, self.zscale = self.scales
        if self.rotateflag:
            self.point = self.point * np.array(self.scales)
            r = self.rotate_axis
            length = math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])
            if length == 0.0:
                raise LammpsError("Region cannot have 0 length rotation vector")
            self.runit = self.rotate_axis / length
        self.dynamic = self.moveflag or self.rotateflag
        self.check_motion_variables()

    def check_motion_variables(self) -> None:
        for dim, name in enumerate(self.move_vars):
            if name is not None:
                self._check_motion_variable(name, "invalid" if dim == 0 else "not equal")
        if self.theta_var is not None:
            self._check_motion_variable(self.theta_var, "not equal")

    def _check_motion_variable(self, name: str, wrong: str) -> None:
        where = f"Variable {name} for region {self.style_name} {self.id}"
        if not self.lmp.variables.exists(name):
            raise LammpsError(f"{where} does not exist")
        if not self.lmp.variables.is_equal_style(name):
            raise LammpsError(f"{where} is {wrong} style")

    # -- shape arguments ---------------------------------------------------------------------
    def param(self, word: str, attr: str, scale: float) -> None:
        """A shape argument: a number (scaled) or ``v_name`` (evaluated by shape_update)."""
        if word.startswith("v_"):
            self._shape_vars.append((attr, word[2:], scale))
            self.varshape = True
            setattr(self, attr, 0.0)
        else:
            setattr(self, attr, scale * numeric(word))

    def bound(self, word: str, attr: str, dim: int, upper: bool, variables=True) -> None:
        """A lo/hi bound: a number (scaled), a variable, INF (+-BIG) or EDGE (the box face)."""
        if word in ("INF", "EDGE"):
            box = self.system.box
            if not box.defined:
                raise LammpsError("Cannot use region INF or EDGE when box does not exist")
            if word == "INF":
                setattr(self, attr, BIG if upper else -BIG)
            else:
                setattr(self, attr, float(box.hi[dim] if upper else box.lo[dim]))
        elif variables:
            self.param(word, attr, self.scales[dim])
        else:
            setattr(self, attr, self.scales[dim] * numeric(word))

    def check_shape_variables(self) -> None:
        for _attr, name, _scale in self._shape_vars:
            where = f"Variable {name} for region {self.style_name}"
            if not self.lmp.variables.exists(name):
                raise LammpsError(f"{where} does not exist")
            if not self.lmp.variables.is_equal_style(name):
                raise LammpsError(f"{where} is invalid style")

    def init(self) -> None:
        """Run setup (Region::init and the styles' variable_check): the variables are still
        there and equal-style; the velocity history restarts."""
        self.check_motion_variables()
        self.check_shape_variables()
        self.vel_timestep = -1

    def start_shape(self) -> None:
        """After the arguments: check the shape variables and evaluate them once."""
        self.check_shape_variables()
        if self.varshape:
            self.shape_update()
        else:
            self.derive()

    def shape_update(self) -> None:
        """Re-evaluate the variable shape arguments (Region::shape_update)."""
        for attr, name, scale in self._shape_vars:
            setattr(self, attr, scale * self.lmp.variables.evaluate(name))
        self.check_shape()
        self.derive()

    def check_shape(self) -> None:
        """A style's test of variable-given values (LAMMPS: 'gave bad value')."""

    def derive(self) -> None:
        """A style's quantities computed from its arguments."""

    def set_extent(self, lo, hi) -> None:
        """The bounding box: only a static interior region has one."""
        self.bboxflag = self.interior and not self.dynamic and not self.varshape
        if self.bboxflag:
            self.extent_lo = np.array(lo, dtype=np.float64)
            self.extent_hi = np.array(hi, dtype=np.float64)

    def extent(self) -> tuple[np.ndarray, np.ndarray]:
        if not self.bboxflag:
            raise LammpsError(f"Region {self.id} does not have a bounding box")
        return self.extent_lo, self.extent_hi

    def dynamic_check(self) -> bool:
        return self.dynamic or self.varshape

    # -- motion (Region::pretransform / forward_transform / inverse_transform / rotate) ------
    def prematch(self) -> None:
        if self.varshape:
            self.shape_update()
        if self.dynamic:
            self.pretransform()
        self._matched_step = self.system.ntimestep

    def pretransform(self) -> None:
        variables = self.lmp.variables
        if self.moveflag:
            for dim, name in enumerate(self.move_vars):
                if name is not None:
                    setattr(self, "d" + "xyz"[dim], variables.evaluate(name))
        if self.rotateflag:
            self.theta = variables.evaluate(self.theta_var)

    def rotate(self, x: np.ndarray, angle: float) -> np.ndarray:
        """Rotate points (n, 3) by angle about the line through ``point`` along ``runit``."""
        sine, cosine = math.sin(angle), math.cos(angle)
        p, u = self.point, self.runit
        d = x - p
        dot = d[:, 0] * u[0] + d[:, 1] * u[1] + d[:, 2] * u[2]
        c = dot[:, None] * u
        a = d - c
        b = np.stack([u[1] * a[:, 2] - u[2] * a[:, 1], u[2] * a[:, 0] - u[0] * a[:, 2],
                      u[0] * a[:, 1] - u[1] * a[:, 0]], axis=1)
        disp = a * cosine + b * sine
        return p + c + disp

    def forward_transform(self, x: np.ndarray) -> np.ndarray:
        if self.rotateflag:
            x = self.rotate(x, self.theta)
        if self.moveflag:
            x = x + np.array([self.dx, self.dy, self.dz])
        return x

    def inverse_transform(self, x: np.ndarray) -> np.ndarray:
        if self.moveflag:
            x = x - np.array([self.dx, self.dy, self.dz])
        if self.rotateflag:
            x = self.rotate(x, -self.theta)
        return x

    # -- matching (Region::match) ------------------------------------------------------------
    def contains(self, x: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def match_points(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=np.float64).reshape(-1, 3)
        if self.dynamic:
            x = self.inverse_transform(x)
        if self.openflag:
            return np.ones(len(x), dtype=bool)
        raw = self.contains(x)
        return raw if self.interior else ~raw

    def inside(self, x: np.ndarray) -> np.ndarray:
        self.prematch()
        return self.match_points(x)

    def match(self, x: float, y: float, z: float) -> bool:
        if self._matched_step != self.system.ntimestep:
            self.prematch()
        return bool(self.match_points(np.array([[x, y, z]]))[0])

    # -- surface (Region::surface) -----------------------------------------------------------
    def surface_interior(self, x: np.ndarray, cutoff) -> Contacts:
        raise NotImplementedError

    def surface_exterior(self, x: np.ndarray, cutoff) -> Contacts:
        raise NotImplementedError

    def surface(self, x: np.ndarray, cutoff, interior: bool | None = None) -> Contacts:
        x = np.asarray(x, dtype=np.float64).reshape(-1, 3)
        cutoff = np.asarray(cutoff, dtype=np.float64)
        if interior is None:
            interior = self.interior
        program = self.kernel_program()
        if program is not None:
            return compiled_surface(program, x, cutoff, interior)
        near = self.inverse_transform(x) if self.dynamic else x
        if not self.openflag:
            found = (self.surface_interior(near, cutoff) if interior
                     else self.surface_exterior(near, cutoff))
        else:
            # a point off the surface gets contacts from one of the two only
            found = merge([self.surface_interior(near, cutoff),
                           self.surface_exterior(near, cutoff)])
        if self.rotateflag and len(found):
            contact_point = self.forward_transform(near[found.atom] - found.delta)
            found.delta = x[found.atom] - contact_point
        return found

    # -- the compiled queries (pylmp.engine.region_kernels) ----------------------------------
    kernel_style: int | None = None    # the style's code there; None: not compiled

    def kernel_shape(self, ints: np.ndarray, floats: np.ndarray) -> None:
        """A style's shape into its kernel row (region_kernels' PARAMS onwards)."""
        raise NotImplementedError

    def kernel_rows(self) -> tuple[np.ndarray, np.ndarray]:
        """This region's (1, NI) ints and (1, NF) floats, rebuilt when its motion or shape
        values have changed."""
        key = (self.dx, self.dy, self.dz, self.theta,
               *(getattr(self, attr) for attr, _, _ in self._shape_vars))
        if key != self._kernel_key:
            ints = np.zeros((1, rk.NI), np.int64)
            floats = np.zeros((1, rk.NF))
            row_i, row_f = ints[0], floats[0]
            row_i[rk.STYLE] = self.kernel_style
            row_i[rk.INTERIOR] = self.interior
            row_i[rk.OPENFLAG] = self.openflag
            row_i[rk.OPEN:rk.OPEN + 6] = self.open_faces
            row_i[rk.MOVE] = self.moveflag
            row_i[rk.ROTATE] = self.rotateflag
            row_i[rk.CMAX] = self.cmax
            row_f[rk.DISP:rk.DISP + 3] = (self.dx, self.dy, self.dz)
            if self.rotateflag:
                row_f[rk.SIN_FWD] = math.sin(self.theta)
                row_f[rk.COS_FWD] = math.cos(self.theta)
                row_f[rk.SIN_INV] = math.sin(-self.theta)
                row_f[rk.COS_INV] = math.cos(-self.theta)
                row_f[rk.POINT:rk.POINT + 3] = self.point
                row_f[rk.RUNIT:rk.RUNIT + 3] = self.runit
            self.kernel_shape(row_i, row_f)
            self._kernel_rows = (ints, floats)
            self._kernel_key = key
        return self._kernel_rows

    def kernel_program(self):
        """(kind, interior, openflag, ints, floats, capacity) for the region_kernels queries,
        or None when this region is not compiled (a union/intersect of unions/intersects)."""
        if self.kernel_style is None:
            return None
        ints, floats = self.kernel_rows()
        return rk.PRIMITIVE, self.interior, self.openflag, ints, floats, 16

    # -- wall velocity (Region::set_velocity / velocity_contact) -----------------------------
    def set_velocity(self) -> None:
        step = self.system.ntimestep
        if self.vel_timestep == step:
            return
        self.vel_timestep = step
        dt = self.system.dt
        if self.moveflag:
            current = np.array([self.dx, self.dy, self.dz])
            self.v = (current - self.prev[:3]) / dt if step > 0 else np.zeros(3)
            self.prev[:3] = current
        if self.rotateflag:
            self.rpoint = self.point + np.array([self.dx, self.dy, self.dz])
            if step > 0:
                self.omega = (self.theta - self.prev[3]) / dt * self.rotate_axis
            else:
                self.omega = np.zeros(3)
            self.prev[3] = self.theta
        if self.varshape:
            self.set_velocity_shape()

    def set_velocity_shape(self) -> None:
        """A variable-shape style's state for the surface velocity (sphere, cylinder)."""

    def velocity_contact_shape(self, contact_points: np.ndarray) -> np.ndarray:
        return np.zeros_like(contact_points)

    def velocity_contact(self, x: np.ndarray, contacts: Contacts) -> np.ndarray:
        x = np.asarray(x, dtype=np.float64).reshape(-1, 3)
        vwall = np.zeros((len(contacts), 3))
        contact_points = x[contacts.atom] - contacts.delta
        if self.moveflag:
            vwall += self.v
        if self.rotateflag:
            w, rp = self.omega, self.rpoint
            rel = contact_points - rp
            vwall += np.stack([w[1] * rel[:, 2] - w[2] * rel[:, 1],
                               w[2] * rel[:, 0] - w[0] * rel[:, 2],
                               w[0] * rel[:, 1] - w[1] * rel[:, 0]], axis=1)
        if self.varshape and contacts.varflag.any():
            shaped = contacts.varflag
            # LAMMPS sets the contact point only for a rotating region and otherwise passes an
            # unset one, which the 22 Jul 2025 build reads as the origin (measured with fix
            # wall/gran/region on a growing sphere); kept for parity
            points = contact_points[shaped] if self.rotateflag else np.zeros((shaped.sum(), 3))
            vwall[shaped] += self.velocity_contact_shape(points)
        return vwall


class GrowingRadius:
    """Mixin of sphere and cylinder, whose radius may be a variable: a contact on the curved
    surface then moves with the radius's change over the last step, away from the centre
    (Region set_velocity_shape / velocity_contact_shape); along a cylinder's axis it does
    not move. A style gives ``centre()`` in its own frame and ``axis_dim`` (None: none)."""

    axis_dim = None

    def check_shape(self):
        if self.radius < 0.0:
            raise LammpsError(BAD_VALUE)

    def set_velocity_shape(self):
        self.xcenter = self.forward_transform(np.array([self.centre()]))[0]
        self.rprev = self.prev[4] if self.system.ntimestep > 0 else self.radius
        self.prev[4] = self.radius

    def velocity_contact_shape(self, contact_points):
        growth = (contact_points - self.xcenter) * (1.0 - self.rprev / self.radius)
        if self.axis_dim is not None:
            growth[:, self.axis_dim] = 0.0
        return growth / self.system.dt


def compiled_surface(program, x: np.ndarray, cutoff: np.ndarray, interior: bool) -> Contacts:
    """Region::surface of every row of x through region_kernels (cutoff scalar or (n,))."""
    kind, _, openflag, ints, floats, capacity = program
    n = len(x)
    cutoff = np.ascontiguousarray(np.broadcast_to(cutoff, (n,)))
    _, _, point, r, delta, radius, iwall, varflag = rk.surface_contacts(
        kind, interior, openflag, ints, floats, np.ascontiguousarray(x), cutoff, np.arange(n),
        False, capacity)
    return Contacts(point, r, delta, radius, iwall, varflag)
