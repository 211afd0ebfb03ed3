"""dump ID group custom N file attr ...: chosen per-atom attributes, per-atom computes
(c_ID, c_ID[i]), per-atom fixes (f_ID, f_ID[i]) and atom-style variables (v_name), with
dump_modify format int/float/N/line, thresh, region, element and colname
(src/dump_custom.cpp)."""

from __future__ import annotations

import operator
import re

import numpy as np

from ...arguments import Words, option_count
from ...errors import LammpsError, more_info
from ...numeric import numeric
from ...output import values
from ...output.dump import ColumnFormats, Dump
from ...output.expand import expand_args
from ...output.peratom import (
    FLOAT,
    INT,
    OTHER_STYLE_ATTRIBUTES,
    attribute,
    custom_attribute,
    custom_reference,
    lookup,
)
from ...registry import style

STRING = "string"
DUMP_OPTIONAL = ("mol", "q")   # the optional attributes dump custom knows
_REFERENCE = re.compile(r"^([cfv])_([^\[\]]+)(?:\[(\d+)\])?$")
_THRESH_OPS = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge,
               "==": operator.eq, "!=": operator.ne, "|^": None}


class Column:
    def __init__(self, word: str, kind: str, source: str, name: str = "", index: int = 0):
        self.word = word        # as written (the default column name)
        self.kind = kind        # INT, FLOAT or STRING
        self.source = source    # "atom", "element", "c", "f", "v"
        self.name = name        # attribute name or compute/fix/variable ID
        self.index = index      # c_ID[i] / f_ID[i] column, 0 for a per-atom vector


