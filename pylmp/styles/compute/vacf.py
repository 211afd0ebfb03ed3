"""compute ID group vacf: the group's velocity auto-correlation, a global vector (vx*vx0,
vy*vy0, vz*vz0, total) averaged over the group's atoms, with v0 each atom's velocity when the
compute was defined (src/compute_vacf.cpp, 22 Jul 2025). The original velocities live in a
fix STORE/ATOM (ID ``<compute ID>_COMPUTE_STORE``), so restart files carry them; an atom
created later takes its velocity as made."""

from __future__ import annotations

import numpy as np

from ...engine import sums
from ...registry import style
from .common import LammpsCompute
from .displace_atom import OriginalPositions, StoredOrigins


class OriginalVelocities(OriginalPositions):
    """The STORE/ATOM 3 0 0 1 of compute vacf: each atom's original velocity."""

    def originate_new_atoms(self) -> None:
        """ComputeVACF::set_arrays for the atoms created since the last look."""
        original, known = self.arrays()
        if known.all():
            return
        new = ~known
        original[new] = self.system.atoms.v[: len(known)][new]
        known[new] = True


@style("compute", "vacf")
class ComputeVACF(StoredOrigins, LammpsCompute):
    vector_flag = True
    size_vector = 4
    extvector = False
    illegal_command = "Compute vacf does not accept any arguments"
    missing_store = "Could not find compute vacf fix ID {id}"

    def settings(self, args):
        super().settings(args)
        self.store = OriginalVelocities.add_for(self)
        self.nvacf = 0
        self.vector = np.zeros(4)
        if not self.store.restored:
            self.store.originate_group(self.system.atoms.v, self.groupbit)

    def init(self) -> None:
        super().init()
        a = self.system.atoms
        self.nvacf = sums.count_group(a.mask[:a.n], self.groupbit)

    def compute_vector(self) -> np.ndarray:
        system = self.system
        self.invoked_vector = system.ntimestep
        original = self.origins()
        a = system.atoms
        n = a.n
        total = sums.vacf_sums(a.v[:n], original, a.mask[:n], self.groupbit)
        self.vector = total / self.nvacf if self.nvacf else total
        return self.vector
