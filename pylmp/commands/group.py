"""group ID style args: named sets of atoms as bits of the per-atom mask (LAMMPS's Group)."""

from __future__ import annotations

import re

import numpy as np

from ..arguments import missing
from ..errors import LammpsError
from ..numeric import inumeric
from ..registry import command, lookup_style
from ..styles.fix.group_dynamic import PREFIX
from ..system import mask_bit
from .region import find_region

MAX_GROUP = 32
COMPARISONS = ("<", "<=", ">", ">=", "==", "!=", "<>")
_REFUSE_DYNAMIC = {"subtract": "Cannot subtract dynamic groups",
                   "union": "Cannot union groups from a dynamic group",
                   "intersect": "Cannot intersect groups using a dynamic group"}


@command("group")
def group(lmp, args: list[str]) -> None:
    system = lmp.system
    system.require_box("Group")
    if len(args) < 2:
        raise missing("group")
    groups = system.groups
    atoms = system.atoms
    name, style = args[0], args[1]
    if style == "delete":
        if len(args) != 2:
            raise LammpsError("Illegal group delete command: too many arguments")
        index = groups.find(name)
        if index < 0:
            raise LammpsError(f"Could not find group delete group ID {name}")
        if index == 0:
            raise LammpsError("Cannot delete group all")
        for fix in system.fixes:
            if fix.group == name:
                raise LammpsError(
                    f"Cannot delete group {name} currently used by fix ID {fix.id}")
        for compute in system.computes.values():
            if compute.group == name:
                raise LammpsError(
                    f"Cannot delete group {name} currently used by compute ID {compute.id}")
        if atoms.first_group == name:
            raise LammpsError(f"Cannot delete group {name} currently used by atom_modify first")
        _make_static(system, name)
        groups.delete(name, atoms)
        return
    if style == "clear":
        index = groups.find(name)
        if index < 0:
            raise LammpsError(f"Could not find group clear group ID {name}")
        if index == 0:
            raise LammpsError("Cannot clear group all")
        atoms.mask[:] &= ~mask_bit(1 << index)
        return

    if style == "dynamic":
        _dynamic(lmp, args)
        return
    created = groups.find(name) < 0
    if created and sum(n is not None for n in groups.names) == MAX_GROUP:
        raise LammpsError(f"Too many groups (max {MAX_GROUP})")
    bit = groups.create(name)
    try:
        members = _members(lmp, args)
    except LammpsError:
        if created:
            groups.names[groups.find(name)] = None
        raise
    if members is not None:
        atoms.mask[members] |= mask_bit(bit)
    if name in groups.dynamic:
        lmp.out.message(f"dynamic group {name} defined")
        return
    count = int(np.count_nonzero(atoms.mask & mask_bit(bit)))
    lmp.out.message(f"{count} atoms in group {name}")


def _dynamic(lmp, args: list[str]) -> None:
    """group ID dynamic parent keyword value ...: the group's membership is set by an
    internal fix GROUP_ID on the parent group (src/group.cpp, pylmp.styles.fix.group_dynamic);
    defining it again replaces that fix, which then runs after the fixes defined before."""
    system = lmp.system
    groups = system.groups
    name = args[0]
    if len(args) < 4:
        raise LammpsError("Illegal group command")
    if args[2] == name:
        raise LammpsError("Group dynamic cannot reference itself")
    if groups.find(args[2]) < 0:
        raise LammpsError(f"Group dynamic parent group {args[2]} does not exist")
    if name == "all":
        raise LammpsError("Group all cannot be made dynamic")
    if groups.find(name) < 0 and sum(n is not None for n in groups.names) == MAX_GROUP:
        raise LammpsError(f"Too many groups (max {MAX_GROUP})")
    groups.create(name)
    _make_static(system, name)
    internal = lookup_style("fix", "GROUP")(lmp, PREFIX + name, args[2], args[3:])
    system.fixes.append(internal)
    groups.dynamic[name] = internal
    lmp.out.message(f"dynamic group {name} defined")


def _make_static(system, name: str) -> None:
    """A dynamic group's internal fix is deleted: its mask bits stay as last set."""
    internal = system.groups.dynamic.pop(name, None)
    if internal is not None:
        system.fixes.remove(internal)


