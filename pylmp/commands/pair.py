"""pair_style and pair_coeff (LAMMPS's Input::pair_style / Input::pair_coeff)."""

from __future__ import annotations

import re

from ..arguments import missing
from ..errors import LammpsError
from ..registry import command, lookup_style

_INTEGER = re.compile(r"^\d+$")


@command("pair_style")
def pair_style(lmp, args: list[str]) -> None:
    """pair_style none | style args: the same style as the current one only changes its
    settings (coefficients and contact history are kept); another style replaces it."""
    if not args:
        raise missing("pair_style")
    system = lmp.system
    name = args[0]
    if system.pair is not None and system.pair.name_given == name:
        system.pair.settings(args[1:])
        return
    if name == "none":
        system.pair = None
        return
    cls = lookup_style("pair", name)
    system.pair = None
    pair = cls(lmp, args[1:])
    pair.name_given = name
    system.pair = pair


@command("pair_coeff")
def pair_coeff(lmp, args: list[str]) -> None:
    """pair_coeff I J args: two plain type numbers are put in ascending order."""
    system = lmp.system
    system.require_box("Pair_coeff")
    if system.pair is None:
        raise LammpsError("Pair_coeff command without a pair style")
    if len(args) < 2:
        raise missing("pair_coeff")
    if _INTEGER.match(args[0]) and _INTEGER.match(args[1]) and int(args[1]) < int(args[0]):
        args = [args[1], args[0], *args[2:]]
    system.pair.coeff(args)
