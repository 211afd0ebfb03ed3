"""fix ID group evaporate N M region seed [molecule yes/no]: every N steps, before the atoms
are exchanged, delete up to M atoms of the group that are in the region, chosen at random with
LAMMPS's Park-Miller stream (src/fix_evaporate.cpp); ``molecule yes`` deletes the whole
molecule of each chosen atom, counting all its atoms. The scalar is the count deleted so far.

As on one LAMMPS rank, each deleted atom's slot takes the current last atom, highest index
first, so the atoms' order (and every sum over them) stays LAMMPS's."""

from __future__ import annotations

import numpy as np

from ...arguments import TerseWords, options
from ...domain import _exchange_order as exchange_order
from ...engine.random_park import RanPark
from ...errors import LammpsError
from ...hooks import PRE_EXCHANGE
from ...numeric import inumeric, logical
from ...registry import style
from ..base import Fix

ILLEGAL = "Illegal fix evaporate command"
WARMUP = 30


@style("fix", "evaporate")
class FixEvaporate(Fix):
    hooks = (PRE_EXCHANGE,)
    scalar_flag = force_reneighbor = True   # global_freq 1, the default

    def settings(self, args):
        if len(args) < 4:
            raise LammpsError(ILLEGAL)
        self.nevery, self.nflux = inumeric(args[0]), inumeric(args[1])
        self.region_id = args[2]
        seed = inumeric(args[3])
        if self.nevery <= 0 or self.nflux <= 0:
            raise LammpsError(ILLEGAL)
        self.find_region(self.region_id)
        if seed <= 0:
            raise LammpsError(ILLEGAL)
        self.random = RanPark(seed)
        # the 22 Jul 2025 build discards the stream's first 30 numbers (its deletions match
        # only after 30 warm-up draws)
        for _ in range(WARMUP):
            self.random.uniform()
        self.molflag = False
        options(TerseWords(args, ILLEGAL, pos=4), {"molecule": self._read_molecule}, ILLEGAL)
        step = self.system.ntimestep
        self.next_reneighbor = (step // self.nevery) * self.nevery + self.nevery
        self.ndeleted = 0

    def _read_molecule(self, words) -> None:
        self.molflag = logical(words.word())

    def init(self) -> None:
        self.find_region(self.region_id)
        atoms = self.system.atoms
        group_atoms = (atoms.mask[: atoms.n] & self.groupbit) != 0
        # LAMMPS tests mask && firstgroupbit, true for any atom of the group
        if atoms.first_group is not None and group_atoms.any():
            raise LammpsError("Cannot evaporate atoms in atom_modify first group")
        molecule = atoms.optional("molecule")
        if not self.molflag and molecule is not None and (molecule[group_atoms] != 0).any():
            self.lmp.out.warning("Fix evaporate may delete atom with non-zero molecule ID")
        if self.molflag and molecule is None:
            raise LammpsError("Fix evaporate molecule requires atom attribute molecule")

    def pre_exchange(self) -> None:
        if self.system.ntimestep == self.next_reneighbor:
            self._evaporate()

    def _evaporate(self) -> None:
        system = self.system
        atoms = system.atoms
        n = atoms.n
        region = self.find_region(self.region_id)
        eligible = (atoms.mask[:n] & self.groupbit) != 0
        if eligible.any():
            region.prematch()
            eligible[eligible] = region.match_points(atoms.x[:n][eligible])
        candidates = list(np.flatnonzero(eligible))
        mark = np.zeros(n, np.bool_)
        ndel = (self._molecules(candidates, mark, atoms.optional("molecule")) if self.molflag
                else self._atoms(candidates, mark))
        self._delete(mark)
        self.ndeleted += ndel
        self.next_reneighbor = system.ntimestep + self.nevery

    def _atoms(self, candidates: list, mark: np.ndarray) -> int:
        """The atomic deletions: each draw picks one of the remaining candidates, whose place
        the last candidate takes."""
        nall, ndel = len(candidates), 0
        while nall and ndel < self.nflux:
            pick = int(nall * self.random.uniform())
            mark[candidates[pick]] = True
            candidates[pick] = candidates[nall - 1]
            ndel += 1
            nall -= 1
        return ndel

    def _molecules(self, candidates: list, mark: np.ndarray, molecule: np.ndarray) -> int:
        """The molecule deletions: the chosen atom's whole molecule (molecule ID 0: the atom
        alone) goes, and every candidate it took leaves the list."""
        ncount, ndel = len(candidates), 0
        while ncount and ndel < self.nflux:
            iatom = candidates[int(ncount * self.random.uniform())]
            imolecule = molecule[iatom]
            chosen = (molecule == imolecule) if imolecule else np.zeros(len(mark), np.bool_)
            chosen[iatom] = True
            mark |= chosen
            # the marked candidates leave as Comm::exchange compacts: the last fills each hole
            order, ncount = exchange_order(mark[candidates[:ncount]])
            candidates = [candidates[k] for k in order[:ncount]]
            ndel += int(chosen.sum())
        return ndel

    def _delete(self, mark: np.ndarray) -> None:
        """AtomVec::copy of the last atom into each marked slot, highest first."""
        marked = np.flatnonzero(mark)
        if not len(marked):
            return
        atoms = self.system.atoms
        order = np.arange(atoms.n)
        nlocal = atoms.n
        for i in marked[::-1]:
            nlocal -= 1
            order[i] = order[nlocal]
        atoms.permute(np.concatenate([order[:nlocal], marked]))
        atoms.n = nlocal

    def compute_scalar(self) -> float:
        return float(self.ndeleted)
