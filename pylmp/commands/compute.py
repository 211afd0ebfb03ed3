"""compute, uncompute, compute_modify (src/modify.cpp add_compute/delete_compute/
modify_compute and Compute::modify_params)."""

from __future__ import annotations

import re

from ..arguments import Words, missing, options_or
from ..errors import LammpsError
from ..registry import command, lookup_style

_COMPUTE_ID = re.compile(r"^[A-Za-z0-9_]+$")


def create_compute(lmp, args: list[str]):
    """Modify::add_compute: a new compute, stored by ID in input order."""
    if len(args) < 3:
        raise missing("compute")
    compute_id, group, style_name = args[0], args[1], args[2]
    system = lmp.system
    if compute_id in system.computes:
        raise LammpsError(f"Reuse of compute ID '{compute_id}'")
    cls = lookup_style("compute", style_name)
    if not _COMPUTE_ID.match(compute_id):
        raise LammpsError(
            f"Compute ID {compute_id} must only have alphanumeric or underscore characters")
    if system.groups.find(group) < 0:
        raise LammpsError(f"Group ID {group} requested by compute {style_name} does not exist")
    compute = cls(lmp, compute_id, group, args[3:])
    system.computes[compute_id] = compute
    return compute


def _with_thermo_computes(lmp) -> None:
    """The output schedule (built on first use) creates thermo_temp, thermo_press and
    thermo_pe; LAMMPS has them from the start, before any compute of the deck."""
    lmp.schedule


@command("compute")
def compute(lmp, args: list[str]) -> None:
    _with_thermo_computes(lmp)
    create_compute(lmp, args)


@command("uncompute")
def uncompute(lmp, args: list[str]) -> None:
    _with_thermo_computes(lmp)
    if len(args) != 1:
        raise LammpsError("Illegal uncompute command")
    if args[0] not in lmp.system.computes:
        raise LammpsError(f"Could not find compute ID {args[0]} to delete")
    release = getattr(lmp.system.computes.pop(args[0]), "release", None)
    if release is not None:   # a compute that added a fix deletes it (compute displace/atom)
        release()


@command("compute_modify")
def compute_modify(lmp, args: list[str]) -> None:
    """The keywords every compute takes (extra/dof, dynamic/dof); any other keyword goes to
    the compute's own ``modify_param(words) -> count`` (0: not one of its keywords)."""
    _with_thermo_computes(lmp)
    if len(args) < 2:
        raise missing("compute_modify")
    target = lmp.system.computes.get(args[0])
    if target is None:
        raise LammpsError(f"Could not find compute_modify ID {args[0]}")

    def read_extra_dof(key: str):
        def read(words: Words) -> None:
            target.extra_dof = words.float(f"compute_modify {key}")
        return read

    def read_dynamic(words: Words) -> None:
        target.dynamic_user = words.logical("compute_modify dynamic/dof")

    def style_keyword(words: Words) -> None:
        used = target.modify_param(words.ahead())
        if used == 0:
            raise LammpsError(f"Compute {target.id} {target.style_name} does not support "
                              f"compute_modify {words.peek()} command")
        words.take(used)

    options_or(Words(args, "compute_modify", pos=1),
               {"extra/dof": read_extra_dof("extra/dof"), "extra": read_extra_dof("extra"),
                "dynamic/dof": read_dynamic}, style_keyword)
