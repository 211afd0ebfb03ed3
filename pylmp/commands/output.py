"""thermo, thermo_style, thermo_modify, dump, dump_modify, undump, write_dump
(src/output.cpp, src/write_dump.cpp)."""

from __future__ import annotations

import re

from ..arguments import missing
from ..errors import LammpsError, more_info
from ..numeric import inumeric
from ..registry import command, lookup_style

_DUMP_ID = re.compile(r"^[A-Za-z0-9_]+$")


@command("thermo")
def thermo(lmp, args: list[str]) -> None:
    lmp.schedule.set_thermo(args)


@command("thermo_style")
def thermo_style(lmp, args: list[str]) -> None:
    if not lmp.system.box.defined:
        raise LammpsError("Thermo_style command before simulation box is defined"
                          + more_info(33))
    lmp.schedule.create_thermo(args)


@command("thermo_modify")
def thermo_modify(lmp, args: list[str]) -> None:
    lmp.schedule.thermo.modify_params(args)


def _create_dump(lmp, args: list[str], every: int | None = None):
    """Output::add_dump's checks and construction: dump ID group style N file args."""
    dump_id, group, style_name = args[0], args[1], args[2]
    if lmp.schedule.find_dump(dump_id) is not None:
        raise LammpsError(f"Reuse of dump ID: {dump_id}")
    if lmp.system.groups.find(group) < 0:
        raise LammpsError(f"Could not find dump group ID: {group}")
    if every is None:
        every = inumeric(args[3])
        if every <= 0:
            raise LammpsError(f"Invalid dump frequency {every}")
        filename, rest = args[4], args[5:]
    else:
        filename, rest = args[3], args[4:]
    if not _DUMP_ID.match(dump_id):
        raise LammpsError(
            f"Dump ID {dump_id} must only have alphanumeric or underscore characters")
    cls = lookup_style("dump", style_name)
    return cls(lmp, dump_id, group, every, filename, rest)


@command("dump")
def dump(lmp, args: list[str]) -> None:
    if len(args) < 5:
        raise missing("dump")
    lmp.schedule.add_dump(_create_dump(lmp, args))


@command("dump_modify")
def dump_modify(lmp, args: list[str]) -> None:
    if len(args) < 2:
        raise missing("dump_modify")
    target = lmp.schedule.find_dump(args[0])
    if target is None:
        raise LammpsError(f"Could not find dump_modify ID: {args[0]}")
    target.modify_params(args[1:])


@command("undump")
def undump(lmp, args: list[str]) -> None:
    if len(args) != 1:
        raise LammpsError("Illegal undump command")
    lmp.schedule.delete_dump(args[0])


@command("write_dump")
def write_dump(lmp, args: list[str]) -> None:
    """write_dump group style file [args] [modify keyword value ...]: one snapshot now."""
    noinit = args[-1:] == ["noinit"]   # WriteDump: no system init, no warning
    if noinit:
        args = args[:-1]
    if len(args) < 3:
        raise missing("write_dump")
    modindex = args.index("modify") if "modify" in args else len(args)
    snapshot = _create_dump(lmp, ["WRITE_DUMP"] + args[:modindex], every=1)
    if args[1] in ("image", "cfg"):   # one snapshot: the '*' they need otherwise is not
        snapshot.multifile_override = True
    if modindex < len(args):
        snapshot.modify_params(args[modindex + 1:])
    if lmp.system.first_run and not noinit:
        lmp.out.warning("Calling write_dump before a full system init")
    try:
        snapshot.init()
        snapshot.write()
    finally:
        snapshot.close()
