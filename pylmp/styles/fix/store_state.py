"""fix ID group store/state N input1 input2 ... [com yes/no]: per-atom values stored when the
fix is defined (atom attributes), at the first run's setup (c_, f_, v_, d_, i_ inputs), and
every N steps if N > 0 (src/fix_store_state.cpp); a per-atom vector (one input) or array for
dumps, computes and variables, kept in restart files.

Atom attributes of atoms outside the group are stored as 0; a compute, fix or custom
property leaves their old values, an atom-style variable gives them 0 (Variable::compute_atom).
``com yes`` subtracts the group's centre of mass from the unwrapped coordinates xu, yu, zu."""

from __future__ import annotations

import numpy as np

from ...arguments import Words, options
from ...errors import LammpsError
from ...group_motion import group_center_of_mass, group_mass
from ...hooks import END_OF_STEP
from ...numeric import inumeric
from ...output import values as variable_values
from ...output.peratom import ATTRIBUTES, lookup
from ...registry import style
from ..arg_info import reference
from ..base import Fix

UNWRAPPED = {"xu": 0, "yu": 1, "zu": 2}
# attributes of atom styles pylmp does not model (LAMMPS's atom->mu_flag, angmom_flag)
OTHER_STYLES = frozenset(("mux", "muy", "muz", "mu", "angmomx", "angmomy", "angmomz"))
SPHERE = frozenset(("radius", "diameter", "omegax", "omegay", "omegaz", "tqx", "tqy", "tqz"))
OPTIONAL = {"mol": "molecule", "q": "q"}
KEYWORDS = frozenset(ATTRIBUTES) - {"proc", "procp1"} | OTHER_STYLES | set(OPTIONAL)


class _Input:
    """One input: an atom attribute (``reader``) or a reference (``kind``, ``id``, ``index``)."""

    def __init__(self, word: str, reader=None, kind: str = "", ref: str = "", index: int = 0):
        self.word, self.reader, self.kind, self.id, self.index = word, reader, kind, ref, index


def _scaled_unwrapped_x(system) -> np.ndarray:
    """FixStoreState::pack_xsu adds the image count itself, not the stored field less
    IMGMAX as its ys/zs and dump custom do (a different rounding)."""
    box = system.box
    if box.triclinic:
        return ATTRIBUTES["xsu"][1](system)
    inv = 1.0 / (box.hi[0] - box.lo[0])
    image = system.atoms.image[:, 0].astype(np.float64)
    return (system.atoms.x[:, 0] - box.lo[0]) * inv + image