@style("dump", "custom")
class DumpCustom(ColumnFormats, Dump):
    clearstep = True
    default_formats = {INT: "%d", FLOAT: "%g", STRING: "%s"}
    float_kind = FLOAT

    def __init__(self, lmp, dump_id, group, every, filename, args):
        super().__init__(lmp, dump_id, group, every, filename, args)
        if not args:
            raise LammpsError(f"No dump {self.style_name} arguments specified")
        self.fields = [self._parse(word) for word in expand_args(lmp, args, peratom=True)]
        self.size_one = len(self.fields)
        self.format_int_user = ""
        self.format_float_user = ""
        self.format_column_user = [""] * self.size_one
        self.thresh: list[tuple[Column, str, float]] = []
        self.region_id: str | None = None
        self.typenames: list[str] | None = None

    def _parse(self, word: str) -> Column:
        known = lookup(self.system, word, DUMP_OPTIONAL)
        if known is not None:
            return Column(word, known[0], "atom", word)
        custom = custom_reference(word)
        if custom is not None:
            return self._custom_column(word, *custom)
        if word == "element":
            return Column(word, STRING, "element")
        if word in ("temperature", "heatflow"):
            raise LammpsError(f"Invalid attribute {word} in dump {self.style_name} command")
        if word in OTHER_STYLE_ATTRIBUTES:
            raise LammpsError("Dumping an atom property that isn't allocated")
        m = _REFERENCE.match(word)
        if m is None:
            raise LammpsError(f"Invalid attribute {word} in dump {self.style_name} command")
        kind, name, index = m.group(1), m.group(2), int(m.group(3) or 0)
        system = self.system
        dump = self.style_name
        if kind in "cf":
            what = "compute" if kind == "c" else "fix"
            source = system.computes.get(name) if kind == "c" else system.find_fix(name)
            if source is None:
                raise LammpsError(f"Could not find dump {dump} {what} ID: {name}")
            if not getattr(source, "peratom_flag", False):
                raise LammpsError(f"Dump {dump} {what} {name} does not compute per-atom info")
            cols = getattr(source, "size_peratom_cols", 0)
            if index == 0 and cols > 0:
                raise LammpsError(
                    f"Dump {dump} {what} {name} does not calculate per-atom vector")
            if index > 0 and cols == 0:
                raise LammpsError(f"Dump {dump} {what} {name} does not calculate per-atom array")
            if index > cols:
                raise LammpsError(f"Dump {dump} {what} {name} vector is accessed out-of-range"
                                  + more_info(20))
        else:
            if not values.variable_exists(self.lmp, name):
                raise LammpsError(f"Could not find dump {dump} variable name {name}")
            if not values.variable_is_atom_style(self.lmp, name):
                raise LammpsError(f"Dump {dump} variable {name} is not atom-style variable")
        return Column(word, FLOAT, kind, name, index)

    def _custom_column(self, word, integer, _, name, index) -> Column:
        """i_name / d_name / [id]2_name[k] (DumpCustom::parse_fields' custom branch)."""
        atoms = self.system.atoms
        if name not in atoms.custom:
            raise LammpsError(f"Could not find custom per-atom property ID: {name}")
        is_double, cols = atoms.custom[name]
        what = ("integer" if integer else "double") + (" array" if index else " vector")
        if is_double == integer or (cols > 0) != (index > 0):
            raise LammpsError(f"Property {what} {name} for dump {self.style_name} does not "
                              "exist")
        if index > cols:
            raise LammpsError(f"Dump {self.style_name} property array {name} is accessed "
                              "out-of-range" + more_info(20))
        column = Column(word, INT if integer else FLOAT, "custom", name, index)
        return column

    # -- dump_modify ------------------------------------------------------------------------

    def modify_param(self, args: list[str]) -> int:
        return option_count(args, {"thresh": self._modify_thresh, "region": self._modify_region,
                                   "element": self._modify_element,
                                   "refresh": self._modify_refresh}, "dump_modify")

    def _modify_thresh(self, words: Words) -> None:
        words.need(1, "dump_modify thresh")
        if words.peek() == "none":
            words.word()
            self.thresh = []
            return
        word, op, value = words.take(3, "dump_modify thresh")
        try:
            column = self._parse(word)
        except LammpsError:
            raise LammpsError(f"Invalid dump_modify thresh attribute: {word}") from None
        if column.source == "element":
            raise LammpsError(f"Invalid dump_modify thresh attribute: {word}")
        if op not in _THRESH_OPS:
            raise LammpsError("Invalid dump_modify thresh operator")
        if op == "|^" or value == "LAST":
            raise LammpsError("dump_modify thresh with |^ or LAST (changes since the last "
                              "snapshot) is not supported by pylmp")
        self.thresh.append((column, op, numeric(value)))

    def _modify_region(self, words: Words) -> None:
        name = words.word()
        if name == "none":
            self.region_id = None
        elif name not in self.system.regions:
            raise LammpsError(f"Dump_modify region {name} does not exist")
        else:
            self.region_id = name

    def _modify_element(self, words: Words) -> None:
        ntypes = self.system.atoms.ntypes
        if len(words) < ntypes or ntypes == 0:
            raise LammpsError(
                "Number of dump_modify element names does not match number of atom types")
        self.typenames = words.take(ntypes)

    @staticmethod
    def _modify_refresh(words: Words) -> None:
        raise LammpsError("dump_modify refresh is not supported by pylmp")

    # -- snapshots --------------------------------------------------------------------------
    def init_style(self) -> None:
        if self.format_line_user:
            tokens = self.format_line_user.split()
            if len(tokens) < self.size_one:
                raise LammpsError(f"Dump_modify format line is too short: {self.format_line_user}")
        for field in self.fields + [t[0] for t in self.thresh]:
            self._check_source(field)
        if self.region_id is not None and self.region_id not in self.system.regions:
            raise LammpsError(f"Region ID {self.region_id} for dump custom does not exist")

    def _check_source(self, field: Column) -> None:
        system = self.system
        if field.source == "c" and field.name not in system.computes:
            raise LammpsError(f"Could not find dump custom compute ID {field.name}")
        if field.source == "f" and system.find_fix(field.name) is None:
            raise LammpsError(f"Could not find dump custom fix ID {field.name}")
        if field.source == "v" and not values.variable_exists(self.lmp, field.name):
            raise LammpsError(f"Could not find dump custom variable name {field.name}")

    def column_words(self) -> list[str]:
        return [field.word for field in self.fields]

    def has_ids(self) -> bool:
        # dump image and movie draw the atoms rather than list them: no warning for them
        if self.style_name in ("image", "movie"):
            return True
        return any(field.word == "id" for field in self.fields)

    def _values(self, column: Column) -> np.ndarray:
        derived = getattr(self, "_derived", {}).get(column.word)
        if derived is not None:
            return derived
        system = self.system
        if column.source == "atom":
            return attribute(system, column.name)
        if column.source == "custom":
            return custom_attribute(column.name, column.index, column.kind == INT)[1](system)
        if column.source == "element":
            names = self.typenames or ["C"] * system.atoms.ntypes
            return np.array([names[t - 1] for t in system.atoms.type.tolist()], dtype=object)
        if column.source == "c":
            compute = system.computes[column.name]
            if not compute.initialized:
                raise LammpsError(f"Dump compute ID {column.name} cannot be invoked before "
                                  "initialization by a run")
            data = compute.compute_peratom()
        elif column.source == "f":
            data = system.find_fix(column.name).compute_peratom()
        else:
            data = values.atom_variable(self.lmp, column.name, self.groupbit)
        data = np.asarray(data, dtype=np.float64)
        return data[:, column.index - 1] if column.index else data

    def choose(self) -> np.ndarray:
        # DumpCustom::count: the computes, fixes and variables are evaluated first, then the
        # atoms chosen and packed (a compute may move atoms: chunk/atom in reduced units)
        self._derived = {}
        for column in self.fields + [t[0] for t in self.thresh]:
            if column.source in ("c", "f", "v") and column.word not in self._derived:
                self._derived[column.word] = self._values(column)
        chosen = super().choose()
        if self.region_id is not None:
            region = self.system.regions[self.region_id]
            chosen &= region.inside(self.system.atoms.x)
        for column, op, value in self.thresh:
            chosen &= _THRESH_OPS[op](self._values(column), value)
        return chosen

    def pack(self, chosen: np.ndarray) -> list[np.ndarray]:
        columns = [self._values(field)[chosen] for field in self.fields]
        self._derived = {}
        return columns
