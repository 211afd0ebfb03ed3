"""run N [upto] [start N] [stop N] [pre yes/no] [post yes/no] [every M cmd ...]
(src/run.cpp)."""

from __future__ import annotations

from .. import verlet
from ..arguments import Words, missing, options, value
from ..errors import LammpsError, more_info
from ..numeric import inumeric
from ..output import cite
from ..registry import command

MAXSMALLINT = 0x7FFFFFFF


@command("run")
def run(lmp, args: list[str]) -> None:
    if not args:
        raise missing("run")
    system = lmp.system
    if not system.box.defined:
        raise LammpsError("Run command before simulation box is defined" + more_info(33))
    nsteps_input = inumeric(args[0])
    settings = {"upto": False, "start": None, "stop": None, "pre": True, "post": True,
                "nevery": 0, "commands": []}

    def read_upto(words: Words) -> None:
        settings["upto"] = True

    def read_every(words: Words) -> None:
        words.need(2, "run every")
        nevery = words.int()
        if nevery <= 0:
            raise LammpsError(f"Invalid run every argument: {nevery}")
        commands = words.rest()
        settings["nevery"] = nevery
        settings["commands"] = [] if commands == ["NULL"] else commands

    options(Words(args, "run", pos=1),
            {"upto": read_upto, "every": read_every,
             **{key: value(settings, key, Words.int, f"run {key}") for key in ("start", "stop")},
             **{key: value(settings, key, Words.logical, f"run {key}") for key in ("pre", "post")}},
            "Unknown run keyword: {word}")
    upto, start, stop = settings["upto"], settings["start"], settings["stop"]
    pre, post = settings["pre"], settings["post"]
    nevery, commands = settings["nevery"], settings["commands"]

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

    cite.flush(lmp.out)   # Run::command: the citations of the commands so far, then init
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
