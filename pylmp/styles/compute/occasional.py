"""The occasional neighbor lists of the analysis computes (contact/atom, coord/atom,
property/local), as LAMMPS's Neighbor::build_one gives them: built on the first invocation
after each reneighboring, from the positions at that time (owned atoms as they are now, ghosts
as the last forward communication left them), and reused until the next reneighboring.

A half list with sizes (contact/atom, property/local) is the pair style's own list when that
list has no shear history (LAMMPS copies it), else one built the same way. The full list of
coord/atom holds every owned atom's neighbors within the type-pair cutoff plus skin
(npair full/bin/atomonly)."""

from __future__ import annotations

import math

import numpy as np

from ...engine import local_lists
from ...engine import neighbor_kernels as neigh_engine
from ...errors import LammpsError


def current_list(lmp, what: str):
    """The run's neighbor list with owned rows refreshed (a compute between steps sees ghost
    atoms as the last step left them)."""
    nlist = lmp.neighbor.list
    if nlist is None:
        raise LammpsError(f"Compute {what} used before a run set up neighbor lists")
    nlist.refresh_owned(lmp.system.atoms)
    return nlist


class OccasionalList:
    """What the half and full lists share: the list of the last rebuild, kept until the next."""

    def __init__(self):
        self._built_on = None
        self._list = None

    def current(self, lmp, what: str):
        """The run's neighbor list (current_list) and this list's first, jlist from it."""
        nlist = current_list(lmp, what)
        first, jlist = self.get(lmp, nlist)
        return nlist, first, jlist


class HalfList(OccasionalList):
    """A compute's occasional half/size list. LAMMPS builds it over the bins of the last
    rebuild (atoms binned where they were then) with current distances, so the order of each
    atom's neighbors follows the old bins: the candidates are every atom of the stencil's bins
    at the rebuild positions (the perpetual list's search with an unbounded skin), kept when
    within radi + radj + skin now. (With newton on, ghosts in an atom's own bin are chosen by
    their rebuild positions rather than current ones: they differ only if such a ghost and the
    atom swapped sides in z, y or x since the rebuild.)"""

    def get(self, lmp, nlist):
        pair = lmp.system.pair
        if pair is not None and not pair.history:
            return nlist.first, nlist.jlist
        if self._built_on is not nlist:
            self._list = self._build(nlist)
            self._built_on = nlist
        return self._list

    @staticmethod
    def _build(nlist):
        if nlist.nsq:   # no bins: the order is the atoms' own
            first, jlist, _ = nlist.pairs(nlist.xall)
            return first, jlist
        first, jlist, _ = nlist.binned_pairs(nlist.xbuild, math.inf)
        if nlist.exclude_molecule is not None:
            first, jlist, _ = nlist.drop_molecule_pairs(first, jlist)
        return local_lists.within_size_cutoff(first, jlist, nlist.xall, nlist.radius,
                                               nlist.nlocal, nlist.skin)


class FullList(OccasionalList):
    """A compute's occasional full list by type-pair cutoffs (Neighbor's cutneighsq)."""

    def get(self, lmp, nlist):
        if self._built_on is not nlist:
            system = lmp.system
            pair = system.pair
            skin = lmp.neighbor.skin
            cut = np.sqrt(pair.cutsq)
            cutneigh = np.where(cut > 0.0, cut + skin, 0.0)
            ex_type, ex1, ex2 = nlist.exclusions
            self._list = local_lists.build_full(
                nlist.xall, nlist.type, nlist.mask, nlist.nlocal, cutneigh * cutneigh,
                float(cutneigh.max()) if cutneigh.size else 0.0, ex_type, ex1, ex2)
            if nlist.exclude_molecule is not None:
                self._list = nlist.drop_molecule_pairs(*self._list)[:2]
            self._built_on = nlist
        return self._list

    def size(self) -> int:
        return 0 if self._list is None else len(self._list[1])


def fold_ghost_rows(nlist, values: np.ndarray) -> np.ndarray:
    """Owned rows of a tally over owned and ghost rows, with the ghost rows added to their
    owners (reverse communication, as with newton on)."""
    owner = neigh_engine.owners(nlist.src, nlist.nlocal)
    local_lists.fold_ghosts(values, owner, nlist.nlocal)
    return values[: nlist.nlocal]


def pair_cutforce(pair) -> float:
    """Pair::cutforce: the largest type-pair cutoff."""
    return math.sqrt(float(pair.cutsq.max())) if pair.cutsq.size else 0.0
