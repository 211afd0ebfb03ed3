"""Differential harness for the fix tests: the same scene run by real LAMMPS (a data file written
with numpy, per-atom dump every step at full precision) and by pylmp in-process (a System built
from the same numbers, the real fix commands, pylmp.verlet's Verlet loop with no pair style). The
machinery is tests/shared_harness.py; this module adds what only the fix tests do.

The in-process route isolates the fixes from the rest of the pipeline (data file reading, the
neighbor engine, pair styles, dumps); test_full_decks.py runs whole decks through
``python -m pylmp`` as well."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from shared_harness import (
    EqualVariables,
    InProcess,
    first_error_line,
    lammps_frames,
    run_scene_in_lammps,
    worst_scaled_error,
)
from shared_harness import Explicit as Scene

from pylmp.errors import LammpsError

__all__ = ["Scene", "lammps_error", "lammps_frames", "pylmp_error", "pylmp_frames",
           "worst_scaled_error"]

PYLMP_COMMANDS = ("fix", "unfix", "fix_modify", "region")


def in_process(scene: Scene, mass, radius, variables=None) -> InProcess:
    """No neighbor engine (no pair style), the fixes' global values recorded every step."""
    return InProcess(scene, mass, radius, neighbor=False, fix_values=True, variables=variables)


def pylmp_frames(scene: Scene, frames0, commands: list[str], nsteps: int, variables=None):
    """Run the scene in-process with the radii and masses LAMMPS derived from the data file;
    of ``commands`` only fix, unfix, fix_modify and region are executed (the rest, e.g.
    ``variable``, are for LAMMPS; ``variables`` gives their pylmp side)."""
    first = frames0[0]
    cols = first.columns
    lmp = in_process(scene, first.data[:, cols.index("mass")],
                     first.data[:, cols.index("radius")], variables)
    for line in commands:
        if line.split()[0] in PYLMP_COMMANDS:
            lmp.command(line)
    return lmp.run(nsteps)


def lammps_error(tmp_path: Path, scene: Scene, commands: list[str]) -> str:
    """The ERROR line LAMMPS prints for a deck ending in ``commands`` (then ``run 0``)."""
    result = run_scene_in_lammps(scene, list(commands) + ["run 0"], tmp_path / "lammps_error")
    message = first_error_line(result.stdout + result.stderr)
    if message is None:
        raise AssertionError("LAMMPS accepted the deck:\n"
                             + "\n".join(scene.head() + list(commands) + ["run 0"]))
    return message


def pylmp_error(scene: Scene, commands: list[str], variables=None, other_styles=(),
                atom_style="sphere", box_defined=True) -> str:
    """The message pylmp raises for the same commands (including the run's init)."""
    lmp = in_process(scene, np.ones(scene.n), scene.diameter / 2)
    lmp.variables = EqualVariables(lmp, variables or {}, other_styles)
    lmp.system.atom_style = atom_style
    lmp.system.box.defined = box_defined
    try:
        for line in commands:
            if line.split()[0] in PYLMP_COMMANDS:
                lmp.command(line)
        lmp.run(0)
    except LammpsError as err:
        return err.message
    raise AssertionError("pylmp accepted: " + "; ".join(commands))
