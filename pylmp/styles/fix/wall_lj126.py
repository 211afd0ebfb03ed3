"""fix wall/lj126: flat walls with the 12-6 Lennard-Jones potential of an atom and a wall
particle, E = 4 eps [(sigma/r)^12 - (sigma/r)^6], shifted to zero at the cutoff
(src/fix_wall_lj126.cpp, 22 Jul 2025). The powers of sigma are LAMMPS's powint products.
Arguments and outputs are in wall_flat.py, the loop in wall_flat_laws.py."""

from __future__ import annotations

from ...registry import style
from ..pair.granular import powint
from .wall_flat import FlatWallFix
from .wall_flat_laws import LJ126


@style("fix", "wall/lj126")
class FixWallLJ126(FlatWallFix):
    law = LJ126

    def precompute(self, m):
        eps, sigma = self.epsilon[m][0], self.sigma[m][0]
        coeff3 = 4.0 * eps * powint(sigma, 12)
        coeff4 = 4.0 * eps * powint(sigma, 6)
        r2inv = 1.0 / (self.cutoff[m] * self.cutoff[m])
        r6inv = r2inv * r2inv * r2inv
        return [48.0 * eps * powint(sigma, 12), 24.0 * eps * powint(sigma, 6), coeff3, coeff4,
                r6inv * (coeff3 * r6inv - coeff4)]
