"""Commands that tune LAMMPS's parallel performance (package, comm_style, suffix, timer) and
partition. ``package omp N`` sets the thread count of pylmp's parallel kernels, as
FixOMP's constructor (src/OPENMP/fix_omp.cpp) sets LAMMPS's; the other packages and the rest
change nothing here and are accepted with a one-line note so the deck runs unchanged.
(processors and balance, which LAMMPS runs on one rank with their own messages, have their
own modules.)"""

from __future__ import annotations

import re

from ..arguments import missing
from ..errors import LammpsError, Where
from ..numeric import bounds, inumeric, logical
from ..registry import command

_AFTER_THREE_WORDS = re.compile(r"\s*\S+\s+\S+\s+\S+\s+(.*)", re.DOTALL)
_MINIMUM_ARGS = {"package": 1, "comm_style": 1, "suffix": 1, "timer": 1}


def _note(lmp, name: str, args: list[str]) -> None:
    if len(args) < _MINIMUM_ARGS[name]:
        raise missing(name)
    lmp.out.message(f"pylmp: '{name}' tunes LAMMPS's parallel performance only; "
                    "pylmp runs one engine on one core and goes on without it")


_PACKAGES = ("gpu", "intel", "kokkos", "omp")


@command("package")
def package(lmp, args: list[str]) -> None:
    """Input::package (src/input.cpp): before the box, one of LAMMPS's accelerator packages."""
    if lmp.system.box.defined:
        raise LammpsError("Package command after simulation box is defined")
    if not args:
        raise missing("package")
    if args[0] not in _PACKAGES:
        raise LammpsError(f"Unknown package keyword: {args[0]}")
    if args[0] == "omp":
        _package_omp(lmp, args[1:])
    else:
        _note(lmp, "package", args)


def _package_omp(lmp, args: list[str]) -> None:
    """package omp N [neigh yes/no]: N threads (0: the count in use, LAMMPS's OpenMP default);
    pylmp's neighbor build is serial either way, the message is LAMMPS's."""
    from ..engine import jit

    if not args:
        raise LammpsError("Illegal package omp command")
    nthreads = jit.threads() if args[0] == "0" else inumeric(args[0])
    if nthreads < 1:
        raise LammpsError("Illegal number of OpenMP threads requested")
    threaded_neighbor = True
    rest = args[1:]
    while rest:
        if rest[0] != "neigh" or len(rest) < 2:
            raise LammpsError("Illegal package omp command")
        threaded_neighbor = logical(rest[1])
        rest = rest[2:]
    if nthreads != jit.threads():
        nthreads = jit.use_threads(nthreads)
        lmp.out.message(f"set {nthreads} OpenMP thread(s) per MPI task")
    mode = "multi-threaded" if threaded_neighbor else "serial"
    lmp.out.message(f"using {mode} neighbor list subroutines")


@command("comm_style")
def comm_style(lmp, args: list[str]) -> None:
    if args and args[0] not in ("brick", "tiled"):
        raise LammpsError(f"Unknown comm_style argument: {args[0]}")
    _note(lmp, "comm_style", args)
    lmp.system.comm_style = args[0]   # balance and fix balance rcb need the tiled style


@command("suffix")
def suffix(lmp, args: list[str]) -> None:
    _note(lmp, "suffix", args)


@command("timer")
def timer(lmp, args: list[str]) -> None:
    _note(lmp, "timer", args)


@command("partition")
def partition(lmp, args: list[str]) -> None:
    """partition yes|no N command ...: pylmp is partition 1 of 1."""
    if len(args) < 3:
        raise missing("partition")
    if args[0] not in ("yes", "no"):
        raise LammpsError(f"Unknown partition keyword: {args[0]}")
    lo, hi = bounds(args[1], 1, 1)
    inside = lo <= 1 <= hi
    if inside == (args[0] == "yes"):
        # LAMMPS runs the rest of the line as it was written, from its fourth word on
        where = lmp.where
        rest = _AFTER_THREE_WORDS.match(where.text).group(1)
        lmp.one(rest, Where(where.file, where.line, rest))
