"""fix, unfix, fix_modify (src/modify.cpp add_fix/delete_fix/modify_fix, src/fix.cpp
modify_params); the fixes' share of the thermo energy is in pylmp.fix_energy."""

from __future__ import annotations

import re

from ..arguments import Words, missing, options_or
from ..errors import LammpsError
from ..numeric import inumeric
from ..registry import command, lookup_style, strip_suffix
from ..restart import fixstate

_FIX_ID = re.compile(r"^[A-Za-z0-9_]+$")
# fix styles LAMMPS lets a deck define before the box exists (Modify::add_fix's exceptions)
_BEFORE_BOX = ("property/atom",)


@command("fix")
def fix(lmp, args: list[str]) -> None:
    """fix ID group style args: a new fix appended in input order, or, for an existing ID, a
    fix of the same style built in its place (it keeps its position among the hooks)."""
    if len(args) < 3:
        raise missing("fix")
    fix_id, group, style_name = args[0], args[1], args[2]
    system = lmp.system
    if strip_suffix(style_name) not in _BEFORE_BOX:
        system.require_box(f"Fix {style_name}")
    if system.groups.find(group) < 0:
        raise LammpsError(f"Could not find fix group ID {group}")
    old = system.find_fix(fix_id)
    if old is not None and strip_suffix(style_name) != old.style_name:
        raise LammpsError("Replacing a fix, but new style != old style")
    cls = lookup_style("fix", style_name)
    if not _FIX_ID.match(fix_id):
        raise LammpsError("Fix ID must be alphanumeric or underscore characters")
    new = cls(lmp, fix_id, group, args[3:])
    if old is None:
        system.fixes.append(new)
    else:
        old.unfix()
        system.fixes[system.fixes.index(old)] = new
    fixstate.fix_added(lmp, new)


@command("unfix")
def unfix(lmp, args: list[str]) -> None:
    if len(args) != 1:
        raise LammpsError("Illegal unfix command")
    system = lmp.system
    old = system.find_fix(args[0])
    if old is None:
        raise LammpsError(f"Could not find fix ID {args[0]} to delete")
    old.unfix()
    system.fixes.remove(old)


@command("fix_modify")
def fix_modify(lmp, args: list[str]) -> None:
    words = Words(args, "fix_modify")
    words.need(2)
    fix_id = words.word()
    target = lmp.system.find_fix(fix_id)
    if target is None:
        raise LammpsError(f"Could not find fix_modify ID {fix_id}")
    modify_params(target, words.rest())


def modify_params(fix, words: list[str]) -> None:
    """The keywords every fix takes (Fix::modify_params); any other keyword goes to the fix's
    own ``modify_param(words) -> count`` (0: not one of its keywords)."""

    def read_dynamic(words: Words) -> None:
        fix.dynamic = words.logical("fix_modify dynamic/dof")

    def read_energy(words: Words) -> None:
        fix.thermo_energy = words.logical("fix_modify energy")
        if fix.thermo_energy and not getattr(fix, "energy_global_flag", False):
            raise _unsupported(fix, "energy")

    def read_virial(words: Words) -> None:
        thermo_virial = words.logical("fix_modify virial")
        if thermo_virial and not getattr(fix, "virial_global_flag", False):
            raise _unsupported(fix, "virial")
        if getattr(fix, "virial_modelled", False):
            fix.thermo_virial = thermo_virial
        elif thermo_virial:
            # no other fix adds to the pressure in pylmp
            raise LammpsError("fix_modify virial yes exists in LAMMPS but is not modelled by pylmp")

    def read_respa(words: Words) -> None:
        value = words.word("fix_modify respa")
        if not getattr(fix, "respa_level_support", False):
            raise LammpsError("Illegal fix_modify respa command")
        # only run_style respa reads the level; pylmp runs verlet, where it has no effect in
        # LAMMPS either
        fix.respa_level = inumeric(value) - 1

    def style_keyword(words: Words) -> None:
        used = fix.modify_param(words.ahead())
        if used == 0:
            raise _unsupported(fix, words.peek())
        words.take(used)

    options_or(Words(words, "fix_modify"),
               {"dynamic/dof": read_dynamic, "energy": read_energy, "virial": read_virial,
                "respa": read_respa}, style_keyword)


def _unsupported(fix, key: str) -> LammpsError:
    return LammpsError(f"Fix {fix.id} {fix.style_name} does not support fix_modify {key} "
                       "command")
