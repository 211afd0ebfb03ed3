"""The fix tests' in-process harness (tests/fix/fix_harness.py), with the setup commands the
motion styles read executed on the pylmp side too (lattice: units lattice scales by it)."""

import fix_harness
from fix_harness import (Scene, lammps_error, lammps_frames, pylmp_error,  # noqa: F401
                         worst_scaled_error)

fix_harness.PYLMP_COMMANDS = tuple(sorted(set(fix_harness.PYLMP_COMMANDS) | {
    "lattice", "compute", "compute_modify", "velocity"}))


def pylmp_frames(scene, frames0, commands, nsteps, variables=None):
    return fix_harness.pylmp_frames(scene, frames0, commands, nsteps, variables)
