"""compute ID group com/chunk chunkID: the center of mass (unwrapped) of each chunk of a compute
chunk/atom, over the group's atoms, a global array of Nchunk x 3 (src/compute_com_chunk.cpp);
a chunk without mass gives 0. With the chunk/atom ``ids once``, the chunks' masses are taken
once, at the first run's setup, as LAMMPS takes them."""

from __future__ import annotations

import numpy as np

from ...arguments import missing
from ...errors import LammpsError
from ...group_motion import unmap
from ...registry import style
from .common import LammpsCompute
from .reduce_chunk import chunk_compute


@style("compute", "com/chunk")
class ComputeCOMChunk(LammpsCompute):
    array_flag = True
    size_array_cols = 3
    size_array_rows_variable = True

    def settings(self, args):
        if not args:
            raise missing(f"compute {self.style_name}")
        if len(args) != 1:
            raise LammpsError(f"Illegal compute {self.style_name} command")
        self.idchunk = args[0]
        chunk_compute(self.lmp, self.idchunk, f"compute {self.style_name}")
        self.array = np.zeros((0, 3))
        self.masstotal = np.zeros(0)
        self.firstflag = True
        self.massneed = True

    def init(self) -> None:
        super().init()
        self.cchunk = chunk_compute(self.lmp, self.idchunk, f"compute {self.style_name}")

    def setup(self) -> None:
        if self.firstflag and self.cchunk.idsflag == "once":
            self.compute_array()
            self.firstflag = self.massneed = False

    def quantity(self) -> np.ndarray:
        """What is mass-averaged per chunk: each atom's unwrapped position."""
        return unmap(self.system, slice(0, self.system.atoms.n))

    def compute_array(self) -> np.ndarray:
        system = self.system
        self.invoked_array = system.ntimestep
        cchunk = self.cchunk
        nchunk = cchunk.setup_chunks()
        cchunk.compute_ichunk()
        self.size_array_rows = nchunk
        a = system.atoms
        n = a.n
        chosen = ((a.mask[:n] & self.groupbit) != 0) & (cchunk.ichunk[:n] > 0)
        index = cchunk.ichunk[:n][chosen] - 1
        mass = a.rmass[:n][chosen]
        values = self.quantity()[chosen]
        sums = np.zeros((nchunk, 3))
        for k in range(3):
            sums[:, k] = np.bincount(index, weights=values[:, k] * mass,
                                     minlength=nchunk)[:nchunk]
        if self.massneed or len(self.masstotal) != nchunk:
            self.masstotal = np.bincount(index, weights=mass, minlength=nchunk)[:nchunk]
        positive = self.masstotal > 0.0
        self.array = np.zeros((nchunk, 3))
        self.array[positive] = sums[positive] / self.masstotal[positive, None]
        return self.array
