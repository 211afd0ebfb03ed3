"""run_style verlet (src/verlet.cpp): LAMMPS's velocity-Verlet loop (pylmp.verlet) with
nothing added; the default."""

from __future__ import annotations

from ...registry import style
from ..base import RunStyle


@style("run_style", "verlet")
class Verlet(RunStyle):
    @classmethod
    def from_words(cls, lmp, words) -> Verlet:
        if words:   # LAMMPS's Verlet takes no arguments and does not read them
            lmp.out.warning(f"Run style verlet ignores its arguments: {' '.join(words.rest())}")
        return cls()
