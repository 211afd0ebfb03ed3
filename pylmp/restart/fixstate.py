"""Fix state read from a restart file, handed to fixes as the deck defines them again
(src/modify.cpp: read_restart, add_fix's "Resetting ... fix info from restart file", and
restart_deallocate at the next init).

A fix offers restart data through optional methods: ``restart_peratom_values() -> (n, k)``
array or None and ``restart_peratom_restore(values)``; ``restart_global_state() -> bytes`` and
``restart_global_restore(data)``; a fix whose per-atom blocks vary in length offers
``restart_peratom_blocks() -> (lengths, values, maxsize)`` and
``restart_peratom_unpack(extra, offsets)`` instead. The gran pair styles' shear history is
the per-atom data of LAMMPS's fix NEIGH_HISTORY_HH<instance>, restored when the pair is first
initialized.
"""

from __future__ import annotations

from . import state


class PendingFixInfo:
    """Modify's id/style/state lists of the restart file just read."""

    def __init__(self):
        self.global_records: list[list] = []    # [id, style, bytes, used]
        self.peratom_records: list[list] = []   # [id, style, maxsize, used]


def pending(system) -> PendingFixInfo | None:
    return getattr(system, "restart_pending", None)


def _extra(system):
    column = system.atoms.extra.get(state.EXTRA_COLUMN)
    return None if column is None else column[: system.atoms.n]


def _restore(lmp, fix_id: str, style: str, global_restore, peratom_restore) -> None:
    """Modify::add_fix's search of both lists for the ID and style of a new fix."""
    info = pending(lmp.system)
    if info is None:
        return
    for record in info.global_records:
        if not record[3] and record[0] == fix_id and record[1] == style:
            if global_restore is not None:
                global_restore(record[2])
            record[3] = True
            lmp.out.message("Resetting global fix info from restart file:\n"
                            f"  fix style: {style}, fix ID: {fix_id}")
    for nth, record in enumerate(info.peratom_records):
        if not record[3] and record[0] == fix_id and record[1] == style:
            extra = _extra(lmp.system)
            if peratom_restore is not None and extra is not None:
                peratom_restore(extra, nth)
            record[3] = True
            lmp.out.message("Resetting peratom fix info from restart file:\n"
                            f"  fix style: {style}, fix ID: {fix_id}")


def fix_added(lmp, fix) -> None:
    """A fix the deck just defined takes the state the file kept under its ID and style."""
    values = getattr(fix, "restart_peratom_restore", None)
    # a fix with blocks of per-atom length reads its own (restart_peratom_unpack)
    unpack = getattr(fix, "restart_peratom_unpack", None)

    def peratom(extra, nth):
        if unpack is not None:
            unpack(extra, state.block_offsets(extra, nth))
        elif values is not None:
            values(state.unpack_fixed(extra, nth, _width(extra, nth)))

    _restore(lmp, fix.id, fix.style_name, getattr(fix, "restart_global_restore", None),
             peratom)


def _width(extra, nth: int) -> int:
    """The width of the nth block (the same for every atom of a fixed-width fix)."""
    if extra.shape[0] == 0:
        return 0
    offsets = state.block_offsets(extra, nth)
    return int(extra[0, offsets[0]]) - 1


def pair_init(lmp, pair) -> None:
    """PairGranHookeHistory::init_style creating fix NEIGH_HISTORY_HH<n> the first time."""
    if getattr(pair, "history_fix_created", False):
        return
    pair.history_fix_created = True

    def peratom(extra, nth):
        pair.restart_partners = state.unpack_history(extra, nth, 3, lmp.system.atoms.id)

    _restore(lmp, state.history_fix_id(pair), state.HISTORY_STYLE, None, peratom)


def init_done(lmp) -> None:
    """Modify::init's restart_deallocate(1): report what no fix took, then forget it all."""
    system = lmp.system
    info = pending(system)
    if info is None:
        return
    for kind, records in (("global", info.global_records), ("peratom", info.peratom_records)):
        if not records:
            continue
        unused = [r for r in records if not r[3]]
        if not unused:
            lmp.out.message(f"All restart file {kind} fix info was re-assigned")
        else:
            lines = [f"Unused restart file {kind} fix info:"]
            lines += [f"  fix style: {r[1]}, fix ID: {r[0]}" for r in unused]
            lmp.out.message("\n".join(lines))
    system.restart_pending = None
    system.atoms.extra.pop(state.EXTRA_COLUMN, None)
