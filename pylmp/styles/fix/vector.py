"""fix ID group vector N value1 value2 ... [nmax M]: global scalars (c_ID, c_ID[i], f_ID,
f_ID[i], v_name) recorded on every step that is a multiple of N, from the first such step at or
after the fix's definition, into a global vector (one value) or array (one column per value),
one row per record, growing run by run (src/fix_vector.cpp). With ``nmax`` the storage holds
the last M records, oldest first."""

from __future__ import annotations

import numpy as np

from ... import virial_steps
from ...arguments import Words, options
from ...errors import LammpsError
from ...hooks import END_OF_STEP
from ...numeric import inumeric
from ...registry import style
from ..arg_info import reference
from ..base import Fix

MAXSMALLINT = 2147483647
INVALID = "Invalid fix vector argument: {word}"


class _Value:
    def __init__(self, kind: str, ref: str, index: int):
        self.kind, self.id, self.index = kind, ref, index


@style("fix", "vector")
class FixVector(Fix):
    hooks = (END_OF_STEP,)
    time_depend = True

    def settings(self, args):
        Words(args, "fix vector").need(2)
        self.nevery = inumeric(args[0])
        if self.nevery <= 0:
            raise LammpsError(f"Invalid fix vector every argument: {self.nevery}")
        self.nmaxval = MAXSMALLINT
        self.values: list[_Value] = []
        i = 1
        while i < len(args) and (ref := reference(args[i], INVALID)) is not None:
            self.values.append(_Value(*ref))
            i += 1
        options(Words(args, "fix vector", pos=i), {"nmax": self._read_nmax},
                "Unknown fix vector keyword: {word}")
        extensive = [self._check(value) for value in self.values]
        if len(set(extensive)) > 1:
            raise LammpsError("Fix vector cannot set output array intensive/extensive from "
                              "these inputs")
        final = bool(extensive[0]) if extensive else False
        if len(self.values) == 1:
            self.vector_flag, self.extvector = True, final
        else:
            self.array_flag, self.extarray = True, final
            self.size_array_cols = len(self.values)
        self.global_freq = self.nevery
        self.ncount = self.ncountmax = 0
        self.rows = np.zeros((0, max(len(self.values), 1)))
        step = self.system.ntimestep
        self.nextstep = (step // self.nevery) * self.nevery
        if self.nextstep < step:
            self.nextstep += self.nevery
        virial_steps.addstep_compute_all(self.system, self.nextstep)
        self.initialstep = self.nextstep

    def _read_nmax(self, words: Words) -> None:
        self.nmaxval = words.int("fix vector nmax")
        if self.nmaxval < 1:
            raise LammpsError("Invalid nmax value")

    def _check(self, value: _Value) -> bool:
        """The constructor's checks of one value; its extensive flag."""
        system, name, index = self.system, value.id, value.index
        if value.kind == "v":
            variables = self.lmp.variables
            if not variables.exists(name):
                raise LammpsError(f"Variable name {name} for fix vector does not exist")
            if index == 0 and not variables.is_equal_style(name):
                raise LammpsError(f"Fix vector variable {name} is not equal-style variable")
            if index:
                # vector-style variables are not modelled: no variable qualifies
                raise LammpsError(f"Fix vector variable {name} is not vector-style variable")
            return False
        what = "compute" if value.kind == "c" else "fix"
        source = system.computes.get(name) if value.kind == "c" else system.find_fix(name)
        if source is None:
            raise LammpsError(f"{what.capitalize()} ID {name} for fix vector does not exist")
        if index == 0 and not source.scalar_flag:
            raise LammpsError(f"Fix vector {what} {name} does not calculate a scalar")
        if index and not source.vector_flag:
            raise LammpsError(f"Fix vector {what} {name} does not calculate a vector")
        if index and index > source.size_vector:
            raise LammpsError(f"Fix vector {what} {name} vector is accessed out-of-range")
        if value.kind == "f":
            if self.nevery % getattr(source, "global_freq", 1):
                raise LammpsError(f"Fix for fix {name} vector not computed at compatible time")
            return bool(source.extvector if index == 0 else source.extarray)
        if index == 0:
            return bool(source.extscalar)
        extlist = getattr(source, "extlist", None)
        return bool(source.extvector if extlist is None else extlist[index - 1])

    def init(self) -> None:
        system = self.system
        for value in self.values:
            if value.kind == "c" and value.id not in system.computes:
                raise LammpsError(f"Compute ID {value.id} for fix vector does not exist")
            if value.kind == "f" and system.find_fix(value.id) is None:
                raise LammpsError(f"Fix ID {value.id} for fix vector does not exist")
            if value.kind == "v" and not self.lmp.variables.exists(value.id):
                raise LammpsError("Variable name for fix vector does not exist")
        # room for the records up to the run's last step (the end of run ... start/stop)
        run = system.run_state
        endstep = run.end if run is not None else system.ntimestep
        finalstep = endstep // self.nevery * self.nevery
        if finalstep > endstep:
            finalstep -= self.nevery
        self.ncountmax = min((finalstep - self.initialstep) // self.nevery + 1, self.nmaxval)
        if self.ncountmax > len(self.rows):
            grown = np.zeros((self.ncountmax, self.rows.shape[1]))
            grown[: len(self.rows)] = self.rows
            self.rows = grown

    def setup(self) -> None:
        self.end_of_step()

    def end_of_step(self) -> None:
        system = self.system
        if system.ntimestep != self.nextstep:
            return
        row = self.rows[self.ncount % self.ncountmax]
        virial_steps.clearstep_compute(system)
        for i, value in enumerate(self.values):
            row[i] = self._read(value)
        self.nextstep += self.nevery
        virial_steps.addstep_compute(system, self.nextstep)
        self.ncount += 1
        if self.vector_flag:
            self.size_vector = min(self.size_vector + 1, self.ncountmax)
        else:
            self.size_array_rows = min(self.size_array_rows + 1, self.ncountmax)

    def _read(self, value: _Value) -> float:
        system = self.system
        if value.kind == "v":
            return float(self.lmp.variables.evaluate(value.id))
        if value.kind == "c":
            compute = system.computes[value.id]
            if value.index == 0:
                return float(compute.compute_scalar())
            return float(compute.compute_vector()[value.index - 1])
        fix = system.find_fix(value.id)
        if value.index == 0:
            return float(fix.compute_scalar())
        return float(fix.compute_vector(value.index - 1))

    def _row(self, i: int) -> int:
        """Record i, oldest first once the storage has wrapped."""
        return (i + self.ncount) % self.ncountmax if self.ncount >= self.ncountmax else i

    def compute_vector(self, i: int) -> float:
        return float(self.rows[self._row(i), 0])

    def compute_array(self, i: int, j: int) -> float:
        return float(self.rows[self._row(i), j])
