"""compute ID group slice Nstart Nstop Nskip input1 ...: every Nskip-th element from Nstart up
to (not including) Nstop of global vectors (c_ID, f_ID) or array columns (c_ID[i], f_ID[i]),
as a global vector (one input) or array (one column per input) (src/compute_slice.cpp; the
array as that build fills it, see compute_array).
Vector-style variables are not modelled by pylmp, so a v_name input gives LAMMPS's error for
a variable of another style."""

from __future__ import annotations

import numpy as np

from ...arguments import missing
from ...errors import LammpsError
from ...numeric import inumeric
from ...registry import style
from ..arg_info import reference
from .common import LammpsCompute


@style("compute", "slice")
class ComputeSlice(LammpsCompute):
    def settings(self, args):
        if len(args) < 4:
            raise missing("compute slice")
        self.nstart, self.nstop, self.nskip = (inumeric(w) for w in args[:3])
        if self.nstart < 1:
            raise LammpsError(f"Invalid compute slice nstart value {self.nstart} < 1")
        if self.nstop < self.nstart:
            raise LammpsError(f"Invalid compute slice nstop value {self.nstop} < "
                              f"{self.nstart}")
        if self.nskip < 1:
            raise LammpsError(f"Invalid compute slice nskip value < 1: {self.nskip}")
        self.values = []
        for word in args[3:]:
            ref = reference(word, "Illegal compute slice argument: {word}")
            if ref is None:
                raise LammpsError(f"Illegal compute slice argument: {word}")
            self.values.append(ref)
        extensive = [self._check(*value) for value in self.values]
        rows = (self.nstop - self.nstart) // self.nskip
        if len(self.values) == 1:
            self.vector_flag, self.size_vector, self.extvector = True, rows, extensive[0]
        else:
            self.array_flag, self.extarray = True, any(extensive)
            self.size_array_rows, self.size_array_cols = rows, len(self.values)

    def _check(self, kind: str, name: str, index: int) -> bool:
        """The constructor's checks of one input; whether it is extensive."""
        if kind == "v":
            if not self.lmp.variables.exists(name):
                raise LammpsError(f"Variable name {name} for compute slice does not exist")
            raise LammpsError(f"Compute slice variable {name} is not vector-style variable")
        what = "compute" if kind == "c" else "fix"
        source = self._source(kind, name)
        prefix = f"Compute slice {what} {name}"
        if source.vector_flag:
            if index:
                raise LammpsError(f"{prefix} does not calculate a global array")
            if self.nstop > source.size_vector:
                raise LammpsError(f"{prefix} vector is accessed out-of-range")
            return bool(source.extvector)
        if source.array_flag:
            if index == 0:
                raise LammpsError(f"{prefix} does not calculate a global vector")
            if index > source.size_array_cols or self.nstop > source.size_array_rows:
                raise LammpsError(f"{prefix} array is accessed out-of-range")
            return bool(source.extarray)
        raise LammpsError(f"{prefix} does not calculate global vector or array")

    def _source(self, kind: str, name: str):
        system = self.system
        source = system.computes.get(name) if kind == "c" else system.find_fix(name)
        if source is None:
            what = "Compute" if kind == "c" else "Fix"
            raise LammpsError(f"{what} ID {name} for compute slice does not exist")
        return source

    def init(self) -> None:
        super().init()
        for kind, name, _ in self.values:
            self._source(kind, name)

    def _column(self, kind: str, name: str, index: int) -> np.ndarray:
        source = self._source(kind, name)
        # LAMMPS's loop (i = Nstart; i < Nstop; i += Nskip) may run one past the
        # (Nstop - Nstart) / Nskip elements it allocates; that write is dropped here
        size = (self.nstop - self.nstart) // self.nskip
        rows = list(range(self.nstart - 1, self.nstop - 1, self.nskip))[:size]
        if kind == "c":
            data = source.compute_array()[:, index - 1] if index else source.compute_vector()
            return np.asarray(data, dtype=np.float64)[rows]
        if self.system.ntimestep % getattr(source, "global_freq", 1):
            raise LammpsError("Fix used in compute slice not computed at compatible time")
        if index:
            return np.array([source.compute_array(i, index - 1) for i in rows])
        return np.array([source.compute_vector(i) for i in rows])

    def compute_vector(self) -> np.ndarray:
        self.invoked_vector = self.system.ntimestep
        self.vector = self._column(*self.values[0])
        return self.vector

    def compute_array(self) -> np.ndarray:
        """As the 22 Jul 2025 build fills it: its m-th pass (extract_one(0, &array[m][0],
        nvalues)) writes the first input's slice down column 1 from row m, so only column 1
        holds values (the first input's, shifted) and the other columns stay 0; writes past
        the last row (out of LAMMPS's array) are dropped."""
        self.invoked_array = self.system.ntimestep
        rows, cols = self.size_array_rows, self.size_array_cols
        self.array = np.zeros((rows, cols))
        first = self._column(*self.values[0])
        for m in range(cols):
            for j, value in enumerate(first):
                flat = m * cols + j * cols
                if flat < rows * cols:
                    self.array.flat[flat] = value
        return self.array
