"""What the flat-wall fixes share: fix wall/lj93, wall/lj126, wall/lj1043, wall/colloid,
wall/harmonic and wall/morse (src/fix_wall.cpp, 22 Jul 2025).

``fix ID group wall/STYLE face args ... keyword value ...`` with face xlo/xhi/ylo/yhi/zlo/zhi
and args ``coord epsilon sigma cutoff`` (wall/morse: ``coord D0 alpha r0 cutoff``). coord is
EDGE (the box face when the fix is defined), a constant (times the lattice spacing unless
``units box``) or an equal-style variable v_name (evaluated every step and scaled likewise);
epsilon and sigma may be equal-style variables too (evaluated every step, negative values an
error). Keywords: units lattice|box, fld yes|no (the walls act before the pair forces, at
pre_force, and not at setup), pbc yes|no (allow walls in periodic dimensions).

The scalar is the walls' energy (fix_modify energy yes adds it to pe), the vector the force
on each wall in input order; fix_modify virial yes adds the walls' virial to the pressure.
A subclass gives its coefficients (``precompute``) and its law (``law``, one of
pylmp/styles/fix/wall_flat_laws.py, whose loop runs over the atoms)."""

from __future__ import annotations

import numpy as np

from ... import virial_steps
from ...errors import LammpsError
from ...hooks import POST_FORCE, PRE_FORCE
from ...numeric import logical, numeric
from .potential import PotentialFix
from .wall_flat_laws import flat_wall

FACES = ("xlo", "xhi", "ylo", "yhi", "zlo", "zhi")
EDGE, CONSTANT, VARIABLE = "EDGE", "CONSTANT", "VARIABLE"


