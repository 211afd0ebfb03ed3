"""dump ID group atom N file: id type and scaled (or unscaled, dump_modify scale no)
coordinates, optionally image flags (src/dump_atom.cpp)."""

from __future__ import annotations

import numpy as np

from ...arguments import Words, option_count
from ...errors import LammpsError
from ...formatting import c_format
from ...output.dump import Dump
from ...output.peratom import attribute
from ...registry import style


@style("dump", "atom")
class DumpAtom(Dump):
    def __init__(self, lmp, dump_id, group, every, filename, args):
        super().__init__(lmp, dump_id, group, every, filename, args)
        if args:
            raise LammpsError("Illegal dump atom command")
        self.scale_flag = True
        self.image_flag = False

    def modify_param(self, args: list[str]) -> int:
        return option_count(args, {"scale": self._columns_flag("scale"),
                                   "image": self._columns_flag("image")}, "dump_modify")

    def _columns_flag(self, key: str):
        """scale or image yes/no: they change the columns, so names given by colname are
        forgotten (DumpAtom::modify_param)."""
        def read(words: Words) -> None:
            if not words:
                raise LammpsError("Illegal dump_modify command")
            setattr(self, key + "_flag", words.logical())
            self.colnames = {}
        return read

    def _names(self) -> list[str]:
        names = ["id", "type"] + (["xs", "ys", "zs"] if self.scale_flag else ["x", "y", "z"])
        return names + (["ix", "iy", "iz"] if self.image_flag else [])

    def init_style(self) -> None:
        self.size_one = len(self._names())

    def column_words(self) -> list[str]:
        return self._names()

    def colname_slots(self) -> int:
        # LAMMPS keeps names for all eight columns dump atom can have (with image flags)
        return 8

    def pack(self, chosen: np.ndarray) -> list[np.ndarray]:
        return [attribute(self.system, name)[chosen] for name in self._names()]

    def format_lines(self, columns: list[np.ndarray]) -> str:
        if not self.format_line_user:
            return super().format_lines(columns)
        # a user line format is one C format for the whole line; printf ignores extra values
        line = c_format(self.format_line_user + "\n")
        if line.count > len(columns):
            raise LammpsError(f"Dump_modify format line has more conversions than the "
                              f"{len(columns)} values of dump atom: {self.format_line_user}")
        return line.rows(columns)

    def line_formats(self) -> list[str]:
        return ["%d", "%d", "%g", "%g", "%g"] + (["%d", "%d", "%d"] if self.image_flag else [])
