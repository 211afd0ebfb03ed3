"""compute ID all pe [pair fix ...]: the potential energy (src/compute_pe.cpp). Granular pair
styles have no energy; pair styles that have one expose ``eng_vdwl`` and ``eng_coul``."""

from __future__ import annotations

from ...errors import LammpsError
from ...fix_energy import energy_global
from ...registry import style
from .common import LammpsCompute

_TERMS = ("pair", "bond", "angle", "dihedral", "improper", "kspace", "fix")


@style("compute", "pe")
class ComputePE(LammpsCompute):
    scalar_flag = True
    extscalar = True
    peflag = True

    def settings(self, args):
        if self.groupbit != 1:
            raise LammpsError("Compute pe must use group all")
        for word in args:
            if word not in _TERMS:
                raise LammpsError(f"Unknown compute pe keyword {word}")
        terms = set(args)
        self.pairflag = not terms or "pair" in terms
        self.fixflag = not terms or "fix" in terms
        self.scalar = 0.0

    def compute_scalar(self) -> float:
        system = self.system
        self.invoked_scalar = system.ntimestep
        one = 0.0
        pair = system.pair
        if self.pairflag and pair is not None:
            one += getattr(pair, "eng_vdwl", 0.0) + getattr(pair, "eng_coul", 0.0)
        if self.fixflag:
            one += energy_global(system)
        self.scalar = one
        return one
