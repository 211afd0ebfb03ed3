"""fix wall/harmonic: flat walls pushing atoms within the cutoff away with a harmonic spring,
E = eps (rc - r)^2 (sigma is read and not used) (src/fix_wall_harmonic.cpp, 22 Jul 2025;
arguments and outputs in wall_flat.py, the loop in wall_flat_laws.py)."""

from __future__ import annotations

from ...registry import style
from .wall_flat import FlatWallFix
from .wall_flat_laws import HARMONIC


@style("fix", "wall/harmonic")
class FixWallHarmonic(FlatWallFix):
    law = HARMONIC

    def precompute(self, m):
        return [self.epsilon[m][0]]
