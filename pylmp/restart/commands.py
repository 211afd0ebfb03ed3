"""The write_restart, read_restart and restart commands (src/write_restart.cpp,
src/read_restart.cpp, Output::create_restart in src/output.cpp)."""

from __future__ import annotations

from ..errors import LammpsError
from ..numeric import inumeric
from ..registry import command
from . import read, write


def multiproc_options(words: list[str], multiproc: bool) -> bool:
    """WriteRestart::multiproc_options on one rank: fileper and nfile (one file either way),
    noinit; returns whether noinit was given."""
    noinit = False
    i = 0
    while i < len(words):
        key = words[i]
        if key in ("fileper", "nfile"):
            if i + 2 > len(words):
                raise LammpsError("Illegal write_restart command: missing argument(s)")
            if not multiproc:
                raise LammpsError(f"Cannot use write_restart {key} without % in restart "
                                  "file name")
            if inumeric(words[i + 1]) <= 0:
                # LAMMPS's own wording, the fileper typo and trailing colon included
                raise LammpsError(f"Invalue write_restart fileper value {words[i + 1]}:"
                                  if key == "fileper" else
                                  f"Invalid write_restart nfile value {words[i + 1]}")
            i += 2
        elif key == "noinit":
            noinit = True
            i += 1
        else:
            raise LammpsError(f"Unknown write_restart keyword: {key}")
    return noinit


@command("write_restart")
def write_restart(lmp, args: list[str]) -> None:
    """write_restart file [fileper N | nfile N | noinit]: after an init, atoms wrapped and
    exchanged as for write_data, the whole state to one file ('*': the step)."""
    from ..commands.data import prepare_for_output

    system = lmp.system
    system.require_box("Write_restart")
    if not args:
        raise LammpsError("Illegal write_restart command: missing argument(s)")
    path = args[0].replace("*", str(system.ntimestep), 1)
    if ".mpiio" in args[0]:
        raise LammpsError("MPI-IO files are no longer supported by LAMMPS")
    noinit = multiproc_options(args[1:], "%" in args[0])
    if not noinit:
        lmp.out.message("System init for write_restart ...")
        prepare_for_output(lmp, "restart")
    write.write(lmp, path, borders=not noinit, keep=True)


@command("read_restart")
def read_restart(lmp, args: list[str]) -> None:
    read.read_restart(lmp, args)


@command("restart")
def restart(lmp, args: list[str]) -> None:
    lmp.schedule.restart.create(args)
