"""pair_style gran/hooke/history: Hookean contacts with a tangential spring that remembers the
shear displacement of each contact (src/GRANULAR/pair_gran_hooke_history.cpp)."""

from __future__ import annotations

from ...registry import style
from .gran_common import GranularPair


@style("pair", "gran/hooke/history")
class PairGranHookeHistory(GranularPair):
    history = True
