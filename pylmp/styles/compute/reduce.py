"""compute ID group reduce mode input ... [replace N M] [inputs peratom|local]: sum/min/max/ave
(and sq/abs variants) of per-atom values over a group (src/compute_reduce.cpp).

Inputs: x y z vx vy vz fx fy fz, c_ID / c_ID[i] (per-atom compute), f_ID / f_ID[i] (per-atom
fix: ``peratom_flag`` and ``compute_peratom()``), v_name (atom-style variable); with
``inputs local``, c_ID / c_ID[i] / f_ID / f_ID[i] of local computes and fixes, over all their
rows (a contact count from compute property/local, a mean pair force). One input
gives a scalar, several a vector. As LAMMPS 22 Jul 2025 does, aveabs with several inputs sums
without averaging; sumabs with several inputs leaves LAMMPS's vector unset (it prints whatever
memory held), where pylmp gives the sums."""

from __future__ import annotations

import re

import numpy as np

from ...arguments import Words, missing, options
from ...engine import sums
from ...errors import LammpsError, more_info
from ...output import values
from ...output.expand import expand_args
from ...registry import style
from .common import LammpsCompute

MODES = {"sum": sums.SUM, "sumsq": sums.SUMSQ, "sumabs": sums.SUMABS, "min": sums.MINN,
         "max": sums.MAXX, "ave": sums.AVE, "avesq": sums.AVESQ, "aveabs": sums.AVEABS}
EXTENSIVE = (sums.SUM, sums.SUMSQ, sums.SUMABS)
AVERAGES = (sums.AVE, sums.AVESQ, sums.AVEABS)
ATOM_VALUES = {"x": ("x", 0), "y": ("x", 1), "z": ("x", 2), "vx": ("v", 0), "vy": ("v", 1),
               "vz": ("v", 2), "fx": ("f", 0), "fy": ("f", 1), "fz": ("f", 2)}
_REFERENCE = re.compile(r"^([cfv])_([^\[\]]+)(?:\[([^\]]*)\])?(.*)$")


class Input:
    """One reduced value: an atom column, a per-atom compute/fix column, or a variable."""

    def __init__(self, kind: str, name: str, index: int):
        self.kind = kind      # "atom", "c", "f", "v"
        self.name = name      # atom array name or compute/fix/variable ID
        self.index = index    # column (0-based for atom arrays; 1-based for c_/f_, 0 = vector)


