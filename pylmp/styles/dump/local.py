"""dump ID group local N file attr ...: one line per local entry (a pair, a contact) with the
values of local computes and fixes, c_ID / c_ID[i] / f_ID / f_ID[i] and ``index`` (the entry's
1-based row), dump_modify label, format int/float/N/line and colname (src/dump_local.cpp)."""

from __future__ import annotations

import re

import numpy as np

from ...arguments import option_count
from ...errors import LammpsError
from ...formatting import line_format
from ...output.dump import ColumnFormats, Dump
from ...output.expand import expand_args
from ...registry import style

INT = "int"
DOUBLE = "double"
_REFERENCE = re.compile(r"^([cf])_([^\[\]]+)(?:\[(\d+)\])?$")


class LocalColumn:
    def __init__(self, word: str, kind: str, source: str = "", name: str = "", index: int = 0):
        self.word = word
        self.kind = kind        # INT (index) or DOUBLE
        self.source = source    # "", "c" or "f"
        self.name = name        # compute or fix ID
        self.index = index      # column of a local array, 0 for a local vector


@style("dump", "local")
class DumpLocal(ColumnFormats, Dump):
    clearstep = True
    default_formats = {INT: "%d", DOUBLE: "%g"}
    float_kind = DOUBLE
    format_separator = " "

    def __init__(self, lmp, dump_id, group, every, filename, args):
        super().__init__(lmp, dump_id, group, every, filename, args)
        if not args:
            raise LammpsError("No dump local arguments specified")
        self.fields = [self._parse(word) for word in expand_args(lmp, args, peratom=False,
                                                                 local=True)]
        if not any(field.source for field in self.fields):
            raise LammpsError("Dump local attributes contain no compute or fix")
        self.size_one = len(self.fields)
        self.label = "ENTRIES"
        self.format_int_user = ""
        self.format_float_user = ""
        self.format_column_user = [""] * self.size_one

    def _parse(self, word: str) -> LocalColumn:
        if word == "index":
            return LocalColumn(word, INT)
        m = _REFERENCE.match(word)
        if m is None:
            raise LammpsError(f"Invalid attribute {word} in dump local command")
        kind, name, index = m.group(1), m.group(2), int(m.group(3) or 0)
        what = "compute" if kind == "c" else "fix"
        source = self.system.computes.get(name) if kind == "c" else self.system.find_fix(name)
        if source is None:
            raise LammpsError(f"Could not find dump local {what} ID {name}")
        verb = "calculate" if kind == "c" else "compute"
        if not getattr(source, "local_flag", False):
            raise LammpsError(f"Dump local {what} {name} does not compute local info")
        cols = getattr(source, "size_local_cols", 0)
        if index == 0 and cols > 0:
            raise LammpsError(f"Dump local {what} {name} does not {verb} local vector")
        if index > 0 and cols == 0:
            raise LammpsError(f"Dump local {what} {name} does not {verb} local array")
        if index > cols:
            raise LammpsError(f"Dump local {what} {name} vector is accessed out-of-range")
        return LocalColumn(word, DOUBLE, kind, name, index)

    # -- dump_modify ------------------------------------------------------------------------
    def modify_param(self, args: list[str]) -> int:
        return option_count(args, {"label": self._modify_label}, "dump_modify")

    def _modify_label(self, words) -> None:
        self.label = words.word("dump_modify label")

    def bad_format_column(self, what: str, icol: int) -> LammpsError:
        # LAMMPS names the column by its 0-based index here
        return LammpsError(f"Illegal dump_modify format column number {icol}")

    # -- snapshots --------------------------------------------------------------------------
    def init_style(self) -> None:
        if self.sort_flag and self.sortcol == 0:
            raise LammpsError("Dump local cannot sort by atom ID")
        tokens = self.format_line_user.split() if self.format_line_user else None
        if tokens is not None and len(tokens) < self.size_one:
            raise LammpsError(f"Dump_modify format line is too short: {self.format_line_user}")
        system = self.system
        for field in self.fields:
            if field.source == "c" and field.name not in system.computes:
                raise LammpsError(f"Could not find dump local compute ID {field.name}")
            if field.source == "f":
                fix = system.find_fix(field.name)
                if fix is None:
                    raise LammpsError(f"Could not find dump local fix ID {field.name}")
                if self.every % getattr(fix, "local_freq", 1):
                    raise LammpsError(
                        f"Dump local and fix {field.name} not computed at compatible times")

    def header_text(self, ndump: int) -> str:
        text = super().header_text(ndump)
        # Dump's header with the local label: NUMBER OF <label>, and <label> for the columns
        text = text.replace("ITEM: NUMBER OF ATOMS\n", f"ITEM: NUMBER OF {self.label}\n", 1)
        head, _, columns = text.rpartition("ITEM: ATOMS ")
        return f"{head}ITEM: {self.label} {columns}"

    def column_words(self) -> list[str]:
        return [field.word for field in self.fields]

    def _sources(self) -> dict:
        """Each compute or fix of the dump, evaluated once (DumpLocal::count)."""
        system = self.system
        data = {}
        for field in self.fields:
            key = (field.source, field.name)
            if not field.source or key in data:
                continue
            if field.source == "c":
                # LAMMPS 22 Jul 2025 invokes local computes between runs too (write_dump),
                # once a run has initialized them
                compute = system.computes[field.name]
                if not compute.initialized:
                    raise LammpsError(f"Dump compute ID {field.name} cannot be invoked before "
                                      "initialization by a run")
                data[key] = compute.compute_local()
            else:
                data[key] = system.find_fix(field.name).compute_local()
        nrows = {len(values) for values in data.values()}
        if len(nrows) > 1:
            raise LammpsError("Dump local count is not consistent across input fields")
        return data

    def choose(self) -> np.ndarray:
        self._data = self._sources()
        nrows = len(next(iter(self._data.values())))
        return np.ones(nrows, dtype=bool)

    def pack(self, chosen: np.ndarray) -> list[np.ndarray]:
        columns = []
        for field in self.fields:
            if not field.source:
                columns.append(np.arange(1, len(chosen) + 1, dtype=np.float64))
                continue
            values = np.asarray(self._data[(field.source, field.name)], dtype=np.float64)
            columns.append(values[:, field.index - 1] if field.index else values)
        self._data = {}
        return columns

    def format_lines(self, columns: list[np.ndarray]) -> str:
        """One fprintf per value, each format followed by a space; int columns are the
        values cast to int."""
        converted = [c.astype(np.int64) if f.kind == INT else c
                     for c, f in zip(columns, self.fields)]
        return line_format(self.line_formats(), sep="").rows(converted)
