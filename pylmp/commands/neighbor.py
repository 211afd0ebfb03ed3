"""neighbor and neigh_modify (LAMMPS's Neighbor::set / Neighbor::modify_params); the settings
live in lmp.system.neighbor and take effect at the next run."""

from __future__ import annotations

from ..errors import LammpsError
from ..numeric import inumeric, logical, numeric
from ..registry import command


@command("neighbor")
def neighbor(lmp, args: list[str]) -> None:
    """neighbor skin style: style bin or nsq (the lists are the same; nsq only changes what
    the info block reports)."""
    if len(args) != 2:
        raise LammpsError(
            f"Illegal neighbor command: expected 2 arguments but found {len(args)}")
    settings = lmp.system.neighbor
    skin = numeric(args[0])
    if skin < 0.0:
        raise LammpsError(f"Invalid neighbor argument: {args[0]}")
    if args[1] in ("multi", "multi/old"):
        raise LammpsError(
            f"Neighbor style {args[1]} exists in LAMMPS but is not modelled by pylmp "
            "(pylmp models bin and nsq)")
    if args[1] not in ("bin", "nsq"):
        raise LammpsError(f"Unknown neighbor {args[0]} argument: {args[1]}")
    settings.skin = skin
    settings.style = args[1]


def _value(args: list[str], i: int, what: str) -> str:
    if i + 2 > len(args):
        raise LammpsError(f"Illegal neigh_modify {what} command: missing argument(s)")
    return args[i + 1]


@command("neigh_modify")
def neigh_modify(lmp, args: list[str]) -> None:
    """every N, delay N, check yes/no, once yes/no, page N, one N, binsize X,
    exclude type I J | group G1 G2 | none."""
    system = lmp.system
    s = system.neighbor
    i = 0
    while i < len(args):
        key = args[i]
        if key == "every":
            s.every = inumeric(_value(args, i, key))
            if s.every <= 0:
                raise LammpsError(f"Invalid neigh_modify every argument: {s.every}")
            i += 2
        elif key == "delay":
            s.delay = inumeric(_value(args, i, key))
            if s.delay < 0:
                raise LammpsError(f"Invalid neigh_modify delay argument: {s.delay}")
            i += 2
        elif key == "check":
            s.check = logical(_value(args, i, key))
            i += 2
        elif key == "once":
            s.once = logical(_value(args, i, key))
            i += 2
        elif key == "page":
            s.page = inumeric(_value(args, i, key))
            i += 2
        elif key == "one":
            s.one = inumeric(_value(args, i, key))
            i += 2
        elif key == "binsize":
            binsize = numeric(_value(args, i, key))
            s.binsize = binsize if binsize > 0.0 else 0.0
            i += 2
        elif key == "exclude":
            i = _exclude(lmp, args, i)
        elif key == "include":
            group = _value(args, i, key)
            if system.groups.find(group) < 0:
                raise LammpsError(f"Invalid include keyword: group {group} not found")
            raise LammpsError("Invalid include keyword: atom_modify first command must be used")
        elif key in ("cluster", "collection/type", "collection/interval"):
            raise LammpsError(
                f"Neigh_modify keyword {key} exists in LAMMPS but is not modelled by pylmp")
        else:
            raise LammpsError(f"Unknown neigh_modify keyword: {key}")


def _exclude(lmp, args: list[str], i: int) -> int:
    system = lmp.system
    s = system.neighbor
    kind = _value(args, i, "exclude")
    if kind == "type":
        if i + 4 > len(args):
            raise LammpsError("Illegal neigh_modify exclude type command: missing argument(s)")
        s.exclude_types.append((inumeric(args[i + 2]), inumeric(args[i + 3])))
        return i + 4
    if kind == "group":
        if i + 4 > len(args):
            raise LammpsError(
                "Illegal neigh_modify exclude group command: missing argument(s)")
        for name in args[i + 2: i + 4]:
            if system.groups.find(name) < 0:
                raise LammpsError(f"Invalid exclude group keyword: group {name} not found")
        s.exclude_groups.append((system.groups.bit(args[i + 2]), system.groups.bit(args[i + 3])))
        return i + 4
    if kind in ("molecule/inter", "molecule/intra"):
        if i + 3 > len(args):
            raise LammpsError(
                "Illegal neigh_modify exclude molecule command: missing argument(s)")
        raise LammpsError("Neigh_modify exclude molecule requires atom attribute molecule")
    if kind == "none":
        s.exclude_types.clear()
        s.exclude_groups.clear()
        return i + 2
    raise LammpsError(f"Unknown neigh_modify exclude keyword: {kind}")
