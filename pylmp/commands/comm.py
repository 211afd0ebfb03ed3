"""newton and comm_modify: Newton's third law across processors and what ghost atoms carry."""

from __future__ import annotations

from ..errors import LammpsError
from ..formatting import fmt
from ..numeric import logical, numeric
from ..registry import command


@command("newton")
def newton(lmp, args: list[str]) -> None:
    if len(args) not in (1, 2):
        raise LammpsError("Illegal newton command")
    system = lmp.system
    pair = logical(args[0])
    bond = logical(args[1]) if len(args) == 2 else pair
    if system.box.defined and bond != system.newton_bond:
        raise LammpsError("Newton bond change after simulation box is defined")
    system.newton_pair = pair
    system.newton_bond = bond


@command("comm_modify")
def comm_modify(lmp, args: list[str]) -> None:
    """vel yes|no (ghost atoms carry velocities: system.comm_vel), cutoff Rcomm
    (system.comm_cutoff), mode single."""
    system = lmp.system
    i = 0
    while i < len(args):
        key = args[i]
        if key in ("vel", "cutoff", "mode", "group", "cutoff/multi", "reduce/multi"):
            if i + 2 > len(args):
                raise LammpsError(f"Illegal comm_modify {key} command: missing argument(s)")
        if key == "vel":
            system.comm_vel = logical(args[i + 1])
            i += 2
        elif key == "cutoff":
            cut = numeric(args[i + 1])
            if cut < 0.0:
                raise LammpsError(f"Invalid cutoff {fmt(cut)} in comm_modify command")
            system.comm_cutoff = cut
            i += 2
        elif key == "mode":
            value = args[i + 1]
            if value == "multi":
                raise LammpsError(
                    "Cannot use comm mode 'multi' without 'multi' style neighbor lists")
            if value != "single":
                raise LammpsError(f"Unknown comm_modify mode argument: {value}")
            i += 2
        elif key in ("group", "cutoff/multi", "reduce/multi", "vel/multi"):
            raise LammpsError(
                f"Comm_modify keyword {key} exists in LAMMPS but is not modelled by pylmp")
        else:
            raise LammpsError(f"Unknown comm_modify keyword: {key}")
