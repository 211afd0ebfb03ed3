"""run N [upto] [start N] [stop N] [pre yes/no] [post yes/no] [every M cmd ...]
(src/run.cpp)."""

from __future__ import annotations

from .. import verlet
from ..errors import LammpsError, more_info
from ..numeric import inumeric, logical
from ..registry import command

MAXSMALLINT = 0x7FFFFFFF


@command("run")
def run(lmp, args: list[str]) -> None:
    if not args:
        raise LammpsError("Illegal run command: missing argument(s)")
    system = lmp.system
    if not system.box.defined:
        raise LammpsError("Run command before simulation box is defined" + more_info(33))
    nsteps_input = inumeric(args[0])
    upto = False
    start = stop = None
    pre = post = True
    nevery = 0
    commands: list[str] = []
    i = 1
    while i < len(args):
        key = args[i]
        if key == "upto":
            upto = True
            i += 1
            continue
        if key in ("start", "stop", "pre", "post", "every") and i + 2 > len(args):
            raise LammpsError(f"Illegal run {key} command: missing argument(s)")
        if key == "start":
            start = inumeric(args[i + 1])
            i += 2
        elif key == "stop":
            stop = inumeric(args[i + 1])
            i += 2
        elif key == "pre":
            pre = logical(args[i + 1])
            i += 2
        elif key == "post":
            post = logical(args[i + 1])
            i += 2
        elif key == "every":
            if i + 3 > len(args):
                raise LammpsError("Illegal run every command: missing argument(s)")
            nevery = inumeric(args[i + 1])
            if nevery <= 0:
                raise LammpsError(f"Invalid run every argument: {nevery}")
            commands = args[i + 2:]
            if commands == ["NULL"]:
                commands = []
            i = len(args)
        else:
            raise LammpsError(f"Unknown run keyword: {key}")

    step = system.ntimestep
    if not upto:
        if nsteps_input < 0 or nsteps_input > MAXSMALLINT:
            raise LammpsError(f"Invalid run command N value: {nsteps_input}")
        nsteps = nsteps_input
    else:
        delta = nsteps_input - step
        if delta < 0 or delta > MAXSMALLINT:
            raise LammpsError(
                f"Invalid run command upto value: {nsteps_input}. Must be >= {step}")
        nsteps = delta
    if start is not None:
        if start < 0:
            raise LammpsError(f"Invalid run command start value: {start}")
        if start > step:
            raise LammpsError(
                f"Run command start value {start} is after start of run at step {step}")
    if stop is not None:
        if stop < 0:
            raise LammpsError(f"Invalid run command stop value: {stop}")
        if stop < step + nsteps:
            raise LammpsError(
                f"Run command stop value {stop} is before end of run at step {step + nsteps}")

    if nevery == 0:
        verlet.run(lmp, nsteps, begin=start, end=stop, pre=pre, post=post)
        return
    # chunks of nevery steps; the commands run after each chunk
    nleft = nsteps
    iteration = 0
    while nleft > 0 or iteration == 0:
        chunk = min(nleft, nevery)
        verlet.run(lmp, chunk, begin=start, end=stop, pre=pre or iteration == 0,
                   post=post or nleft <= chunk)
        for line in commands:
            lmp.command(line)
        nleft -= chunk
        iteration += 1
