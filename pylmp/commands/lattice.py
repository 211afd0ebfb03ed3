"""lattice style scale keyword values ..."""

from __future__ import annotations

from ..lattice import Lattice
from ..registry import command


@command("lattice")
def lattice(lmp, args: list[str]) -> None:
    system = lmp.system
    new = Lattice(args, system.dimension, system.units.style)
    system.lattice = new
    if new.style != "none":
        lmp.out.message(new.message())
