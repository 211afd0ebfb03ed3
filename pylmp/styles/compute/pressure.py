"""compute ID all pressure temp-ID [ke pair fix virial ...]: the pressure scalar and tensor
(src/compute_pressure.cpp): kinetic part from a temperature compute plus the virial.

The virial comes from ``system.pair.virial`` (six components xx yy zz xy xz yz, as the pair
style tallies them at each force computation) and from fixes with ``fix_modify virial yes``
(``fix.virial``)."""

from __future__ import annotations

import numpy as np

from ...arguments import missing
from ...errors import LammpsError
from ...registry import style
from .common import LammpsCompute

_TERMS = ("ke", "pair", "bond", "angle", "dihedral", "improper", "kspace",
          "fix", "virial")



def virial_terms(words: list[str]) -> tuple[bool, bool, bool]:
    """(ke, pair, fix): the contributions a compute pressure or stress/atom keyword list
    selects (``virial`` means pair and fix; no keywords, all three)."""
    terms = set(words)
    if not terms:
        return True, True, True
    return "ke" in terms, bool(terms & {"pair", "virial"}), bool(terms & {"fix", "virial"})

@style("compute", "pressure")
class ComputePressure(LammpsCompute):
    scalar_flag = True
    vector_flag = True
    size_vector = 6
    extscalar = False
    extvector = False
    pressflag = True

    def settings(self, args):
        if not args:
            raise missing("compute pressure")
        if self.groupbit != 1:
            raise LammpsError("Compute pressure must use group all")
        self.id_temp = None if args[0] == "NULL" else args[0]
        if self.id_temp is not None:
            self._temperature()
        for word in args[1:]:
            if word not in _TERMS:
                raise LammpsError(f"Unknown compute pressure keyword {word}")
        self.keflag, self.pairflag, self.fixflag = virial_terms(args[1:])
        if self.keflag and self.id_temp is None:
            raise LammpsError(
                "Compute pressure requires temperature ID to include kinetic energy")
        self.scalar = 0.0
        self.vector = np.zeros(6)

    def _temperature(self):
        temperature = self.system.computes.get(self.id_temp)
        if temperature is None:
            raise LammpsError(f"Could not find compute pressure temperature ID {self.id_temp}")
        if not temperature.tempflag:
            raise LammpsError(
                f"Compute pressure temperature ID {self.id_temp} does not compute temperature")
        return temperature

    def init(self) -> None:
        super().init()
        if self.keflag:
            self._temperature()

    def reset_extra_compute_fix(self, id_temp: str) -> None:
        """thermo_modify temp: the kinetic part now comes from this temperature compute."""
        self.id_temp = id_temp

    def _virial(self, n: int) -> np.ndarray:
        """Compute::virial_compute: the first n components summed over the sources."""
        system = self.system
        v = np.zeros(6)
        pair = system.pair
        if self.pairflag and pair is not None:
            for i in range(n):
                v[i] += pair.virial[i]
        if self.fixflag:
            for fix in system.fixes:
                if (getattr(fix, "thermo_virial", False)
                        and getattr(fix, "virial_global_flag", False)):
                    fv = fix.virial
                    for i in range(n):
                        v[i] += fv[i]
        return v

    def _kinetic_scalar(self, temperature) -> float:
        if temperature.invoked_scalar != self.system.ntimestep:
            return temperature.compute_scalar()
        return temperature.scalar

    def compute_scalar(self) -> float:
        system = self.system
        self.invoked_scalar = system.ntimestep
        units = system.units
        prd = system.box.prd
        temperature = self._temperature() if self.keflag else None
        t = self._kinetic_scalar(temperature) if self.keflag else 0.0
        if system.dimension == 3:
            inv_volume = 1.0 / (prd[0] * prd[1] * prd[2])
            v = self._virial(3)
            if self.keflag:
                total = temperature.dof * units.boltz * t + v[0] + v[1] + v[2]
            else:
                total = v[0] + v[1] + v[2]
            self.scalar = total / 3.0 * inv_volume * units.nktv2p
        else:
            inv_volume = 1.0 / (prd[0] * prd[1])
            v = self._virial(2)
            if self.keflag:
                total = temperature.dof * units.boltz * t + v[0] + v[1]
            else:
                total = v[0] + v[1]
            self.scalar = total / 2.0 * inv_volume * units.nktv2p
        return self.scalar

    def compute_vector(self) -> np.ndarray:
        system = self.system
        self.invoked_vector = system.ntimestep
        units = system.units
        prd = system.box.prd
        ke = np.zeros(6)
        if self.keflag:
            temperature = self._temperature()
            if temperature.invoked_vector != system.ntimestep:
                temperature.compute_vector()
            ke = temperature.vector
        out = np.zeros(6)
        if system.dimension == 3:
            inv_volume = 1.0 / (prd[0] * prd[1] * prd[2])
            v = self._virial(6)
            for i in range(6):
                out[i] = ((ke[i] + v[i]) if self.keflag else v[i]) * inv_volume * units.nktv2p
        else:
            inv_volume = 1.0 / (prd[0] * prd[1])
            v = self._virial(4)
            for i in (0, 1, 3):
                out[i] = ((ke[i] + v[i]) if self.keflag else v[i]) * inv_volume * units.nktv2p
        self.vector = out
        return out
