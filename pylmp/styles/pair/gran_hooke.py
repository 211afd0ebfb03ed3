"""pair_style gran/hooke: Hookean contacts with tangential damping and no shear history
(src/GRANULAR/pair_gran_hooke.cpp)."""

from __future__ import annotations

import numpy as np

from ...engine import contact
from ...registry import style
from .gran_common import GranularPair


@style("pair", "gran/hooke")
class PairGranHooke(GranularPair):
    virial_fdotr = True

    def kernel(self, nlist, fall, tall, shearupdate: bool, tally: bool) -> None:
        contact.hooke(nlist.xall, nlist.vall, nlist.wall, nlist.radius, nlist.rmass,
                      nlist.mask, nlist.nlocal, nlist.first, nlist.jlist, fall, tall,
                      self.kn, self.gamman, self.gammat, self.xmu, self.freeze_bit,
                      nlist.newton, self.limit_damping, self.virial, tally)

    def single(self, nlist, pi, pj, rsq):
        fforce = np.zeros(len(pi))
        svector = np.zeros((len(pi), self.single_extra))
        contact.hooke_single(nlist.xall, nlist.vall, nlist.wall, nlist.radius, nlist.rmass,
                             nlist.mask, pi, pj, rsq, fforce, svector, self.kn, self.gamman,
                             self.gammat, self.xmu, self.freeze_bit, self.limit_damping)
        return fforce, svector
