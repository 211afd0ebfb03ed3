"""newton and comm_modify: Newton's third law across processors and what ghost atoms carry."""

from __future__ import annotations

from ..arguments import Words, options
from ..errors import LammpsError
from ..formatting import fmt
from ..numeric import bounds, logical, numeric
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
    (system.comm_cutoff), mode single|multi, cutoff/multi collections Rcomm, reduce/multi,
    group all (src/comm.cpp Comm::modify_params)."""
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
            if system.neighbor.style != "multi":
                raise LammpsError(
                    "Cannot use comm mode 'multi' without 'multi' style neighbor lists")
            system.comm_mode = "multi"
        elif value == "single":
            system.comm_mode = "single"
        else:
            raise LammpsError(f"Unknown comm_modify mode argument: {value}")

    def read_cutoff_multi(words: Words) -> None:
        if system.comm_mode != "multi":
            raise LammpsError("Use cutoff keyword to set cutoff in single mode")
        if not system.box.defined:
            raise LammpsError("Cannot set cutoff/multi before simulation box is defined")
        words.need(1, "comm_modify cutoff/multi")
        ranges = words.word()
        cut = numeric(words.peek())
        words.word()
        from ..neighbor import collection_count

        lo, hi = bounds(ranges, 1, collection_count(system))
        if cut < 0.0:
            raise LammpsError(f"Invalid cutoff {fmt(cut)} in comm_modify command")
        for c in range(lo - 1, hi):
            system.comm_cutoff_multi[c] = cut

    def read_reduce_multi(words: Words) -> None:
        if system.comm_mode != "multi":
            raise LammpsError("Use reduce/multi in mode multi only")
        system.comm_reduce_multi = True

    def read_group(words: Words) -> None:
        name = words.word("comm_modify group")
        if name != "all":
            raise LammpsError(
                "Comm_modify keyword group exists in LAMMPS but is not modelled by pylmp "
                "(pylmp models group all)")

    table = {"vel": read_vel, "cutoff": read_cutoff, "mode": read_mode,
             "cutoff/multi": read_cutoff_multi, "reduce/multi": read_reduce_multi,
             "group": read_group}
    options(Words(args, "comm_modify"), table, "Unknown comm_modify keyword: {word}")
