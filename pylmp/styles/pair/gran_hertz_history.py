"""pair_style gran/hertz/history: Hertzian contacts (forces scaled by
sqrt(overlap * Ri Rj / (Ri + Rj))) with shear history
(src/GRANULAR/pair_gran_hertz_history.cpp)."""

from __future__ import annotations

from ...registry import style
from .gran_hooke_history import PairGranHookeHistory


@style("pair", "gran/hertz/history")
class PairGranHertzHistory(PairGranHookeHistory):
    hertz = True
