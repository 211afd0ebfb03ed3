"""compute ID group contact/atom [group2]: per atom, how many grains of group2 (default all)
touch it, rsq <= (radi + radj)^2, counted for atoms of the group, 0 for the others
(src/GRANULAR/compute_contact_atom.cpp, LAMMPS 22 Jul 2025 with its group2 argument).

The pairs come from an occasional half list (pylmp.styles.compute.occasional); with newton on
each pair is listed once and the counts of ghost images go back to their owners."""

from __future__ import annotations

import numpy as np

from ...engine import local_lists
from ...errors import LammpsError
from ...registry import style
from .common import LammpsCompute
from .occasional import HalfList, fold_ghost_rows


@style("compute", "contact/atom")
class ComputeContactAtom(LammpsCompute):
    peratom_flag = True
    neighbor_request = True

    def settings(self, args):
        if len(args) > 1:
            raise LammpsError("Illegal compute contact/atom command")
        groups = self.system.groups
        self.jgroupbit = groups.bit("all")
        if args:
            if groups.find(args[0]) < 0:
                raise LammpsError(f"Compute contact/atom group2 ID {args[0]} does not exist")
            self.jgroupbit = groups.bit(args[0])
        self._half = HalfList()

    def init(self) -> None:
        super().init()
        if self.system.pair is None:
            raise LammpsError("Compute contact/atom requires a pair style be defined")
        others = [c for c in self.system.computes.values()
                  if c.style_name == "contact/atom"]
        if len(others) > 1:
            self.lmp.out.warning("More than one compute contact/atom")

    def compute_peratom(self) -> np.ndarray:
        system = self.system
        self.invoked_peratom = system.ntimestep
        nlist, first, jlist = self._half.current(self.lmp, "contact/atom")
        contact = local_lists.count_contacts(first, jlist, nlist.xall, nlist.radius,
                                             nlist.mask, nlist.nlocal, self.groupbit,
                                             self.jgroupbit)
        if nlist.newton:
            return fold_ghost_rows(nlist, contact)
        return contact[: nlist.nlocal]