class FlatWallFix(PotentialFix):
    hooks = (PRE_FORCE, POST_FORCE)
    vector_flag = True
    extvector = True
    virial_global_flag = True
    virial_peratom_flag = True
    virial_modelled = True
    # wall/morse reads one more parameter (alpha) between epsilon and sigma
    has_alpha = False
    law = -1

    def settings(self, args):
        name = self.style_name
        system = self.system
        self.faces: list[int] = []
        self.xstyle: list[str] = []
        self.coord0: list[float] = []
        self.xvar: list[str | None] = []
        # per wall: [value or None, variable name or None] for epsilon, alpha, sigma
        self.epsilon: list[list] = []
        self.alpha: list[list] = []
        self.sigma: list[list] = []
        self.cutoff: list[float] = []
        scaleflag = True
        self.fldflag = False
        pbcflag = False
        want = 6 if self.has_alpha else 5
        i = 0
        while i < len(args):
            key = args[i]
            if key in FACES:
                if i + want > len(args):
                    raise LammpsError(f"Missing argument for fix {name} command")
                face = FACES.index(key)
                if face in self.faces:
                    raise LammpsError(f"{key} wall defined twice in fix {name} command")
                self.faces.append(face)
                where = args[i + 1]
                self.xvar.append(None)
                if where == "EDGE":
                    self.xstyle.append(EDGE)
                    box = system.box
                    self.coord0.append(float((box.hi if face % 2 else box.lo)[face // 2]))
                elif where.startswith("v_"):
                    self.xstyle.append(VARIABLE)
                    self.xvar[-1] = where[2:]
                    self.coord0.append(0.0)
                else:
                    self.xstyle.append(CONSTANT)
                    self.coord0.append(numeric(where))
                params = args[i + 2:i + want]
                self.epsilon.append(self._parameter(params[0]))
                if self.has_alpha:
                    self.alpha.append(self._parameter(params[1]))
                    params = params[1:]
                else:
                    self.alpha.append([0.0, None])
                self.sigma.append(self._parameter(params[1]))
                self.cutoff.append(numeric(params[2]))
                i += want
            elif key in ("units", "fld", "pbc"):
                if i + 2 > len(args):
                    raise LammpsError(f"Illegal fix {name} command")
                value = args[i + 1]
                if key == "units":
                    if value not in ("box", "lattice"):
                        raise LammpsError(f"Illegal fix {name} command")
                    scaleflag = value == "lattice"
                elif key == "fld":
                    self.fldflag = logical(value)
                else:
                    pbcflag = logical(value)
                i += 2
            else:
                raise LammpsError(f"Illegal fix {name} command")
        self.nwall = len(self.faces)
        self.size_vector = self.nwall
        if self.nwall == 0:
            raise LammpsError(f"Illegal fix {name} command: no walls defined")
        for face, cut in zip(self.faces, self.cutoff):
            if cut <= 0.0:
                raise LammpsError(f"Fix {name} cutoff <= 0.0 for {FACES[face]} wall")
        if system.dimension == 2 and any(face >= 4 for face in self.faces):
            raise LammpsError(f"Cannot use fix {name} zlo/zhi for a 2d simulation")
        if not pbcflag:
            for face in self.faces:
                if system.box.periodic[face // 2]:
                    raise LammpsError(f"Cannot use {FACES[face]} wall in periodic "
                                      f"{'xyz'[face // 2]} dimension")
        lattice = system.lattice
        self.scale = ([lattice.xlattice, lattice.ylattice, lattice.zlattice]
                      if scaleflag and lattice is not None else [1.0, 1.0, 1.0])
        self.coord0 = [c * self.scale[f // 2] if s == CONSTANT else c
                       for c, s, f in zip(self.coord0, self.xstyle, self.faces)]
        self.varflag = any(s == VARIABLE for s in self.xstyle) or any(
            p[1] is not None for p in self.epsilon + self.sigma)
        self.hooks = (PRE_FORCE,) if self.fldflag else (POST_FORCE,)
        self.ewall = np.zeros(self.nwall + 1)
        self.virial = np.zeros(6)
        self.vatom = None   # none until the walls first act (with fld, not at setup)
        self.coeffs = [np.zeros(0)] * self.nwall

    @staticmethod
    def _parameter(word: str) -> list:
        return [0.0, word[2:]] if word.startswith("v_") else [numeric(word), None]

    def init(self) -> None:
        variables = self.lmp.variables
        names = [v for v in self.xvar if v is not None]
        names += [p[1] for p in self.epsilon + self.sigma if p[1] is not None]
        for name in names:
            if not variables.exists(name):
                raise LammpsError("Variable name for fix wall does not exist")
            if not variables.is_equal_style(name):
                raise LammpsError("Variable for fix wall is invalid style")
        for m in range(self.nwall):
            self.coeffs[m] = np.array(self.precompute(m), dtype=np.float64)

    def precompute(self, m: int) -> list[float]:
        """The wall's coefficients, from epsilon[m], sigma[m] (and alpha[m]), cutoff[m]."""
        raise NotImplementedError

    def setup(self) -> None:
        if not self.fldflag:
            self.post_force()

    def pre_force(self) -> None:
        self.post_force()

    def post_force(self) -> None:
        # the energy, the walls' forces and the virial are this call's alone
        self.virial[:] = 0.0
        self.ewall[:] = 0.0
        system = self.system
        if self.varflag:
            virial_steps.clearstep_compute(system)
        variables = self.lmp.variables
        a = system.atoms
        n = a.n
        tally = bool(getattr(self, "thermo_virial", False))
        if tally:
            self.vatom = np.zeros((n, 6))
        for m, face in enumerate(self.faces):
            dim, upper = divmod(face, 2)
            if self.xstyle[m] == VARIABLE:
                coord = variables.evaluate(self.xvar[m]) * self.scale[dim]
            else:
                coord = self.coord0[m]
            if self.epsilon[m][1] is not None or self.sigma[m][1] is not None:
                for parameter in (self.epsilon[m], self.sigma[m]):
                    if parameter[1] is not None:
                        parameter[0] = variables.evaluate(parameter[1])
                        if parameter[0] < 0.0:
                            raise LammpsError("Variable evaluation in fix wall gave bad value")
                self.coeffs[m] = np.array(self.precompute(m), dtype=np.float64)
            on = flat_wall(self.law, a.x[:n], a.f[:n], a.radius[:n], a.mask[:n], self.groupbit, dim,
                           1 if upper else -1, coord, self.cutoff[m], self.coeffs[m],
                           self.ewall, m, self.virial,
                           self.vatom if tally else self.virial.reshape(1, 6), tally)
            if on:
                raise LammpsError("Particle on or inside fix wall surface")
        if self.varflag:
            virial_steps.addstep_compute(system, system.ntimestep + 1)

    def compute_scalar(self) -> float:
        return float(self.ewall[0])

    def compute_vector(self, i: int) -> float:
        return float(self.ewall[i + 1])
