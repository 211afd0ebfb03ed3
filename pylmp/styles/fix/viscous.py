"""fix viscous: a drag force -gamma v on each atom of the group (src/fix_viscous.cpp), with
``scale type factor`` giving one type gamma*factor. Applied in post_force (and at setup)."""

from __future__ import annotations

import numpy as np

from ...engine.motion import viscous
from ...errors import LammpsError
from ...hooks import POST_FORCE
from ...numeric import inumeric, numeric
from ...registry import style
from ..base import Fix


@style("fix", "viscous")
class FixViscous(Fix):
    dynamic_group_allow = True
    hooks = (POST_FORCE,)
    respa_level_support = True

    def settings(self, args):
        if not args:
            raise LammpsError("Illegal fix viscous command")
        gamma_one = numeric(args[0])
        ntypes = self.system.atoms.ntypes
        self.gamma = np.full(ntypes + 1, gamma_one)   # indexed by type, as LAMMPS's gamma[]
        i = 1
        while i < len(args):
            if args[i] != "scale":
                raise LammpsError("Illegal fix viscous command")
            if i + 3 > len(args):
                raise LammpsError("Illegal fix viscous command")
            itype = inumeric(args[i + 1])
            scale = numeric(args[i + 2])
            if itype <= 0 or itype > ntypes:
                raise LammpsError("Illegal fix viscous command")
            self.gamma[itype] = gamma_one * scale
            i += 3

    def setup(self) -> None:
        self.post_force()

    def post_force(self) -> None:
        a = self.system.atoms
        viscous(a.v, a.f, a.mask, self.groupbit, self.gamma, a.type)
