"""The dump base class (src/dump.cpp): file naming (``*`` = timestep, ``%`` = rank), the text
header LAMMPS writes, atom selection, sorting, the common dump_modify keywords, and the
schedule state Output keeps per dump (every N or a variable, next and last dumped step)."""

from __future__ import annotations

import os
import re

import numpy as np

from ..arguments import Words, missing, options_or
from ..domain import remap_all
from ..errors import LammpsError
from ..formatting import fmt_general, line_format, printf
from ..numeric import inumeric
from . import values
from .number_text import number_table

# dump_modify keywords of LAMMPS's Dump that pylmp does not model
_NOT_MODELLED = ("every/time", "triclinic/general")
# dump_modify's yes/no keywords and the attribute each sets
_FLAGS = {"append": "append_flag", "first": "first_flag", "flush": "flush_flag",
          "header": "header_flag", "pbc": "pbc_flag", "units": "unit_flag", "time": "time_flag"}


class Dump:
    style_name = "?"
    clearstep = False
    binary = False   # styles that write bytes (dump image) open their files in binary mode
    fields: tuple = ()   # the named columns of custom and local dumps (each has .word)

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
        self.header_flag = True
        self.pbc_flag = False
        self.skip_var: str | None = None
        self.sort_flag = False
        self.sortcol = 0          # 0: by atom ID, else 1-based column
        self.sort_descend = False
        self.padflag = 0
        self.unit_flag = False
        self.unit_count = 0
        self.time_flag = False
        self.delaystep = -1
        self.maxfiles = -1
        self.written: list[str] = []   # with maxfiles: the files kept, oldest first
        self.format_line_user = ""
        self.colnames: dict[int, str] = {}
        if filename.endswith((".bin", ".gz", ".zst")) or ".mpiio" in filename:
            raise LammpsError(f"Dump file {filename}: binary, compressed and MPI-IO dump files "
                              "are not supported by pylmp")
        self.multiproc = "%" in filename
        self.filename = filename.replace("%", "0", 1)   # one rank: the file of rank 0
        self.multifile = "*" in self.filename
        self.fp = None
        self.size_one = 0

    # -- dump_modify ------------------------------------------------------------------------
    def modify_params(self, args: list[str]) -> None:
        if not args:
            raise missing("dump_modify")
        table = {key: self._modify_flag(key, attribute) for key, attribute in _FLAGS.items()}
        table.update({key: self._modify_unsupported(key) for key in _NOT_MODELLED})
        table.update({
            "balance": self._modify_flag("balance", None),
            "buffer": self._modify_flag("buffer", None),
            "delay": self._modify_delay, "every": self._modify_every,
            "fileper": self._files_per_rank("fileper"), "nfile": self._files_per_rank("nfile"),
            "format": self._modify_format, "colname": self._modify_colname,
            "maxfiles": self._modify_maxfiles, "pad": self._modify_pad, "skip": self._modify_skip,
            "sort": self._modify_sort})
        options_or(Words(args, "dump_modify"), table, self._style_keyword)

    def _modify_flag(self, key: str, attribute: str | None):
        """A yes/no keyword; with no attribute, one that changes nothing on one rank (how
        ranks share or buffer the writing)."""
        def read(words: Words) -> None:
            value = words.logical(f"dump_modify {key}")
            if attribute is not None:
                setattr(self, attribute, value)
        return read

    @staticmethod
    def _modify_unsupported(key: str):
        def read(words: Words) -> None:
            raise LammpsError(f"dump_modify {key} is not supported by pylmp")
        return read

    def _modify_delay(self, words: Words) -> None:
        self.delaystep = words.int("dump_modify delay")

    def _modify_every(self, words: Words) -> None:
        self._set_every(words.word("dump_modify every"))

    def _files_per_rank(self, key: str):
        def read(words: Words) -> None:
            value = words.word(f"dump_modify {key}")
            if not self.multiproc:
                raise LammpsError(f"Cannot use dump_modify {key} without % in dump file name")
            inumeric(value)   # files per group of ranks: one rank writes one file
        return read

    def _reset_or_pair(self, words: Words, key: str) -> list[str] | None:
        """format and colname: ``none`` or ``default`` resets (see _reset), else the two
        words that follow."""
        words.need(1, f"dump_modify {key}")
        if words.peek() in ("none", "default"):
            self._reset(key, words.word())
            return None
        return words.take(2, f"dump_modify {key}")

    def _modify_format(self, words: Words) -> None:
        pair = self._reset_or_pair(words, "format")
        if pair is None:
            return
        what, fmt = pair
        if what == "line":
            self.format_line_user = fmt
        elif not self.modify_format(what, fmt):
            raise LammpsError(f"Unknown dump_modify format keyword: {what}")

    def _modify_colname(self, words: Words) -> None:
        pair = self._reset_or_pair(words, "colname")
        if pair is None:
            return
        column, name = pair
        icol = self.colname_index(column)
        if icol < 0:
            raise LammpsError(f"Incorrect dump_modify arguments: colname {column} {name}")
        self.colnames[icol] = name

    def _modify_maxfiles(self, words: Words) -> None:
        value = words.word("dump_modify maxfiles")
        if not self.multifile:
            raise LammpsError("Cannot use dump_modify maxfiles without * in dump file name")
        self.maxfiles = inumeric(value)

    def _modify_pad(self, words: Words) -> None:
        pad = words.int("dump_modify pad")
        if pad < 0:
            raise LammpsError(f"Invalid dump_modify pad argument: {pad}")
        self.padflag = pad

    def _modify_skip(self, words: Words) -> None:
        value = words.word("dump_modify skip")
        if not value.startswith("v_"):
            raise LammpsError("Illegal dump_modify command")
        self.skip_var = value[2:]

    def _modify_sort(self, words: Words) -> None:
        self._set_sort(words.word("dump_modify sort"))

    def _style_keyword(self, words: Words) -> None:
        used = self.modify_param(words.ahead())
        if not used:
            raise LammpsError(f"Unknown dump_modify keyword: {words.peek()}")
        words.take(used)

    def _reset(self, key: str, value: str) -> None:
        if key == "format" and value == "none":
            self.format_none()
        elif key == "colname" and value == "default":
            self.colnames = {}
        else:
            raise missing(f"dump_modify {key}")

    def _set_every(self, word: str) -> None:
        if word.startswith("v_"):
            self.var_every = word[2:]
            self.every = 0
            return
        every = inumeric(word)
        if every <= 0:
            raise LammpsError(f"Invalid dump_modify every argument: {every}")
        self.every = every
        self.var_every = None

    def _set_sort(self, word: str) -> None:
        if word == "off":
            self.sort_flag = False
        elif word == "id":
            self.sort_flag, self.sortcol, self.sort_descend = True, 0, False
        else:
            col = inumeric(word)
            if col == 0:
                raise LammpsError(f"Invalid dump_modify sort argument: {col}")
            self.sort_flag, self.sortcol, self.sort_descend = True, abs(col), col < 0

    def colname_index(self, word: str) -> int:
        """The 0-based column a colname argument names (a 1-based or negative index, or for
        styles with named fields the field as written), or -1."""
        if not re.fullmatch(r"[+-]?\d+", word):
            fields = [field.word for field in self.fields]
            return fields.index(word) if word in fields else -1
        icol = int(word)
        if icol < 0:
            icol += self.colname_slots() + 1
        icol -= 1
        return icol if 0 <= icol < self.colname_slots() else -1

    def colname_slots(self) -> int:
        """How many columns colname may name (negative indices count back from here)."""
        return len(self.column_words())

    def format_none(self) -> None:
        self.format_line_user = ""

    def modify_format(self, what: str, fmt: str) -> bool:
        """A style's own dump_modify format keyword (int, float, column N)."""
        return False

    def modify_param(self, args: list[str]) -> int:
        """A style's own dump_modify keyword: the number of words used, 0 if not one."""
        return 0

    # -- run setup --------------------------------------------------------------------------
    def init(self) -> None:
        self.init_style()
        sorted_by_id = self.sort_flag and self.sortcol == 0
        if not sorted_by_id and not self.has_ids():
            self.lmp.out.warning(f"Dump {self.id} includes no atom IDs and is not sorted by "
                                 "ID. This may complicate post-processing tasks or "
                                 "visualization")
        if self.sort_flag and self.sortcol > self.size_one:
            raise LammpsError(f"Dump sort column index {self.sortcol} is invalid")
        if self.skip_var is not None:
            if not values.variable_exists(self.lmp, self.skip_var):
                raise LammpsError(f"Dump skip variable {self.skip_var} not found")
            if not values.variable_is_equal_style(self.lmp, self.skip_var):
                raise LammpsError(f"Variable {self.skip_var} for dump skip is invalid style")
        if not self.multifile and self.fp is None:
            self.openfile()

    def init_style(self) -> None:
        raise NotImplementedError

    def has_ids(self) -> bool:
        """Whether each line names its atom (Dump's has_id; a dump without ids and unsorted
        draws LAMMPS's warning at each init)."""
        return True

    def openfile(self) -> None:
        if self.multifile:
            step = self.system.ntimestep
            stamp = f"{step:0{self.padflag}d}" if self.padflag else str(step)
            name = self.filename.replace("*", stamp, 1)
        else:
            name = self.filename
        mode = ("a" if self.append_flag else "w") + ("b" if self.binary else "")
        try:
            self.fp = open(name, mode)
        except OSError:
            raise LammpsError(f"Cannot open dump file {name}") from None
        if self.multifile and self.maxfiles > 0:
            self.written.append(name)
            if len(self.written) > self.maxfiles:
                os.remove(self.written.pop(0))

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
            text += f"ITEM: TIME\n{fmt_general(system.time, 16)}\n"
        text += f"ITEM: TIMESTEP\n{system.ntimestep}\nITEM: NUMBER OF ATOMS\n{ndump}\n"
        if box.triclinic:
            # Dump::header_item_triclinic: the bounding box and the tilts
            text += f"ITEM: BOX BOUNDS xy xz yz {self.boundary_string()}\n"
            lo, hi = box.bound_lo, box.bound_hi
            for d in range(3):
                text += printf("%-1.16e %-1.16e %-1.16e\n", lo[d], hi[d], box.tilt[d])
        else:
            text += f"ITEM: BOX BOUNDS {self.boundary_string()}\n"
            for d in range(3):
                text += printf("%-1.16e %-1.16e\n", box.lo[d], box.hi[d])
        names = [self.colnames.get(i, word) for i, word in enumerate(self.column_words())]
        return text + f"ITEM: ATOMS {' '.join(names)}\n"

    def column_words(self) -> list[str]:
        """The default names of the columns (the ITEM: ATOMS line)."""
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
        system = self.system
        if system.ntimestep < self.delaystep:   # dump_modify delay
            return
        if self.skip_var is not None and values.equal_variable(self.lmp, self.skip_var) != 0.0:
            return
        if self.multifile:
            self.openfile()
        if self.pbc_flag:
            saved = (system.atoms.x.copy(), system.atoms.image.copy())
            remap_all(system)
        try:
            chosen = self.choose()
            columns = self.pack(chosen)
        finally:
            if self.pbc_flag:
                system.atoms.x[:], system.atoms.image[:] = saved
        nme = int(chosen.sum())
        if self.sort_flag and nme > 1:
            key = system.atoms.id[chosen] if self.sortcol == 0 else columns[self.sortcol - 1]
            key = np.asarray(key, dtype=np.float64)
            order = merge_sort_order(-key if self.sort_descend else key)
            columns = [c[order] for c in columns]
        text = self.header_text(nme) if self.header_flag else ""
        if nme:
            text += self.format_lines(columns)
        self.fp.write(text)
        if self.flush_flag:
            self.fp.flush()
        if self.multifile:
            self.close()

    def format_lines(self, columns: list[np.ndarray]) -> str:
        """Each atom's line: one C format per column, joined by spaces; compiled where every
        format is a plain %d (of integers) or %g (of finite values)."""
        formats = self.line_formats()
        if len(columns) == len(formats) and all(
                (f == "%d" and c.dtype.kind in "iu")
                or (f == "%g" and c.dtype.kind == "f" and np.isfinite(c).all())
                for f, c in zip(formats, columns)):
            return number_table(formats, columns) + "\n"
        return line_format(formats).rows(columns)


