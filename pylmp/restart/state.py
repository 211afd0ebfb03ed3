"""The restart state that is not the atoms' own columns: per-atom fix data and the pair's shear
history (LAMMPS's fix NEIGH_HISTORY per-atom partner lists), in the restart file's layout.

Per-atom fix data travel in the file as one ragged row of doubles per atom after the atom's
own 16 values: each fix's block starts with its own length. LAMMPS keeps the blocks it read in
``atom->extra`` until a fix with the same ID and style is defined (Modify::add_fix); pylmp keeps
them the same way, as an atoms column that grows, sorts and deletes with the atoms.
"""

from __future__ import annotations

import numpy as np

from .format import as_ubuf, from_ubuf

EXTRA_COLUMN = "restart:extra"
HISTORY_STYLE = "NEIGH_HISTORY"


def history_fix_id(pair) -> str:
    """PairGranHookeHistory's ``NEIGH_HISTORY_HH<instance>`` (instances counted per process)."""
    return f"NEIGH_HISTORY_HH{getattr(pair, 'instance', 0)}"


class Partners:
    """Touching partners per atom: atom owner_tags[a] has partners ptag[pfirst[a]:pfirst[a+1]]
    with values pvalue[...] (FixNeighHistory's npartner/partner/valuepartner)."""

    def __init__(self, owner_tags, pfirst, ptag, pvalue):
        self.owner_tags = np.asarray(owner_tags, np.int64)
        self.pfirst = np.asarray(pfirst, np.int64)
        self.ptag = np.asarray(ptag, np.int64)
        self.pvalue = np.asarray(pvalue, np.float64)

    @property
    def width(self) -> int:
        return self.pvalue.shape[1]

    def for_tags(self, tags: np.ndarray) -> Partners:
        """The same partner lists filed under ``tags`` (atoms without an entry have none)."""
        tags = np.asarray(tags, np.int64)
        counts_own = np.diff(self.pfirst)
        top = int(max(tags.max(initial=0), self.owner_tags.max(initial=0))) + 1
        where = np.full(top, -1, np.int64)
        where[self.owner_tags] = np.arange(len(self.owner_tags))
        src = where[tags]
        counts = np.where(src >= 0, counts_own[np.maximum(src, 0)], 0)
        pfirst = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        starts = np.where(src >= 0, self.pfirst[np.maximum(src, 0)], 0)
        gather = np.repeat(starts - pfirst[:-1], counts) + np.arange(pfirst[-1])
        return Partners(tags, pfirst, self.ptag[gather], self.pvalue[gather])


def current_partners(lmp, pair, borders: bool, keep: bool) -> tuple[Partners, int]:
    """FixNeighHistory::pre_exchange as its write_restart calls it before the file takes the
    per-atom data (src/fix_neigh_history.cpp), and the maxpartner it leaves for
    maxsize_restart: the touching pairs of the pair's last list with their current shear,
    the list's rows read as the atoms' rows are now, ghosts as write_restart's borders made
    them when ``borders`` (so a pair with a ghost that borders renumbered is filed under
    whichever atom holds that row now, as in LAMMPS). With no list built since the pair was
    defined (read_restart, then write_restart before any run) the loops find no pair and
    every atom's count is zeroed: the partners read from a restart file are dropped, from
    the file written and from the next run alike. ``keep`` (the write_restart command): the
    lists found are the atoms' own afterwards, and the next run's setup (which does not call
    pre_exchange) takes them, as the pair takes a restart file's."""
    from ..engine import neighbor_kernels as neigh_engine

    atoms = lmp.system.atoms
    nlist = pair.history_list
    if nlist is None:
        pair.restart_partners = None
        return Partners(atoms.id.copy(), np.zeros(atoms.n + 1, np.int64),
                        np.zeros(0, np.int64), np.zeros((0, pair.history_width))), 0
    src = _write_restart_ghosts(lmp, nlist) if borders else nlist.src
    n = atoms.n
    now = np.concatenate([atoms.id, atoms.id[neigh_engine.owners(src, n)]])
    tag = nlist.tag.astype(np.int64)
    if len(tag) < len(now):
        tag = now
    else:
        tag[: len(now)] = now
    pfirst, ptag, pvalue, maxpartner = neigh_engine.history_partners_stale(
        nlist.first, nlist.jlist, pair.touch, pair.shear, nlist.nlocal, nlist.newton, tag,
        src, n)
    partners = Partners(atoms.id.copy(), pfirst, ptag, pvalue)
    if keep:
        pair.restart_partners = partners
    return partners, int(maxpartner)


