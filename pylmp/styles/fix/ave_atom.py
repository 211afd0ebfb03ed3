"""fix ID group ave/atom Nevery Nrepeat Nfreq value ... (src/fix_ave_atom.cpp): per-atom
values sampled every Nevery steps, Nrepeat times ending on multiples of Nfreq, and averaged;
a per-atom vector (one value) or array for dump custom, compute reduce, variables and chunk
averages, updated on multiples of Nfreq (peratom_freq). Atoms outside the group get 0.

Values: x y z vx vy vz fx fy fz c_ID c_ID[i] f_ID f_ID[i] v_name, with c_ID[*]-style
wildcards. The sums travel with the atoms (a per-atom column); atoms added later start at 0."""

from __future__ import annotations

import re

import numpy as np

from ...arguments import Words
from ...errors import LammpsError
from ...output.expand import expand_args
from ...registry import style
from .ave_schedule import SamplingFix
from .peratom_inputs import (
    ATOM_ATTRIBUTES,
    atom_attribute,
    check_peratom_inputs,
    sample_peratom_input,
)

_REFERENCE = re.compile(r"^([cfv])_([^\[\]]+)(?:\[(\d+)\])?$")


class _Value:
    def __init__(self, word: str):
        self.word = word
        self.index = 0
        self.id = ""
        if word in ATOM_ATTRIBUTES:
            self.kind = word
            return
        m = _REFERENCE.match(word)
        if m is None:
            raise LammpsError(f"Invalid fix ave/atom argument: {word}")
        self.kind, self.id, self.index = m.group(1), m.group(2), int(m.group(3) or 0)


@style("fix", "ave/atom")
class FixAveAtom(SamplingFix):
    peratom_flag = True

    def settings(self, args):
        words = Words(args, "fix ave/atom")
        words.need(4)
        self.nevery, self.nrepeat, self.peratom_freq = words.int(), words.int(), words.int()
        self.values = [_Value(w) for w in expand_args(self.lmp, words.rest(), peratom=True)]
        if self.nevery <= 0 or self.nrepeat <= 0 or self.peratom_freq <= 0:
            raise LammpsError("Illegal fix ave/atom nevery/nrepeat/nfreq value(s)")
        if self.peratom_freq % self.nevery or self.nrepeat * self.nevery > self.peratom_freq:
            raise LammpsError("Inconsistent fix ave/atom nevery/nrepeat/nfreq values")
        check_peratom_inputs(self, "ave/atom")
        self.size_peratom_cols = 0 if len(self.values) == 1 else len(self.values)
        self._column = self.system.atoms.extra_name(f"fix ave/atom {self.id}")
        self._sums()[:] = 0.0
        self.irepeat = 0
        self.nvalid_last = -1
        self.nvalid = self.next_valid()

    @property
    def nfreq(self) -> int:
        """Nfreq, which LAMMPS keeps as peratom_freq (when the per-atom values are current)."""
        return self.peratom_freq

    def _sums(self) -> np.ndarray:
        width = len(self.values)
        return self.system.atoms.add_extra(self._column, np.float64, width)

    def init(self) -> None:
        check_peratom_inputs(self, "ave/atom")
        self.reschedule()

    def _sample(self, value: _Value) -> np.ndarray:
        if value.kind in ATOM_ATTRIBUTES:
            return atom_attribute(self.system.atoms, value.kind)
        return sample_peratom_input(self, value)

    def end_of_step(self) -> None:
        if not self.due_checked():
            return
        step = self.system.ntimestep
        sums = self._sums()
        if self.irepeat == 0:
            sums[:] = 0.0
        atoms = self.system.atoms
        chosen = (atoms.mask[: atoms.n] & self.groupbit) != 0
        for m, value in enumerate(self.values):
            column = sums[:, m] if sums.ndim == 2 else sums
            column[chosen] += self._sample(value)[chosen]
        if self.sampled(step):
            sums /= float(self.nrepeat)

    def compute_peratom(self) -> np.ndarray:
        sums = self._sums()
        return sums[:, 0].copy() if self.size_peratom_cols == 0 else sums.copy()

    def unfix(self) -> None:
        self.system.atoms.extra.pop(self._column, None)