@style("fix", "store/state")
class FixStoreState(Fix):
    hooks = (END_OF_STEP,)
    peratom_flag = stores_per_atom = True
    peratom_freq = 1

    def settings(self, args):
        Words(args, "fix store/state").need(2)
        self.nevery = inumeric(args[0])
        if self.nevery < 0:
            raise LammpsError(f"Invalid fix store/state never value {self.nevery}")
        if self.nevery == 0:
            self.hooks = ()
        self.inputs: list[_Input] = []
        i = 1
        while i < len(args):
            item = self._input(args[i])
            if item is None:
                break
            self.inputs.append(item)
            i += 1
        self.comflag = False
        options(Words(args, "fix store/state", pos=i), {"com": self._read_com},
                "Unknown fix store/state keyword: {word}")
        for item in self.inputs:
            if item.reader is None:
                self._check(item)
        self.size_peratom_cols = 0 if len(self.inputs) == 1 else len(self.inputs)
        self._column = self.system.atoms.extra_name(f"fix store/state {self.id}")
        self._values()[:] = 0.0
        self.firstflag = True
        self._store(keywords=True, references=False)

    def _read_com(self, words: Words) -> None:
        self.comflag = words.logical("fix store/state com")

    def _input(self, word: str) -> _Input | None:
        system = self.system
        if word in KEYWORDS:
            available = (word not in OTHER_STYLES
                         and (word not in SPHERE or system.atom_style == "sphere")
                         and (word not in OPTIONAL or system.atoms.has(OPTIONAL[word])))
            if not available:
                raise LammpsError(f"Cannot use fix store/state {word} for atom style "
                                  f"{system.atom_style_label()}")
            reader = _scaled_unwrapped_x if word == "xsu" else lookup(system, word)[1]
            return _Input(word, reader)
        ref = reference(word, "Illegal fix store/state argument: {word}", custom=True)
        return None if ref is None else _Input(word, None, *ref)

    def _check(self, item: _Input) -> None:
        """The constructor's checks of a reference, with FixStoreState's messages."""
        system, name, index = self.system, item.id, item.index
        if item.kind in ("c", "f"):
            what = "compute" if item.kind == "c" else "fix"
            source = system.computes.get(name) if item.kind == "c" else system.find_fix(name)
            if source is None:
                raise LammpsError(f"{what.capitalize()} ID {name} for fix store/state does "
                                  "not exist")
            prefix = f"Fix store/state {what} {name}"
            cols = source.size_peratom_cols
            if not source.peratom_flag:
                raise LammpsError(f"{prefix} does not calculate per-atom values")
            if index == 0 and cols != 0:
                raise LammpsError(f"{prefix} does not calculate per-atom vector")
            if index and cols == 0:
                raise LammpsError(f"{prefix} does not calculate per-atom array")
            if index and index > cols:
                raise LammpsError(f"Fix store/state {what} array {name} is accessed "
                                  "out-of-range" if what == "compute" else
                                  f"{prefix} array is accessed out-of-range")
            if what == "fix" and self.nevery % getattr(source, "peratom_freq", 1):
                raise LammpsError(f"Fix {name} for fix store/state not computed at "
                                  "compatible time")
        elif item.kind == "v":
            if not variable_values.variable_exists(self.lmp, name):
                raise LammpsError(f"Variable name {name} for fix store/state does not exist")
            if not variable_values.variable_is_atom_style(self.lmp, name):
                raise LammpsError(f"Fix store/state variable {name} is not atom-style "
                                  "variable")
        else:
            custom = system.atoms.custom.get(name)
            if custom is None:
                raise LammpsError(f"Custom vector/array {name} for fix store/state does not "
                                  "exist")
            is_double, cols = custom
            kind = "double" if item.kind == "d" else "integer"
            if is_double != (item.kind == "d") or (cols > 0) != (index > 0):
                shape = "array" if index else "vector"
                raise LammpsError(f"Custom property {name} for fix store/state is not "
                                  f"{kind} {shape}")
            if index > cols:
                raise LammpsError(f"Fix store/state custom array {name} is accessed "
                                  "out-of-range")

    def _values(self) -> np.ndarray:
        return self.system.atoms.add_extra(self._column, np.float64, max(len(self.inputs), 1))

    def init(self) -> None:
        if not self.firstflag and self.nevery == 0:
            return
        system = self.system
        for item in self.inputs:
            if item.kind in ("c", "f"):
                what = "Compute" if item.kind == "c" else "Fix"
                found = (system.computes.get(item.id) if item.kind == "c"
                         else system.find_fix(item.id))
                if found is None:
                    raise LammpsError(f"{what} ID {item.id} for fix store/state does not "
                                      "exist")
            elif item.kind == "v":
                if not variable_values.variable_exists(self.lmp, item.id):
                    raise LammpsError(f"Variable name {item.id} for fix store/state does "
                                      "not exist")
            elif item.kind and item.id not in system.atoms.custom:
                raise LammpsError(f"Custom vector/array {item.id} for fix store/state does "
                                  "not exist")

    def setup(self) -> None:
        if self.firstflag:
            self._store(keywords=False, references=True)
            self.firstflag = False

    def end_of_step(self) -> None:
        if self.system.ntimestep % self.nevery == 0:
            self._store(keywords=True, references=True)

    def _store(self, keywords: bool, references: bool) -> None:
        system = self.system
        atoms = system.atoms
        values = self._values()
        chosen = (atoms.mask[: atoms.n] & self.groupbit) != 0
        cm = None
        if self.comflag:
            cm = group_center_of_mass(system, self.groupbit, group_mass(system, self.groupbit))
        for m, item in enumerate(self.inputs):
            column = values[:, m]
            if item.reader is not None:
                if not keywords:
                    continue
                data = np.asarray(item.reader(system), dtype=np.float64)[: atoms.n]
                if cm is not None and item.word in UNWRAPPED:
                    data = data - cm[UNWRAPPED[item.word]]
                column[:] = np.where(chosen, data, 0.0)
            elif references:
                if item.kind == "v":
                    column[:] = self.lmp.variables.compute_atom(item.id, self.groupbit)
                else:
                    column[chosen] = self._reference_values(item)[chosen]

    def _reference_values(self, item: _Input) -> np.ndarray:
        system = self.system
        if item.kind == "c":
            data = system.computes[item.id].compute_peratom()
        elif item.kind == "f":
            data = system.find_fix(item.id).compute_peratom()
        else:
            data = system.atoms.custom_column(item.id)
        data = np.asarray(data, dtype=np.float64)
        return data[:, item.index - 1] if item.index else data

    def compute_peratom(self) -> np.ndarray:
        values = self._values()
        return values[:, 0] if self.size_peratom_cols == 0 else values

    # restart data: each atom's stored values (FixStoreState::pack_restart)
    def restart_peratom_values(self) -> np.ndarray:
        return self._values()[:, : len(self.inputs)].copy()

    def restart_peratom_restore(self, values: np.ndarray) -> None:
        width = min(values.shape[1], len(self.inputs))
        self._values()[:, :width] = values[:, :width]

    def unfix(self) -> None:
        self.system.atoms.extra.pop(self._column, None)

