"""compute ID group chunk/spread/atom chunkID input ... (src/compute_chunk_spread_atom.cpp):
each atom gets the per-chunk value of its chunk from a per-chunk compute (c_ID: a global
vector, c_ID[i]: column i of a global array, of a */chunk style) or a fix's global vector or
array (f_ID, f_ID[i], e.g. fix ave/chunk); 0 for atoms outside the group, in no chunk, or in
a chunk beyond the fix's rows."""

from __future__ import annotations

import re

import numpy as np

from ...errors import LammpsError
from ...output.expand import expand_args
from ...registry import style
from .common import LammpsCompute

_REFERENCE = re.compile(r"^([cf])_([^\[\]]+)(?:\[(\d+)\])?$")


def _spread_chunk(lmp, chunk_id: str):
    compute = lmp.system.computes.get(chunk_id)
    if compute is None or not hasattr(compute, "setup_chunks"):
        raise LammpsError(f"Chunk/atom compute {chunk_id} does not exist for compute "
                          "chunk/spread/atom or is of invalid style")
    return compute


@style("compute", "chunk/spread/atom")
class ComputeChunkSpreadAtom(LammpsCompute):
    peratom_flag = True

    def settings(self, args):
        if len(args) < 2:
            raise LammpsError("Illegal compute chunk/spread/atom command")
        self.idchunk = args[0]
        _spread_chunk(self.lmp, self.idchunk)
        self.inputs = []
        for word in expand_args(self.lmp, args[1:], peratom=False, array=True):
            m = _REFERENCE.match(word)
            if m is None:
                raise LammpsError(f"Illegal compute chunk/spread/atom argument: {word}")
            self.inputs.append((m.group(1), m.group(2), int(m.group(3) or 0)))
        for kind, name, index in self.inputs:
            self._check(kind, name, index)
        self.size_peratom_cols = 0 if len(self.inputs) == 1 else len(self.inputs)

    def _check(self, kind: str, name: str, index: int) -> None:
        system = self.system
        if kind == "c":
            compute = system.computes.get(name)
            if compute is None:
                raise LammpsError(f"Compute ID {name} for compute chunk/spread/atom does not "
                                  "exist")
            if not getattr(compute, "style_name", "").endswith("/chunk"):
                raise LammpsError(f"Compute chunk/spread/atom compute {name} does not "
                                  "calculate per-chunk values")
            if index == 0:
                if not compute.vector_flag:
                    raise LammpsError(f"Compute chunk/spread/atom compute {name} does not "
                                      "calculate global vector")
            else:
                if not getattr(compute, "array_flag", False):
                    raise LammpsError(f"Compute chunk/spread/atom compute {name} does not "
                                      "calculate global array")
                if index > compute.size_array_cols:
                    raise LammpsError(f"Compute chunk/spread/atom compute {name} array is "
                                      "accessed out-of-range")
        else:
            fix = system.find_fix(name)
            if fix is None:
                raise LammpsError(f"Fix ID {name} for compute chunk/spread/atom does not exist")
            if index == 0:
                if not fix.vector_flag:
                    raise LammpsError(f"Compute chunk/spread/atom {name} fix does not "
                                      "calculate global vector")
            else:
                if not fix.array_flag:
                    raise LammpsError(f"Compute chunk/spread/atom {name} fix does not "
                                      "calculate global array")
                if index > fix.size_array_cols:
                    raise LammpsError(f"Compute chunk/spread/atom fix {name} array is "
                                      "accessed out-of-range")

    def init(self) -> None:
        super().init()
        _spread_chunk(self.lmp, self.idchunk)
        for kind, name, _ in self.inputs:
            if kind == "c" and name not in self.system.computes:
                raise LammpsError(f"Compute ID {name} for compute chunk/spread/atom does not "
                                  "exist")
            if kind == "f" and self.system.find_fix(name) is None:
                raise LammpsError(f"Fix ID {name} for compute chunk/spread/atom does not exist")

    def _per_chunk(self, kind: str, name: str, index: int, nchunk: int) -> np.ndarray:
        """The per-chunk values (as many as the source has, at most nchunk)."""
        system = self.system
        if kind == "c":
            compute = system.computes[name]
            if index == 0:
                return np.asarray(compute.compute_vector(), dtype=np.float64)[:nchunk]
            return np.asarray(compute.compute_array(), dtype=np.float64)[:nchunk, index - 1]
        fix = system.find_fix(name)
        if system.ntimestep % getattr(fix, "global_freq", 1):
            raise LammpsError(f"Fix {name} used in compute chunk/spread/atom not computed at "
                              "compatible time")
        if index == 0:
            rows = min(nchunk, fix.size_vector)
            return np.array([fix.compute_vector(r) for r in range(rows)], dtype=np.float64)
        rows = min(nchunk, fix.size_array_rows)
        return np.array([fix.compute_array(r, index - 1) for r in range(rows)],
                        dtype=np.float64)

    def compute_peratom(self) -> np.ndarray:
        self.invoked_peratom = self.system.ntimestep
        cchunk = _spread_chunk(self.lmp, self.idchunk)
        nchunk = cchunk.setup_chunks()
        cchunk.compute_ichunk()
        atoms = self.system.atoms
        n = atoms.n
        index = cchunk.ichunk[:n] - 1
        in_group = (atoms.mask[:n] & self.groupbit) != 0
        out = np.zeros((n, len(self.inputs)))
        for m, (kind, name, col) in enumerate(self.inputs):
            table = self._per_chunk(kind, name, col, nchunk)
            ok = in_group & (index >= 0) & (index < len(table))
            out[ok, m] = table[index[ok]]
        return out[:, 0] if self.size_peratom_cols == 0 else out
