"""fix wall/reflect face coord ... [units lattice|box]: flat walls at box faces that mirror an
atom crossing them back inside and reverse its velocity normal to the wall, after each
step's position update (src/fix_wall_reflect.cpp, 22 Jul 2025). A wall sits at EDGE (the box
face), a constant (scaled by the lattice spacing unless ``units box``) or an equal-style
variable (v_name, evaluated every step and scaled likewise)."""

from __future__ import annotations

from ... import virial_steps
from ...arguments import Words, missing
from ...engine.body_forces import reflect
from ...errors import LammpsError
from ...hooks import POST_INTEGRATE
from ...numeric import numeric
from ...registry import style
from ..base import Fix

FACES = ("xlo", "xhi", "ylo", "yhi", "zlo", "zhi")


@style("fix", "wall/reflect")
class FixWallReflect(Fix):
    dynamic_group_allow = True
    hooks = (POST_INTEGRATE,)

    def settings(self, args):
        system = self.system
        # (face index, "EDGE" | "CONSTANT" | "VARIABLE", coordinate or variable name)
        self.walls: list[tuple[int, str, float | str]] = []
        scaleflag = True
        words = Words(args, "fix wall/reflect")
        while words:
            key = words.word()
            if key in FACES:
                value = words.word(f"fix wall/reflect {key}")
                face = FACES.index(key)
                if any(face == w[0] for w in self.walls):
                    raise LammpsError("Wall defined twice in fix wall/reflect command")
                dim, upper = divmod(face, 2)
                if value == "EDGE":
                    bound = system.box.hi if upper else system.box.lo
                    self.walls.append((face, "EDGE", float(bound[dim])))
                elif value.startswith("v_"):
                    self.walls.append((face, "VARIABLE", value[2:]))
                else:
                    self.walls.append((face, "CONSTANT", numeric(value)))
            elif key == "units":
                unit = words.word("fix wall/reflect units")
                if unit not in ("box", "lattice"):
                    raise LammpsError(f"Unknown fix wall/reflect units argument: {unit}")
                scaleflag = unit == "lattice"
            else:
                raise LammpsError(f"Unknown fix wall/reflect keyword: {key}")
        if not self.walls:   # no arguments at all, or only units
            raise missing("fix wall/reflect")
        for face, _, _ in self.walls:
            if system.box.periodic[face // 2]:
                raise LammpsError("Cannot use fix wall/reflect in periodic dimension "
                                  + "xyz"[face // 2])
            if face >= 4 and system.dimension == 2:
                raise LammpsError("Cannot use fix wall/reflect zlo/zhi for a 2d simulation")
        lattice = system.lattice
        self.scale = ([lattice.xlattice, lattice.ylattice, lattice.zlattice]
                      if scaleflag and lattice is not None else [1.0, 1.0, 1.0])
        self.walls = [(face, kind, value * self.scale[face // 2] if kind == "CONSTANT"
                       else value) for face, kind, value in self.walls]
        self.varflag = any(kind == "VARIABLE" for _, kind, _ in self.walls)

    def init(self) -> None:
        variables = self.lmp.variables
        for _, kind, name in self.walls:
            if kind != "VARIABLE":
                continue
            if not variables.exists(name):
                raise LammpsError(f"Variable {name} for fix wall/reflect does not exist")
            if not variables.is_equal_style(name):
                raise LammpsError(f"Variable {name} for fix wall/reflect is invalid style")
        if any(getattr(fix, "rigid_flag", False) for fix in self.system.fixes):
            self.lmp.out.warning("Should not allow rigid bodies to bounce off relecting walls")

    def post_integrate(self) -> None:
        system = self.system
        a = system.atoms
        n = a.n
        selected = (a.mask[:n] & self.groupbit) != 0
        if self.varflag:
            virial_steps.clearstep_compute(system)
        for face, kind, value in self.walls:
            dim, upper = divmod(face, 2)
            if kind == "VARIABLE":
                coord = self.lmp.variables.evaluate(value) * self.scale[dim]
            else:
                coord = value
            reflect(a.x[:n], a.v[:n], selected, dim, bool(upper), coord)
        if self.varflag:
            virial_steps.addstep_compute(system, system.ntimestep + 1)
