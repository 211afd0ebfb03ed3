"""newton and comm_modify: Newton's third law across processors and what ghost atoms carry."""

from __future__ import annotations

from ..arguments import Words, options
from ..errors import LammpsError
from ..formatting import fmt
from ..numeric import logical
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

    def read_vel(words: Words) -> None:
        system.comm_vel = words.logical("comm_modify vel")

    def read_cutoff(words: Words) -> None:
        cut = words.float("comm_modify cutoff")
        if cut < 0.0:
            raise LammpsError(f"Invalid cutoff {fmt(cut)} in comm_modify command")
        system.comm_cutoff = cut

    def read_mode(words: Words) -> None:
        value = words.word("comm_modify mode")
        if value == "multi":
            raise LammpsError("Cannot use comm mode 'multi' without 'multi' style neighbor lists")
        if value != "single":
            raise LammpsError(f"Unknown comm_modify mode argument: {value}")

    def not_modelled(key: str):
        def read(words: Words) -> None:
            if key != "vel/multi":
                words.need(1, f"comm_modify {key}")
            raise LammpsError(
                f"Comm_modify keyword {key} exists in LAMMPS but is not modelled by pylmp")
        return read

    table = {"vel": read_vel, "cutoff": read_cutoff, "mode": read_mode}
    table.update({key: not_modelled(key)
                  for key in ("group", "cutoff/multi", "reduce/multi", "vel/multi")})
    options(Words(args, "comm_modify"), table, "Unknown comm_modify keyword: {word}")
