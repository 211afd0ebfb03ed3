"""compute ID group reduce/chunk chunkID mode input ... (src/compute_reduce_chunk.cpp):
per-chunk sum, min or max of per-atom inputs (c_ID, c_ID[i], f_ID, f_ID[i], v_name, with
wildcards) over the group's atoms of each chunk of a compute chunk/atom. One input gives a
global vector of Nchunk values, several an Nchunk x Ninputs array; a chunk without atoms keeps
the mode's initial value (0, 1e20, -1e20). Sums add atoms in atom order (np.bincount)."""

from __future__ import annotations

import re

import numpy as np

from ...errors import LammpsError
from ...output import values as variable_values
from ...output.expand import expand_args
from ...registry import style
from ..peratom_source import check_peratom_columns
from .common import LammpsCompute

BIG = 1.0e20
_INIT = {"sum": 0.0, "min": BIG, "max": -BIG}
_REFERENCE = re.compile(r"^([cfv])_([^\[\]]+)(?:\[(\d+)\])?$")


def chunk_compute(lmp, chunk_id: str, what: str):
    """The compute chunk/atom a per-chunk style uses (init_chunk())."""
    compute = lmp.system.computes.get(chunk_id)
    if compute is None or not hasattr(compute, "setup_chunks"):
        raise LammpsError(f"Chunk/atom compute {chunk_id} does not exist or is incorrect "
                          f"style for {what}")
    return compute


@style("compute", "reduce/chunk")
class ComputeReduceChunk(LammpsCompute):
    size_vector_variable = True
    size_array_rows_variable = True

    def settings(self, args):
        if len(args) < 3:
            raise LammpsError("Illegal compute reduce/chunk command: missing argument(s)")
        self.idchunk = args[0]
        chunk_compute(self.lmp, self.idchunk, "compute reduce/chunk")
        if args[1] not in _INIT:
            raise LammpsError(f"Unknown compute reduce/chunk mode: {args[1]}")
        self.mode = args[1]
        self.inputs = []
        for word in expand_args(self.lmp, args[2:], peratom=True):
            m = _REFERENCE.match(word)
            if m is None:
                raise LammpsError(f"Illegal compute reduce/chunk argument: {word}")
            self.inputs.append((m.group(1), m.group(2), int(m.group(3) or 0)))
        self._check()
        if len(self.inputs) == 1:
            self.vector_flag = True
        else:
            self.array_flag = True
            self.size_array_cols = len(self.inputs)
        self.size_vector = 0
        self.size_array_rows = 0
        self.extvector = self.extarray = False
        self.vector = np.zeros(0)
        self.array = np.zeros((0, len(self.inputs)))
        self.invoked_array = -1

    def _check(self) -> None:
        system = self.system
        for kind, name, index in self.inputs:
            if kind in ("c", "f"):
                what = "compute" if kind == "c" else "fix"
                source = system.computes.get(name) if kind == "c" else system.find_fix(name)
                if source is None:
                    raise LammpsError(f"{what.capitalize()} ID {name} for compute "
                                      "reduce/chunk does not exist")
                check_peratom_columns(source, "Compute reduce/chunk", what, name, index)
            else:
                if not variable_values.variable_exists(self.lmp, name):
                    raise LammpsError(f"Variable name {name} for compute reduce/chunk does "
                                      "not exist")
                if not variable_values.variable_is_atom_style(self.lmp, name):
                    raise LammpsError(f"Compute reduce/chunk variable {name} is not "
                                      "atom-style variable")

    def init(self) -> None:
        super().init()
        self.cchunk = chunk_compute(self.lmp, self.idchunk, "compute reduce/chunk")
        self._check()

    def _per_atom(self, kind: str, name: str, index: int) -> np.ndarray:
        system = self.system
        if kind == "c":
            data = np.asarray(system.computes[name].compute_peratom(), dtype=np.float64)
        elif kind == "f":
            fix = system.find_fix(name)
            if system.ntimestep % getattr(fix, "peratom_freq", 1):
                raise LammpsError(f"Fix {name} used in compute reduce/chunk not computed at "
                                  "compatible time")
            data = np.asarray(fix.compute_peratom(), dtype=np.float64)
        else:
            return self.lmp.variables.compute_atom(name, self.groupbit)
        return data[:, index - 1] if index else data

    def _reduce(self) -> np.ndarray:
        cchunk = chunk_compute(self.lmp, self.idchunk, "compute reduce/chunk")
        nchunk = cchunk.setup_chunks()
        cchunk.compute_ichunk()
        atoms = self.system.atoms
        chosen = ((atoms.mask[: atoms.n] & self.groupbit) != 0) & (cchunk.ichunk > 0)
        index = cchunk.ichunk[chosen] - 1
        out = np.full((nchunk, len(self.inputs)), _INIT[self.mode])
        for m, (kind, name, col) in enumerate(self.inputs):
            data = self._per_atom(kind, name, col)[chosen]
            if self.mode == "sum":
                out[:, m] = np.bincount(index, weights=data, minlength=nchunk)[:nchunk]
            elif self.mode == "min":
                np.minimum.at(out[:, m], index, data)
            else:
                np.maximum.at(out[:, m], index, data)
        return out

    def compute_vector(self) -> np.ndarray:
        self.invoked_vector = self.system.ntimestep
        self.vector = self._reduce()[:, 0].copy()
        self.size_vector = len(self.vector)
        return self.vector

    def compute_array(self) -> np.ndarray:
        self.invoked_array = self.system.ntimestep
        self.array = self._reduce()
        self.size_array_rows = len(self.array)
        return self.array
