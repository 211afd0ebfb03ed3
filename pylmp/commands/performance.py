"""Commands that only tune LAMMPS's parallel performance (package, comm_style, suffix, timer)
and partition. pylmp runs one engine on one core, so they change nothing here; each is
accepted with a one-line note so the deck runs unchanged. (processors and balance, which
LAMMPS runs on one rank with their own messages, have their own modules.)"""

from __future__ import annotations

import re

from ..arguments import missing
from ..errors import LammpsError, Where
from ..numeric import bounds
from ..registry import command

_AFTER_THREE_WORDS = re.compile(r"\s*\S+\s+\S+\s+\S+\s+(.*)", re.DOTALL)
_MINIMUM_ARGS = {"package": 1, "comm_style": 1, "suffix": 1, "timer": 1}


def _note(lmp, name: str, args: list[str]) -> None:
    if len(args) < _MINIMUM_ARGS[name]:
        raise missing(name)
    lmp.out.message(f"pylmp: '{name}' tunes LAMMPS's parallel performance only; "
                    "pylmp runs one engine on one core and goes on without it")


@command("package")
def package(lmp, args: list[str]) -> None:
    _note(lmp, "package", args)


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
