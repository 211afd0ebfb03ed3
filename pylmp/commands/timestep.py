"""timestep and reset_timestep: the step size and the step counter, keeping the elapsed
simulation time continuous as LAMMPS's Update does."""

from __future__ import annotations

from ..arguments import Words, missing, options
from ..errors import LammpsError
from ..numeric import inumeric, numeric
from ..registry import command
from ..timekeeping import fold_time


@command("timestep")
def timestep(lmp, args: list[str]) -> None:
    if len(args) != 1:
        raise LammpsError("Illegal timestep command")
    dt = numeric(args[0])
    system = lmp.system
    fold_time(system)
    system.dt = dt
    system.dt_set = True
    for fix in system.fixes:
        reset_dt = getattr(fix, "reset_dt", None)
        if reset_dt is not None:
            reset_dt()


@command("reset_timestep")
def reset_timestep(lmp, args: list[str]) -> None:
    if not args:
        raise missing("reset_timestep")
    system = lmp.system
    newstep = inumeric(args[0])
    newtime = None

    def read_time(words: Words) -> None:
        nonlocal newtime
        newtime = words.float("reset_timestep time")

    options(Words(args, "reset_timestep", pos=1), {"time": read_time},
            "Unknown reset_timestep option {word}")
    if newstep < 0:
        raise LammpsError("Timestep must be >= 0")
    # Output::reset_timestep: only a single-file dump that has written a snapshot refuses
    if any(dump.last_dump >= 0 and not dump.multifile for dump in system.dumps):
        raise LammpsError("Cannot reset timestep with active dump - must undump first")
    for fix in system.fixes:
        if getattr(fix, "time_depend", False):
            raise LammpsError(
                f"Cannot reset timestep with time-dependent fix {fix.style_name} defined")
    oldstep = system.ntimestep
    system.ntimestep = newstep
    if newstep >= oldstep:
        system.atime += (newstep - system.atimestep) * system.dt
    else:
        system.atime = 0.0
    system.atimestep = newstep
    if newtime is not None:
        system.atime = newtime
    for part in (lmp.schedule, lmp.neighbor):
        reset = getattr(part, "reset_timestep", None)
        if reset is not None:
            reset(newstep)