def _write_restart_ghosts(lmp, nlist) -> np.ndarray:
    """The ghosts' source rows after write_restart's comm->borders (CommBrick::borders over
    the atoms as they are now, with the list's ghost cutoff). A triclinic box or comm mode
    multi keeps the ghosts of the list's build (their borders are not redone here)."""
    from ..engine import neighbor_kernels as neigh_engine

    system = lmp.system
    box = system.box
    if box.triclinic or (nlist.multi and system.comm_mode == "multi"):
        return nlist.src
    maxneed = np.zeros(3, np.int64)
    for d in range(system.dimension):
        if box.boundary[d][0] == "p":
            maxneed[d] = int(nlist.cutghost / box.prd[d]) + 1
    atoms = system.atoms
    return neigh_engine.borders(atoms.x, atoms.n, box.lo, box.hi, box.prd,
                                np.full(3, nlist.cutghost), neigh_engine.NO_ROW_CUTS,
                                maxneed)[1]


# -- per-atom blocks ----------------------------------------------------------------------------
def history_block(partners: Partners) -> tuple[np.ndarray, np.ndarray]:
    """FixNeighHistory::pack_restart per atom: [length, npartner, (ID, values) ...]; returns
    (lengths per atom, the blocks concatenated)."""
    width = partners.width
    counts = np.diff(partners.pfirst)
    lengths = 2 + (width + 1) * counts
    n = len(counts)
    out = np.zeros(int(lengths.sum()))
    starts = np.concatenate([[0], np.cumsum(lengths)])[:-1].astype(np.int64)
    out[starts] = lengths
    out[starts + 1] = counts
    if partners.pfirst[-1]:
        owner = np.repeat(np.arange(n), counts)
        k = np.arange(partners.pfirst[-1]) - partners.pfirst[owner]
        base = starts[owner] + 2 + k * (width + 1)
        out[base] = as_ubuf(partners.ptag)
        for q in range(width):
            out[base + 1 + q] = partners.pvalue[:, q]
    return lengths, out


def fixed_block(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A fix's fixed-width per-atom values as [length, values...] per atom."""
    n, width = values.shape
    block = np.empty((n, width + 1))
    block[:, 0] = width + 1
    block[:, 1:] = values
    return np.full(n, width + 1, np.int64), block.ravel()


def block_offsets(extra: np.ndarray, nth: int) -> np.ndarray:
    """Per atom, where the nth block starts in its row of extra values (Fix::unpack_restart's
    skip over the blocks before it)."""
    offsets = np.zeros(extra.shape[0], np.int64)
    rows = np.arange(extra.shape[0])
    for _ in range(nth):
        offsets += extra[rows, offsets].astype(np.int64)
    return offsets


def unpack_fixed(extra: np.ndarray, nth: int, width: int) -> np.ndarray:
    rows = np.arange(extra.shape[0])
    start = block_offsets(extra, nth) + 1
    return np.stack([extra[rows, start + q] for q in range(width)], axis=1) if width else \
        np.zeros((extra.shape[0], 0))


def unpack_history(extra: np.ndarray, nth: int, width: int, tags: np.ndarray) -> Partners:
    """FixNeighHistory::unpack_restart for every atom."""
    n = extra.shape[0]
    rows = np.arange(n)
    start = block_offsets(extra, nth)
    counts = extra[rows, start + 1].astype(np.int64)
    pfirst = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    owner = np.repeat(rows, counts)
    k = np.arange(pfirst[-1]) - pfirst[owner]
    base = start[owner] + 2 + k * (width + 1)
    ptag = from_ubuf(extra[owner, base]) if len(owner) else np.zeros(0, np.int64)
    pvalue = np.stack([extra[owner, base + 1 + q] for q in range(width)], axis=1) \
        if len(owner) else np.zeros((0, width))
    return Partners(np.asarray(tags, np.int64).copy(), pfirst, ptag, pvalue)
