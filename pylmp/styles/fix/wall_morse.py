"""fix wall/morse: flat walls with the Morse potential, face args ``coord D0 alpha r0 cutoff``,
E = D0 [exp(-2 alpha (r - r0)) - 2 exp(-alpha (r - r0))], shifted to zero at the cutoff
(src/fix_wall_morse.cpp, 22 Jul 2025; arguments and outputs in wall_flat.py, the loop in
wall_flat_laws.py). alpha is read as a constant; LAMMPS accepts v_name for it but never
evaluates the variable (its alpha stays 0), and so does pylmp."""

from __future__ import annotations

import math

from ...registry import style
from .wall_flat import FlatWallFix
from .wall_flat_laws import MORSE


@style("fix", "wall/morse")
class FixWallMorse(FlatWallFix):
    law = MORSE
    has_alpha = True

    def precompute(self, m):
        eps, alpha, sigma = self.epsilon[m][0], self.alpha[m][0], self.sigma[m][0]
        alpha_dr = -alpha * (self.cutoff[m] - sigma)
        offset = eps * (math.exp(2.0 * alpha_dr) - 2.0 * math.exp(alpha_dr))
        return [eps, alpha, sigma, 2.0 * eps * alpha, offset]
