"""fix wall/lj93: flat walls with the 9-3 Lennard-Jones potential of a wall of LJ particles,
E = eps [2/15 (sigma/r)^9 - (sigma/r)^3], shifted to zero at the cutoff
(src/fix_wall_lj93.cpp, 22 Jul 2025; arguments and outputs in wall_flat.py, the loop in
wall_flat_laws.py)."""

from __future__ import annotations

from ...registry import style
from ..pair.granular import powint
from .wall_flat import FlatWallFix
from .wall_flat_laws import LJ93, inverse_powers


@style("fix", "wall/lj93")
class FixWallLJ93(FlatWallFix):
    law = LJ93

    def precompute(self, m):
        eps, sigma = self.epsilon[m][0], self.sigma[m][0]
        sigma3, sigma9 = powint(sigma, 3), powint(sigma, 9)
        coeff3, coeff4 = 2.0 / 15.0 * eps * sigma9, eps * sigma3
        rinv, r2inv, r4inv, _ = inverse_powers(self.cutoff[m])
        offset = coeff3 * r4inv * r4inv * rinv - coeff4 * r2inv * rinv
        return [6.0 / 5.0 * eps * sigma9, 3.0 * eps * sigma3, coeff3, coeff4, offset]