@style("compute", "reduce")
class ComputeReduce(LammpsCompute):
    def settings(self, args):
        if len(args) < 2:
            raise missing("compute reduce")
        if args[0] not in MODES:
            raise LammpsError(f"Unknown compute reduce mode: {args[0]}")
        self.mode = MODES[args[0]]
        words = expand_args(self.lmp, args[1:], peratom=True)
        self.inputs: list[Input] = []
        i = 0
        while i < len(words) and words[i] not in ("replace", "inputs"):
            self.inputs.append(self._parse_input(words[i]))
            i += 1
        self.replace: dict[int, int] = {}
        self.local_inputs = False   # inputs local: reduce the rows of local computes
        self._rows: dict[int, int] = {}
        options(Words(words, "compute reduce", pos=i),
                {"replace": self._read_replace, "inputs": self._read_inputs},
                "Unknown compute reduce keyword: {word}")
        if not self.inputs:
            raise missing("compute reduce")
        for inp in self.inputs:
            self._check(inp)
        if len(self.inputs) == 1:
            self.scalar_flag = True
            self.extscalar = self.mode in EXTENSIVE
        else:
            self.vector_flag = True
            self.size_vector = len(self.inputs)
            self.extvector = self.mode in EXTENSIVE
        self.scalar = 0.0
        self.vector = np.zeros(len(self.inputs))

    def _read_replace(self, words: Words) -> None:
        words.need(2, "compute reduce replace")
        if self.mode not in (sums.MINN, sums.MAXX):
            raise LammpsError("Compute reduce replace requires min or max mode")
        col1 = words.int() - 1
        col2 = words.int() - 1
        if col1 < 0 or col1 >= len(self.inputs):
            raise LammpsError(f"Invalid compute reduce replace first column index {col1}")
        if col2 < 0 or col2 >= len(self.inputs):
            raise LammpsError(f"Invalid compute reduce replace second column index {col2}")
        if col1 == col2:
            # LAMMPS 22 Jul 2025 prints this message with its placeholder unfilled
            raise LammpsError("Compute {} replace columns must be different")
        self.replace[col1] = col2

    def _read_inputs(self, words: Words) -> None:
        kind = words.word("compute reduce inputs")
        if kind not in ("peratom", "local"):
            raise LammpsError(f"Unknown compute reduce inputs argument: {kind}")
        self.local_inputs = kind == "local"

    def _parse_input(self, word: str) -> Input:
        if word in ATOM_VALUES:
            name, d = ATOM_VALUES[word]
            return Input("atom", name, d)
        m = _REFERENCE.match(word)
        if m is None:
            raise LammpsError(f"Unknown compute reduce keyword: {word}")
        kind, name, index, rest = m.groups()
        if rest or (index is not None and not re.fullmatch(r"[1-9][0-9]*", index)):
            raise LammpsError(f"Illegal compute reduce argument: {word}")
        return Input(kind, name, int(index) if index is not None else 0)

    def _check(self, inp: Input) -> None:
        system = self.system
        if self.local_inputs and inp.kind in ("atom", "v"):
            # LAMMPS 22 Jul 2025 prints this message with its placeholder unfilled
            raise LammpsError("Compute {} inputs must be all local")
        check = self._check_source
        if inp.kind == "c":
            compute = system.computes.get(inp.name)
            if compute is None:
                raise LammpsError(f"Compute ID {inp.name} for compute reduce does not exist")
            check("compute", inp, compute)
        elif inp.kind == "f":
            fix = system.find_fix(inp.name)
            if fix is None:
                raise LammpsError(f"Fix ID {inp.name} for compute reduce does not exist")
            check("fix", inp, fix)
        elif inp.kind == "v":
            if not values.variable_exists(self.lmp, inp.name):
                raise LammpsError(
                    f"Variable name {inp.name} for compute reduce does not exist")
            if not values.variable_is_atom_style(self.lmp, inp.name):
                raise LammpsError(
                    f"Compute reduce variable {inp.name} is not atom-style variable")

    def _check_source(self, kind: str, inp: Input, source) -> None:
        """The source gives per-atom (or, with inputs local, local) values of the shape the
        input names: a vector without an index, an array column with one."""
        what = "local" if self.local_inputs else "per-atom"
        flag, cols = ((source.local_flag, source.size_local_cols) if self.local_inputs
                      else (source.peratom_flag, source.size_peratom_cols))
        if not flag:
            values = "local values" if self.local_inputs else "per-atom values"
            raise LammpsError(f"Compute reduce {kind} {inp.name} does not calculate {values}")
        if inp.index == 0 and cols != 0:
            raise LammpsError(
                f"Compute reduce {kind} {inp.name} does not calculate a {what} vector")
        if inp.index and cols == 0:
            raise LammpsError(
                f"Compute reduce {kind} {inp.name} does not calculate a {what} array")
        if inp.index and inp.index > cols:
            raise LammpsError(f"Compute reduce {kind} {inp.name} array is accessed out-of-range"
                              + ("" if self.local_inputs else more_info(20)))

    def init(self) -> None:
        super().init()
        for inp in self.inputs:
            self._check(inp)

    # -- evaluation -------------------------------------------------------------------------
    def _column(self, inp: Input) -> np.ndarray:
        system = self.system
        if inp.kind == "atom":
            return np.ascontiguousarray(getattr(system.atoms, inp.name)[:, inp.index])
        if self.local_inputs:
            source = (system.computes[inp.name] if inp.kind == "c"
                      else system.find_fix(inp.name))
            data = source.compute_local()
        elif inp.kind == "c":
            data = system.computes[inp.name].compute_peratom()
        elif inp.kind == "f":
            data = system.find_fix(inp.name).compute_peratom()
        else:
            data = values.atom_variable(self.lmp, inp.name, self.groupbit)
        if inp.index:
            data = data[:, inp.index - 1]
        return np.ascontiguousarray(data, dtype=np.float64)

    def _one(self, m: int) -> tuple[float, int]:
        column = self._column(self.inputs[m])
        if self.local_inputs:   # every row counts: local rows belong to no group
            self._rows[m] = len(column)
            return sums.combine(column, np.zeros(0, np.int32), 0, self.mode)
        return sums.combine(column, self.system.atoms.mask, self.groupbit, self.mode)

    def _count(self, m: int = 0) -> int:
        """ComputeReduce::count: the atoms of the group, or input m's local rows."""
        if self.local_inputs:
            return self._rows[m]
        return sums.count_group(self.system.atoms.mask, self.groupbit)

    def compute_scalar(self) -> float:
        self.invoked_scalar = self.system.ntimestep
        one, _ = self._one(0)
        if self.mode in AVERAGES:
            n = self._count()
            if n:
                one /= n
        self.scalar = one
        return one

    def compute_vector(self) -> np.ndarray:
        self.invoked_vector = self.system.ntimestep
        nvalues = len(self.inputs)
        out = np.zeros(nvalues)
        winners = [-1] * nvalues
        for m in range(nvalues):
            if m not in self.replace:
                out[m], winners[m] = self._one(m)
        for m, source in self.replace.items():
            winner = winners[source]
            # no winner (no atoms in the group): LAMMPS scans the column itself
            out[m] = self._column(self.inputs[m])[winner] if winner >= 0 else self._one(m)[0]
        # LAMMPS 22 Jul 2025 sums aveabs inputs without dividing when there are several
        if self.mode in (sums.AVE, sums.AVESQ):
            for m in range(nvalues):
                n = self._count(m)
                if n:
                    out[m] /= n
        self.vector = out
        return out
