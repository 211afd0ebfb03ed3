"""pair_style gran/hooke/history: Hookean contacts with a tangential spring that remembers the
shear displacement of each contact (src/GRANULAR/pair_gran_hooke_history.cpp)."""

from __future__ import annotations

import numpy as np

from ...engine import contact
from ...registry import style
from .gran_common import GranularPair


@style("pair", "gran/hooke/history")
class PairGranHookeHistory(GranularPair):
    history = True

    def kernel(self, nlist, fall, tall, shearupdate: bool, tally: bool) -> None:
        contact.shear_history(nlist.xall, nlist.vall, nlist.wall, nlist.radius, nlist.rmass,
                              nlist.mask, nlist.nlocal, nlist.first, nlist.jlist, self.shear,
                              self.touch, fall, tall, self.kn, self.kt, self.gamman,
                              self.gammat, self.xmu, self.dt, self.freeze_bit, nlist.newton,
                              self.limit_damping, shearupdate, self.hertz, self.virial)

    def single(self, nlist, pi, pj, rsq):
        fforce = np.zeros(len(pi))
        svector = np.zeros((len(pi), self.single_extra))
        contact.history_single(nlist.xall, nlist.vall, nlist.wall, nlist.radius, nlist.rmass,
                               nlist.mask, pi, pj, rsq, self.pair_shears(nlist, pi, pj),
                               fforce, svector, self.kn, self.kt, self.gamman, self.gammat,
                               self.xmu, self.freeze_bit, self.limit_damping, self.hertz)
        return fforce, svector
