"""pair_style gran/hooke: Hookean contacts with tangential damping and no shear history
(src/GRANULAR/pair_gran_hooke.cpp)."""

from __future__ import annotations

from ...registry import style
from .gran_common import GranularPair


@style("pair", "gran/hooke")
class PairGranHooke(GranularPair):
    virial_fdotr = True
