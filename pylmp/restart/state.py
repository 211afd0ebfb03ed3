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


def current_partners(pair, atoms) -> Partners | None:
    """FixNeighHistory::pre_exchange now (as post_run does between runs): the touching pairs of
    the pair's last list with their current shear, filed under the atoms as they are now."""
    from ..engine import neighbor_kernels as neigh_engine

    nlist = pair.history_list
    if nlist is None:
        pending = getattr(pair, "restart_partners", None)
        return None if pending is None else pending.for_tags(atoms.id)
    tags = atoms.id
    top = int(max(tags.max(initial=0), nlist.tag.max(initial=0))) + 1
    row_of_tag = np.full(top, -1, np.int64)
    row_of_tag[tags] = np.arange(atoms.n)
    pfirst, ptag, pvalue = neigh_engine.history_partners(
        nlist.first, nlist.jlist, pair.touch, pair.shear, nlist.tag, nlist.nlocal,
        nlist.newton, row_of_tag, atoms.n)
    return Partners(tags.copy(), pfirst, ptag, pvalue)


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