def _members(lmp, args: list[str]):
    """Which atoms join the group (boolean array), or None for styles that add none."""
    system = lmp.system
    atoms = system.atoms
    groups = system.groups
    style = args[1]
    if style == "region":
        if len(args) != 3:
            raise LammpsError("Illegal group region command")
        region = find_region(lmp, args[2], f"Region {args[2]} for group region does not exist")
        return region.inside(atoms.x)
    if style == "empty":
        if len(args) != 2:
            raise LammpsError("Illegal group empty command")
        return None
    if style in ("type", "id", "molecule"):
        if len(args) < 3:
            raise missing(f"group {style}")
        if style == "molecule" and atoms.molecule is None:
            raise LammpsError("Group molecule command requires atom attribute molecule")
        values = {"type": atoms.type, "id": atoms.id, "molecule": atoms.molecule}[style]
        if len(args) > 3 and args[2] in COMPARISONS:
            return _compare(values, args)
        chosen = np.zeros(atoms.n, dtype=bool)
        for word in args[2:]:
            start, stop, delta = _range(word)
            chosen |= (values >= start) & (values <= stop) & ((values - start) % delta == 0)
        return chosen
    if style == "variable":
        variables = getattr(lmp, "variables", None)
        if len(args) < 3 or variables is None or not variables.exists(args[2]):
            word = args[2] if len(args) > 2 else ""
            raise LammpsError(f"Variable name {word} for group does not exist")
        if not variables.is_atom_style(args[2]):
            raise LammpsError(f"Variable {args[2]} for group is invalid style")
        return variables.compute_atom(args[2], 1) != 0.0
    if style == "include":
        if len(args) != 3:
            raise LammpsError("Illegal group include command")
        if args[2] == "molecule":
            if atoms.molecule is None:
                raise LammpsError(
                    "Group include molecule command requires atom attribute molecule")
            # Group::add_molecules: every atom whose molecule has a member in the group
            inside = (atoms.mask & mask_bit(groups.bit(args[0]))) != 0
            return np.isin(atoms.molecule, np.unique(atoms.molecule[inside]))
        raise LammpsError(f"Unknown group include keyword {args[2]}")
    if style in ("subtract", "union", "intersect"):
        minimum = 3 if style == "union" else 4
        if len(args) < minimum:
            raise missing(f"group {style}")
        bits = []
        for other in args[2:]:
            if groups.find(other) < 0:
                raise LammpsError(f"Group ID {other} does not exist")
            if other in groups.dynamic:
                raise LammpsError(_REFUSE_DYNAMIC[style])
            bits.append(mask_bit(groups.bit(other)))
        mask = atoms.mask
        if style == "union":
            return np.any([(mask & b) != 0 for b in bits], axis=0)
        if style == "intersect":
            return np.all([(mask & b) != 0 for b in bits], axis=0)
        # subtract: in the first group and in none of the others (checked on the mask as
        # it is while the group grows, as LAMMPS does when the group is one of them)
        bit = mask_bit(groups.bit(args[0]))
        mask[(mask & bits[0]) != 0] |= bit
        for b in bits[1:]:
            mask[(mask & b) != 0] &= ~bit
        return None
    if style == "static":
        if len(args) != 2:
            raise LammpsError("Illegal group static command")
        _make_static(system, args[0])
        return None
    raise LammpsError(f"Unknown group command keyword: {style}")


def _compare(values: np.ndarray, args: list[str]) -> np.ndarray:
    op = args[2]
    bound1 = inumeric(args[3])
    if op == "<>":
        if len(args) != 5:
            raise LammpsError("Illegal group command")
        bound2 = inumeric(args[4])
        return (values >= bound1) & (values <= bound2)
    if len(args) != 4:
        raise LammpsError("Illegal group command")
    return {"<": values < bound1, "<=": values <= bound1, ">": values > bound1,
            ">=": values >= bound1, "==": values == bound1, "!=": values != bound1}[op]


def _range(word: str) -> tuple[int, int, int]:
    """start[:stop[:delta]] as Group::assign reads a type or ID list entry."""
    first = word.split(":")[0]
    if not re.fullmatch(r"[+-]?\d+", first):
        raise LammpsError(
            f"Incorrect range string '{word}': Not a valid integer number: '{first}'")
    if re.fullmatch(r"-?\d+", word):
        start = stop = int(word)
        delta = 1
    elif re.fullmatch(r"-?\d+:-?\d+", word):
        start, stop = (int(p) for p in word.split(":"))
        delta = 1
    elif re.fullmatch(r"-?\d+:-?\d+:\d+", word):
        start, stop, delta = (int(p) for p in word.split(":"))
    else:
        raise LammpsError(f"Incorrect range string '{word}': Syntax error")
    if delta < 1:
        raise LammpsError("Illegal range increment value")
    return start, stop, delta
