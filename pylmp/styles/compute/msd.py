"""compute ID group msd [com yes|no] [average yes|no]: the group's mean squared displacement
from each atom's unwrapped position when the compute was defined, a global vector (dx^2,
dy^2, dz^2, total) (src/compute_msd.cpp, 22 Jul 2025). ``com yes`` measures both positions
from the group's center of mass; ``average yes`` takes as reference the running mean of the
positions at every invocation. The references live in a fix STORE/ATOM (ID
``<compute ID>_COMPUTE_STORE``), as compute displace/atom keeps them, so restart files carry
them; the number of averaged samples is not kept, as LAMMPS does not keep it."""

from __future__ import annotations

import numpy as np

from ... import domain
from ...arguments import Words, options
from ...engine import sums
from ...errors import LammpsError
from ...group_motion import group_center_of_mass, group_mass
from ...registry import style
from .common import LammpsCompute
from .displace_atom import OriginalPositions, StoredOrigins


@style("compute", "msd")
class ComputeMSD(StoredOrigins, LammpsCompute):
    vector_flag = True
    size_vector = 4

    def settings(self, args):
        self.comflag = False
        self.avflag = False
        options(Words(args, "compute msd"),
                {"com": self._read_com, "average": self._read_average},
                "Unknown compute msd keyword: {word}")
        system = self.system
        if self.group in system.groups.dynamic:
            raise LammpsError("Compute msd is not compatible with dynamic groups")
        self.store = OriginalPositions.add_for(self)
        self.naverage = 0
        self.nmsd = 0
        self.masstotal = 0.0
        self.vector = np.zeros(4)
        if not self.store.restored:
            x, image, prd = domain.unwrap_operands(system)
            origins = x + image * prd
            if self.comflag:
                self.masstotal = group_mass(system, self.groupbit)
                origins -= group_center_of_mass(system, self.groupbit, self.masstotal)
            self.store.originate_group(origins, self.groupbit)

    def _read_com(self, words: Words) -> None:
        self.comflag = words.logical("compute msd com")

    def _read_average(self, words: Words) -> None:
        self.avflag = words.logical("compute msd average")

    def init(self) -> None:
        super().init()
        a = self.system.atoms
        self.nmsd = sums.count_group(a.mask[:a.n], self.groupbit)
        self.masstotal = group_mass(self.system, self.groupbit)

    def compute_vector(self) -> np.ndarray:
        system = self.system
        self.invoked_vector = system.ntimestep
        original = self.origins()
        cm = (group_center_of_mass(system, self.groupbit, self.masstotal) if self.comflag
              else np.zeros(3))
        if self.avflag:
            self.naverage += 1
        a = system.atoms
        n = a.n
        x, image, prd = domain.unwrap_operands(system)
        total = sums.msd_sums(x, image, prd, a.mask[:n], self.groupbit, cm, original,
                              self.naverage if self.avflag else 0)
        self.vector = total / self.nmsd if self.nmsd else total
        return self.vector
