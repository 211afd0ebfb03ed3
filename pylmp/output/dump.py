"""The dump base class (src/dump.cpp): file naming (``*`` = timestep, ``%`` = rank), the text
header LAMMPS writes, atom selection, sorting, the common dump_modify keywords, and the
schedule state Output keeps per dump (every N or a variable, next and last dumped step)."""

from __future__ import annotations

import numpy as np

from ..errors import LammpsError
from ..numeric import inumeric, logical
from .cformat import compile_format


class Dump:
    style_name = "?"
    clearstep = False

    def __init__(self, lmp, dump_id: str, group: str, every: int, filename: str,
                 args: list[str]):
        self.lmp = lmp
        self.system = lmp.system
        self.id = dump_id
        self.group = group
        self.groupbit = self.system.groups.bit(group)
        self.every = every
        self.var_every: str | None = None
        self.next_dump = 0
        self.last_dump = -1
        self.first_flag = False
        self.flush_flag = True
        self.append_flag = False
        self.sort_flag = False
        self.sortcol = 0          # 0: by atom ID, else 1-based column
        self.sort_descend = False
        self.padflag = 0
        self.unit_flag = False
        self.unit_count = 0
        self.time_flag = False
        self.delaystep = -1
        self.format_line_user = ""
        if filename.endswith(".bin") or filename.endswith(".gz") or filename.endswith(".zst"):
            raise LammpsError(f"Dump file {filename}: binary and compressed dump files are not "
                              "supported by pylmp")
        self.filename = filename.replace("%", "0", 1) if "%" in filename else filename
        self.multifile = "*" in self.filename
        self.fp = None
        self.size_one = 0

    # -- dump_modify ------------------------------------------------------------------------
    def modify_params(self, args: list[str]) -> None:
        if not args:
            raise LammpsError("Illegal dump_modify command: missing argument(s)")
        i = 0
        while i < len(args):
            key = args[i]

            def need(n, key=key, i=i):
                if i + n > len(args):
                    raise LammpsError(f"Illegal dump_modify {key} command: missing argument(s)")

            if key == "append":
                need(2)
                self.append_flag = logical(args[i + 1])
                i += 2
            elif key == "delay":
                need(2)
                self.delaystep = inumeric(args[i + 1])
                i += 2
            elif key == "every":
                need(2)
                word = args[i + 1]
                if word.startswith("v_"):
                    self.var_every = word[2:]
                    self.every = 0
                else:
                    every = inumeric(word)
                    if every <= 0:
                        raise LammpsError(f"Invalid dump_modify every argument: {every}")
                    self.every = every
                    self.var_every = None
                i += 2
            elif key == "first":
                need(2)
                self.first_flag = logical(args[i + 1])
                i += 2
            elif key == "flush":
                need(2)
                self.flush_flag = logical(args[i + 1])
                i += 2
            elif key == "format":
                need(2)
                if args[i + 1] == "none":
                    self.format_none()
                    i += 2
                    continue
                need(3)
                if args[i + 1] == "line":
                    self.format_line_user = args[i + 2]
                    i += 3
                else:
                    used = self.modify_format(args[i + 1], args[i + 2])
                    if not used:
                        raise LammpsError(f"Unknown dump_modify format keyword: {args[i + 1]}")
                    i += 3
            elif key == "pad":
                need(2)
                pad = inumeric(args[i + 1])
                if pad < 0:
                    raise LammpsError(f"Invalid dump_modify pad argument: {pad}")
                self.padflag = pad
                i += 2
            elif key == "sort":
                need(2)
                word = args[i + 1]
                if word == "off":
                    self.sort_flag = False
                elif word == "id":
                    self.sort_flag = True
                    self.sortcol = 0
                    self.sort_descend = False
                else:
                    col = inumeric(word)
                    if col == 0:
                        raise LammpsError(f"Invalid dump_modify sort argument: {col}")
                    self.sort_flag = True
                    self.sort_descend = col < 0
                    self.sortcol = abs(col)
                i += 2
            elif key == "units":
                need(2)
                self.unit_flag = logical(args[i + 1])
                i += 2
            elif key == "time":
                need(2)
                self.time_flag = logical(args[i + 1])
                i += 2
            else:
                used = self.modify_param(args[i:])
                if not used:
                    raise LammpsError(f"Unknown dump_modify keyword: {key}")
                i += used

    def format_none(self) -> None:
        self.format_line_user = ""

    def modify_format(self, what: str, fmt: str) -> int:
        """A style's own dump_modify format keyword (int, float, column N): 3 if used."""
        return 0

    def modify_param(self, args: list[str]) -> int:
        """A style's own dump_modify keyword: the number of words used, 0 if not one."""
        return 0

    # -- run setup --------------------------------------------------------------------------
    def init(self) -> None:
        self.init_style()
        if self.sort_flag and self.sortcol > self.size_one:
            raise LammpsError(f"Dump sort column index {self.sortcol} is invalid")
        if not self.multifile and self.fp is None:
            self.openfile()

    def init_style(self) -> None:
        raise NotImplementedError

    def openfile(self) -> None:
        if self.multifile:
            step = self.system.ntimestep
            stamp = f"{step:0{self.padflag}d}" if self.padflag else str(step)
            name = self.filename.replace("*", stamp, 1)
        else:
            name = self.filename
        try:
            self.fp = open(name, "a" if self.append_flag else "w")
        except OSError:
            raise LammpsError(f"Cannot open dump file {name}") from None

    def close(self) -> None:
        if self.fp is not None:
            self.fp.close()
            self.fp = None

    # -- one snapshot -----------------------------------------------------------------------
    def boundary_string(self) -> str:
        return " ".join(f"{b[0]}{b[1]}" for b in self.system.box.boundary)

    def header_text(self, ndump: int) -> str:
        system = self.system
        box = system.box
        text = ""
        if self.unit_flag and self.unit_count == 0:
            self.unit_count += 1
            text += f"ITEM: UNITS\n{system.units.style}\n"
        if self.time_flag:
            text += f"ITEM: TIME\n{format(system.time, '.16g')}\n"
        text += (f"ITEM: TIMESTEP\n{system.ntimestep}\nITEM: NUMBER OF ATOMS\n{ndump}\n"
                 f"ITEM: BOX BOUNDS {self.boundary_string()}\n")
        for d in range(3):
            text += "%-1.16e %-1.16e\n" % (box.lo[d], box.hi[d])
        return text + f"ITEM: ATOMS {self.columns_text()}\n"

    def columns_text(self) -> str:
        raise NotImplementedError

    def choose(self) -> np.ndarray:
        """Which atoms this snapshot writes (the group; styles add their criteria)."""
        return (self.system.atoms.mask & self.groupbit) != 0

    def pack(self, chosen: np.ndarray) -> list[np.ndarray]:
        """The columns of the chosen atoms."""
        raise NotImplementedError

    def line_formats(self) -> list[str]:
        raise NotImplementedError

    def write(self) -> None:
        if self.system.ntimestep < self.delaystep:   # dump_modify delay
            return
        if self.multifile:
            self.openfile()
        chosen = self.choose()
        columns = self.pack(chosen)
        nme = int(chosen.sum())
        if self.sort_flag and nme > 1:
            if self.sortcol == 0:
                key = self.system.atoms.id[chosen]
            else:
                key = columns[self.sortcol - 1]
            key = np.asarray(key, dtype=np.float64)
            order = np.argsort(-key if self.sort_descend else key, kind="stable")
            columns = [c[order] for c in columns]
        text = self.header_text(nme)
        if nme:
            text += self.format_lines(columns)
        self.fp.write(text)
        if self.flush_flag:
            self.fp.flush()
        if self.multifile:
            self.close()

    def format_lines(self, columns: list[np.ndarray]) -> str:
        """Each atom's line: one C format per column, joined by spaces."""
        fmt = " ".join(compile_format(f) for f in self.line_formats()) + "\n"
        rows = zip(*[c.tolist() for c in columns])
        return "".join(fmt % row for row in rows)