def merge_sort_order(key: np.ndarray) -> np.ndarray:
    """The order utils::merge_sort gives Dump::sort: insertion sort (stable) of runs of 64,
    then merges of neighbouring runs that take the right run's entry on a tie, so equal keys
    from a later run come first. A merge of runs L and R is a stable sort of R + L; each
    level sorts all its pairs at once by (pair, key, left-side-last)."""
    n = len(key)
    chunk = 64
    position = np.arange(n)
    order = np.lexsort((key, position // chunk))
    while chunk < n:
        pair = position // (2 * chunk)
        left = (position // chunk) % 2 == 0
        order = order[np.lexsort((left, key[order], pair))]
        chunk *= 2
    return order


class ColumnFormats:
    """dump_modify format int|float|N for dumps of typed columns (dump custom, dump local):
    the user's formats by kind and by column, ahead of the defaults. A style names its
    columns' kinds: ``default_formats`` by kind, the first of them the integer kind, and
    ``float_kind``; each format is followed by ``format_separator``."""

    format_separator = ""

    def format_none(self) -> None:
        super().format_none()
        self.format_int_user = self.format_float_user = ""
        self.format_column_user = [""] * self.size_one

    def modify_format(self, what: str, fmt: str) -> bool:
        if what == "int":
            found = fmt.find("%")
            if found < 0 or fmt.find("d", found) < 0:
                raise LammpsError("Dump_modify int format does not contain d character")
            self.format_int_user = fmt
        elif what == "float":
            self.format_float_user = fmt
        else:
            icol = int(what) - 1 if re.fullmatch(r"\d+", what) else -1
            if icol < 0 or icol >= self.size_one:
                raise self.bad_format_column(what, icol)
            self.format_column_user[icol] = fmt
        return True

    def line_formats(self) -> list[str]:
        tokens = self.format_line_user.split() if self.format_line_user else None
        int_kind = next(iter(self.default_formats))
        formats = []
        for i, field in enumerate(self.fields):
            if self.format_column_user[i]:
                fmt = self.format_column_user[i]
            elif field.kind == int_kind and self.format_int_user:
                fmt = self.format_int_user
            elif field.kind == self.float_kind and self.format_float_user:
                fmt = self.format_float_user
            elif tokens is not None:
                fmt = tokens[i]
            else:
                fmt = self.default_formats[field.kind]
            formats.append(fmt + self.format_separator)
        return formats

    def bad_format_column(self, what: str, icol: int) -> LammpsError:
        return LammpsError(f"Unknown dump_modify format ID keyword: {what}")
