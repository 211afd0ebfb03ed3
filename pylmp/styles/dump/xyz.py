"""dump ID group xyz N file: the XYZ format, an element name (the type number unless
dump_modify element names them) and x y z per atom, sorted by atom ID (src/dump_xyz.cpp,
22 Jul 2025). dump_modify keywords of its own: element, types numeric|labels."""

from __future__ import annotations

import numpy as np

from ...errors import LammpsError
from ...formatting import c_format
from ...output.dump import Dump
from ...registry import style


@style("dump", "xyz")
class DumpXYZ(Dump):
    def __init__(self, lmp, dump_id, group, every, filename, args):
        if args:
            raise LammpsError("Illegal dump xyz command")
        if filename.endswith(".bin") or "%" in filename:
            raise LammpsError("Invalid dump xyz filename")
        super().__init__(lmp, dump_id, group, every, filename, args)
        self.sort_flag = True
        self.sortcol = 0
        self.typenames = self._numeric_names()

    def _numeric_names(self) -> list[str]:
        return [str(t) for t in range(self.system.atoms.ntypes + 1)]

    def modify_param(self, args: list[str]) -> int:
        ntypes = self.system.atoms.ntypes
        if args[0] == "element":
            if len(args) < ntypes + 1:
                raise LammpsError(
                    "Dump modify element names do not match number of atom types")
            self.typenames = ["0"] + list(args[1:ntypes + 1])
            return ntypes + 1
        if args[0] == "types":
            if len(args) < 2:
                raise LammpsError("Illegal dump_modify types command: missing argument(s)")
            if args[1] == "numeric":
                self.typenames = self._numeric_names()
            elif args[1] == "labels":
                raise LammpsError("Label map must be defined when using 'types labels'")
            else:
                raise LammpsError(f"Unknown option {args[1]} for dump_modify 'types' keyword")
            return 2
        return 0

    def init_style(self) -> None:
        self.size_one = 5

    def column_words(self) -> list[str]:
        return ["id", "type", "x", "y", "z"]

    def header_text(self, ndump: int) -> str:
        system = self.system
        text = f"{ndump}\n Atoms. Timestep: {system.ntimestep}"
        if self.time_flag:
            text += f" Time: {system.time:.6f}"
        return text + "\n"

    def pack(self, chosen: np.ndarray) -> list[np.ndarray]:
        atoms = self.system.atoms
        x = atoms.x[chosen]
        return [atoms.id[chosen], atoms.type[chosen], x[:, 0], x[:, 1], x[:, 2]]

    def format_lines(self, columns: list[np.ndarray]) -> str:
        line = c_format((self.format_line_user or "%s %g %g %g") + "\n")
        names = np.array([self.typenames[t] for t in columns[1].tolist()], dtype=object)
        return line.rows([names, columns[2], columns[3], columns[4]])
