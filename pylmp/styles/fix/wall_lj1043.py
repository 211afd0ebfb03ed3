"""fix wall/lj1043: flat walls with the 10-4-3 Lennard-Jones potential of a layered wall,
E = 2 pi eps [2/5 (sigma/r)^10 - (sigma/r)^4 - sqrt(2) sigma^3 / (3 (r + 0.61/sqrt(2) sigma)^3)],
shifted to zero at the cutoff; atoms on or behind the wall feel nothing
(src/fix_wall_lj1043.cpp, 22 Jul 2025; arguments and outputs in wall_flat.py, the loop in
wall_flat_laws.py)."""

from __future__ import annotations

import math

from ...registry import style
from ..pair.granular import powint
from .wall_flat import FlatWallFix
from .wall_flat_laws import LJ1043, inverse_powers

TWO_PI = 6.28318530717958647692


@style("fix", "wall/lj1043")
class FixWallLJ1043(FlatWallFix):
    law = LJ1043

    def precompute(self, m):
        eps, sigma, cutoff = self.epsilon[m][0], self.sigma[m][0], self.cutoff[m]
        coeff1 = TWO_PI * 2.0 / 5.0 * eps * powint(sigma, 10)
        coeff2 = TWO_PI * eps * powint(sigma, 4)
        coeff3 = TWO_PI * math.pow(2.0, 1 / 2.0) / 3 * eps * powint(sigma, 3)
        coeff4 = 0.61 / math.pow(2.0, 1 / 2.0) * sigma
        _, r2inv, r4inv, _ = inverse_powers(cutoff)
        offset = (coeff1 * r4inv * r4inv * r2inv - coeff2 * r4inv
                  - coeff3 * powint(cutoff + coeff4, -3))
        return [coeff1, coeff2, coeff3, coeff4, coeff1 * 10.0, coeff2 * 4.0, coeff3 * 3.0,
                offset]
