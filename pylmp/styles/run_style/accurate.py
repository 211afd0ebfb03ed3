"""run_style pylmp/accurate [corrections N] [reintegrate contacts|events|no]: a pylmp extension,
the higher-accuracy integration of granular contacts of pylmp.accurate (a predictor-corrector
on the velocity-dependent forces, the re-integration of contacts over each step).

The ``pylmp/`` prefix marks it as pylmp's own, so a deck using it fails in LAMMPS with
"Unknown integrate style" instead of silently running something else; LAMMPS's run styles
(respa, verlet/split) are integrators for other problems (multiple time scales, partitions),
so none of their names fit.

    corrections N   extra force evaluations per step with the corrected velocities
                    (default 1; 0 keeps only the extrapolated-velocity predictor)
    reintegrate contacts|events|no
                    re-integrate the normal motion of every contact each step (contacts,
                    the default), only of contacts that start, end or are shallow in the
                    step (events), or none
"""

from __future__ import annotations

from ...accurate import REINTEGRATE, AccurateStepper
from ...arguments import options
from ...errors import LammpsError
from ...registry import style
from ..base import RunStyle

NAME = "pylmp/accurate"
MAX_CORRECTIONS = 10


@style("run_style", NAME)
class Accurate(RunStyle):
    def __init__(self, corrections: int = 1, reintegrate: str = "contacts"):
        self.corrections = corrections
        self.reintegrate = reintegrate

    @classmethod
    def from_words(cls, lmp, words) -> Accurate:
        settings = {}

        def corrections(w) -> None:
            value = w.int(f"run_style {NAME} corrections")
            if value < 0 or value > MAX_CORRECTIONS:
                raise LammpsError(f"Illegal run_style {NAME} corrections value: {value} "
                                  f"(0 to {MAX_CORRECTIONS})")
            settings["corrections"] = value

        def reintegrate(w) -> None:
            settings["reintegrate"] = w.choice(
                REINTEGRATE, f"Illegal run_style {NAME} reintegrate value: {{word}} "
                             "(contacts, events or no)", f"run_style {NAME} reintegrate")

        options(words, {"corrections": corrections, "reintegrate": reintegrate},
                f"Unknown run_style {NAME} keyword: {{word}}")
        return cls(**settings)

    def extras(self, lmp) -> list:
        return [AccurateStepper(lmp, self.corrections, self.reintegrate)]
