"""compute ID group coord/atom cutoff Rc [group group2] [typeN ...]: per atom of the group, how
many atoms of group2 (default all) of each type range lie closer than Rc; one range (all
types by default) gives a vector, several an array (src/compute_coord_atom.cpp).

The neighbors come from an occasional full list by type-pair cutoff plus skin, as LAMMPS's
(pylmp.styles.compute.occasional). The orientorder style needs compute orientorder/atom, which
pylmp does not model."""

from __future__ import annotations

import numpy as np

from ...engine import local_lists
from ...errors import LammpsError
from ...numeric import bounds, numeric
from ...registry import style
from .common import LammpsCompute
from .occasional import FullList, pair_cutforce


@style("compute", "coord/atom")
class ComputeCoordAtom(LammpsCompute):
    peratom_flag = True
    neighbor_request = True
    neighbor_full = True     # a full list without sizes (see Neighbor's info block)

    def settings(self, args):
        if len(args) < 2:
            raise LammpsError("Illegal compute coord/atom command")
        groups = self.system.groups
        self.jgroupbit = groups.bit("all")
        if args[0] == "cutoff":
            cutoff = numeric(args[1])
            self.cutsq = cutoff * cutoff
            iarg = 2
            if len(args) > 3 and args[2] == "group":
                if groups.find(args[3]) < 0:
                    raise LammpsError(f"Group ID {args[3]} requested by compute coord/atom "
                                      "does not exist")
                self.jgroupbit = groups.bit(args[3])
                iarg = 4
            ntypes = self.system.atoms.ntypes
            ranges = [bounds(word, 1, ntypes) for word in args[iarg:]] or [(1, ntypes)]
            for lo, hi in ranges:
                if lo > hi:
                    raise LammpsError("Illegal compute coord/atom command")
        elif args[0] == "orientorder":
            if len(args) != 3:
                raise LammpsError("Illegal compute coord/atom command")
            source = self.system.computes.get(args[1])
            if source is None:
                raise LammpsError(f"Could not find compute coord/atom compute ID {args[1]}")
            if source.style_name != "orientorder/atom":
                raise LammpsError(
                    f"Compute coord/atom compute ID {args[1]} is not orientorder/atom")
            raise LammpsError("compute coord/atom orientorder exists in LAMMPS but is not "
                              "modelled by pylmp (it needs compute orientorder/atom)")
        else:
            raise LammpsError("Invalid cstyle in compute coord/atom")
        self.typelo = np.array([lo for lo, _ in ranges], np.int64)
        self.typehi = np.array([hi for _, hi in ranges], np.int64)
        self.size_peratom_cols = 0 if len(ranges) == 1 else len(ranges)
        self._full = FullList()

    def init(self) -> None:
        super().init()
        pair = self.system.pair
        if pair is None:
            raise LammpsError("Compute coord/atom requires a pair style be defined")
        if np.sqrt(self.cutsq) > pair_cutforce(pair):
            raise LammpsError("Compute coord/atom cutoff is longer than pairwise cutoff")

    def compute_peratom(self) -> np.ndarray:
        system = self.system
        self.invoked_peratom = system.ntimestep
        nlist, first, jlist = self._full.current(self.lmp, "coord/atom")
        count = local_lists.count_coordination(
            first, jlist, nlist.xall, nlist.type, nlist.mask, nlist.nlocal, self.groupbit,
            self.jgroupbit, self.cutsq, self.typelo, self.typehi)
        return count[:, 0].copy() if self.size_peratom_cols == 0 else count

    def full_list_size(self) -> int:
        return self._full.size()
