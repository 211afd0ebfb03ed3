"""compute ID group vcm/chunk chunkID: the center-of-mass velocity of each chunk of a compute
chunk/atom, over the group's atoms, a global array of Nchunk x 3 (src/compute_vcm_chunk.cpp);
compute com/chunk with velocities in place of positions."""

from __future__ import annotations

import numpy as np

from ...registry import style
from .com_chunk import ComputeCOMChunk


@style("compute", "vcm/chunk")
class ComputeVCMChunk(ComputeCOMChunk):
    def quantity(self) -> np.ndarray:
        a = self.system.atoms
        return a.v[:a.n]
