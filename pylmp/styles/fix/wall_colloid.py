"""fix wall/colloid: flat walls of LJ particles integrated against finite-size spheres (a
wall of Hamaker constant eps, particle size sigma, each atom's own radius), shifted to zero
at the cutoff per atom; every atom of the group must have a radius > 0 and stay clear of the
wall (src/COLLOID/fix_wall_colloid.cpp, 22 Jul 2025; arguments and outputs in wall_flat.py,
the loop in wall_flat_laws.py)."""

from __future__ import annotations

import math

import numpy as np

from ...errors import LammpsError
from ...registry import style
from .wall_flat import FlatWallFix
from .wall_flat_laws import COLLOID


@style("fix", "wall/colloid")
class FixWallColloid(FlatWallFix):
    law = COLLOID

    def init(self) -> None:
        self.require_sphere("Fix wall/colloid requires atom style sphere")
        a = self.system.atoms
        n = a.n
        if np.any(a.radius[:n][(a.mask[:n] & self.groupbit) != 0] == 0.0):
            raise LammpsError("Fix wall/colloid requires extended particles")
        super().init()

    def precompute(self, m):
        eps, sigma = self.epsilon[m][0], self.sigma[m][0]
        return [4.0 / 315.0 * eps * math.pow(sigma, 6.0), 2.0 / 3.0 * eps,
                eps * math.pow(sigma, 6.0) / 7560.0, eps / 6.0]
