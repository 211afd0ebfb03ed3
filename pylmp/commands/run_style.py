"""run_style verlet | pylmp/accurate [corrections N] [reintegrate contacts|events|no]
(src/update.cpp).

``verlet`` is LAMMPS's velocity-Verlet loop, the default. ``pylmp/accurate`` is a pylmp
extension (pylmp.accurate): a predictor-corrector on the velocity-dependent forces and the
re-integration of contacts that start or end within a step. The ``pylmp/`` prefix marks it as
pylmp's own, so a deck using it fails in LAMMPS with "Unknown integrate style" instead of
silently running something else; LAMMPS's run styles (respa, verlet/split) are integrators
for other problems (multiple time scales, partitions), so none of their names fit.

    corrections N   extra force evaluations per step with the corrected velocities
                    (default 1; 0 keeps only the extrapolated-velocity predictor)
    reintegrate contacts|events|no
                    re-integrate the normal motion of every contact each step (contacts,
                    the default), only of contacts that start, end or are shallow in the
                    step (events), or none
"""

from __future__ import annotations

from ..accurate import REINTEGRATE, AccurateStyle, VerletStyle
from ..errors import LammpsError
from ..lammps_names import LAMMPS_STYLES
from ..numeric import inumeric
from ..registry import command

MAX_CORRECTIONS = 10


@command("run_style")
def run_style(lmp, args: list[str]) -> None:
    system = lmp.system
    if not system.box.defined:
        raise LammpsError("Run_style command before simulation box is defined")
    if not args:
        raise LammpsError("Illegal run_style command: missing argument(s)")
    name = args[0]
    if name == "verlet":
        if len(args) > 1:   # LAMMPS's Verlet takes no arguments and does not read them
            lmp.out.warning(f"Run style verlet ignores its arguments: {' '.join(args[1:])}")
        system.run_style = VerletStyle()
        return
    if name == AccurateStyle.name:
        system.run_style = accurate_style(args[1:])
        return
    if name in LAMMPS_STYLES.get("run_style", ()):
        raise LammpsError(f"Run style {name} exists in LAMMPS but is not modelled by pylmp")
    raise LammpsError(f"Unknown integrate style {name}")


def accurate_style(args: list[str]) -> AccurateStyle:
    corrections = 1
    reintegrate = "contacts"
    i = 0
    while i < len(args):
        key = args[i]
        if key not in ("corrections", "reintegrate"):
            raise LammpsError(f"Unknown run_style {AccurateStyle.name} keyword: {key}")
        if i + 2 > len(args):
            raise LammpsError(
                f"Illegal run_style {AccurateStyle.name} {key} command: missing argument(s)")
        if key == "corrections":
            corrections = inumeric(args[i + 1])
            if corrections < 0 or corrections > MAX_CORRECTIONS:
                raise LammpsError(f"Illegal run_style {AccurateStyle.name} corrections value: "
                                  f"{corrections} (0 to {MAX_CORRECTIONS})")
        else:
            reintegrate = args[i + 1]
            if reintegrate not in REINTEGRATE:
                raise LammpsError(f"Illegal run_style {AccurateStyle.name} reintegrate value: "
                                  f"{reintegrate} (contacts, events or no)")
        i += 2
    return AccurateStyle(corrections, reintegrate)
