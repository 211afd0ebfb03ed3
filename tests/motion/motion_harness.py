"""The fix tests' in-process harness (tests/fix/fix_harness.py), with the setup commands the
motion styles read executed on the pylmp side too (lattice for units lattice, compute and
velocity), and computes' scalars and vectors recorded each step beside the fixes'."""

from fix_harness import (
    PYLMP_COMMANDS,
    Scene,
    in_process,
    lammps_frames,
    worst_scaled_error,
)

__all__ = ["Scene", "lammps_frames", "pylmp_frames", "worst_scaled_error"]

MOTION_COMMANDS = (*PYLMP_COMMANDS, "lattice", "compute", "compute_modify", "velocity", "group")


def pylmp_frames(scene, frames0, commands, nsteps, variables=None):
    """As fix_harness.pylmp_frames, executing MOTION_COMMANDS; each frame also holds c_ID and
    c_ID[k] of every compute with a scalar or vector."""
    first = frames0[0]
    cols = first.columns
    lmp = in_process(scene, first.data[:, cols.index("mass")],
                     first.data[:, cols.index("radius")], variables)
    record = lmp.schedule.write

    def write(step):
        record(step)
        frame = lmp.schedule.frames[step]
        for cid, compute in lmp.system.computes.items():
            if compute.scalar_flag:
                frame[f"c_{cid}"] = compute.compute_scalar()
            if compute.vector_flag:
                for k, value in enumerate(compute.compute_vector()):
                    frame[f"c_{cid}[{k + 1}]"] = float(value)

    lmp.schedule.write = write
    for line in commands:
        if line.split()[0] in MOTION_COMMANDS:
            lmp.command(line)
    return lmp.run(nsteps)
