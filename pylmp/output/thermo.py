"""Thermo output (src/thermo.cpp): thermo_style one/multi/yaml/custom, thermo_modify, the
printed table with LAMMPS's column headers and C formats, and the thermo keywords that
equal-style variables read (registered with pylmp.registry.keyword)."""

from __future__ import annotations

import functools
import math
import re

from .. import domain
from ..arguments import Words, missing, options
from ..engine import sums
from ..errors import LammpsError, more_info
from ..formatting import printf_one, single_value_format
from ..numeric import inumeric
from ..registry import keyword
from . import values
from .expand import expand_args

ONELINE, MULTILINE, YAMLLINE = "one", "multi", "yaml"
INT, BIGINT, FLOAT = "int", "bigint", "float"
SCALAR, VECTOR, ARRAY = "scalar", "vector", "array"

STYLE_LINES = {
    "one": "step temp epair emol etotal press",
    "multi": "etotal ke temp pe ebond eangle edihed eimp evdwl ecoul elong press",
    "yaml": "step temp ke pe ebond eangle edihed eimp evdwl ecoul elong press",
}
DEFAULT_FORMATS = {  # (float, int) per line style
    ONELINE: ("% -14.8g", "%10d "),
    MULTILINE: ("%14.4f", "%14d"),
    YAMLLINE: ("%.15g", "%d"),
}
MULTI_HEADER = "------------ Step {:14} ----- CPU = {:12.7g} (sec) -------------"
ID_TEMP, ID_PRESS, ID_PE = "thermo_temp", "thermo_press", "thermo_pe"

_REFERENCE = re.compile(r"^([cfv])_([^\[\]]*)((?:\[[^\]]*\])*)$")


def _div(a: float, b: float) -> float:
    """C double division (inf/nan instead of Python's ZeroDivisionError)."""
    if b == 0.0:
        if a == 0.0 or math.isnan(a):
            return math.nan
        return math.copysign(math.inf, a) * math.copysign(1.0, b)
    return a / b


class Field:
    """One column: its header, value kind and how its value is found."""

    def __init__(self, header: str, kind: str, value, index1: int = 0, source: int = -1,
                 index2: int = 0):
        self.header = header
        self.kind = kind
        self.value = value      # bound method of Thermo: value(field)
        self.index1 = index1    # c_ID[i] / f_ID[i] / v_name[i] index, 0 if none
        self.index2 = index2    # f_ID[i][j] column, 0 if none
        self.source = source    # index into the compute/fix/variable list


# keyword -> (header, kind, method, computes it needs); the method is a Thermo method's name
# (without its leading "_"), or (name, component) for one that reads a component of a vector
KEYWORDS = {
    "step": ("Step", BIGINT, "step", ()),
    "elapsed": ("Elapsed", BIGINT, "elapsed", ()),
    "elaplong": ("Elaplong", BIGINT, "elaplong", ()),
    "dt": ("Dt", FLOAT, "dt", ()),
    "time": ("Time", FLOAT, "time", ()),
    "cpu": ("CPU", FLOAT, "cpu", ()),
    "tpcpu": ("T/CPU", FLOAT, "tpcpu", ()),
    "spcpu": ("S/CPU", FLOAT, "spcpu", ()),
    "cpuuse": ("%CPU", FLOAT, "cpuuse", ()),
    "cpuremain": ("CPULeft", FLOAT, "cpuremain", ()),
    "part": ("Part", INT, "part", ()),
    "timeremain": ("TimeoutLeft", FLOAT, "timeremain", ()),
    "atoms": ("Atoms", BIGINT, "atoms", ()),
    "temp": ("Temp", FLOAT, "temp", ("temp",)),
    "press": ("Press", FLOAT, "press", ("press",)),
    "pe": ("PotEng", FLOAT, "pe", ("pe",)),
    "ke": ("KinEng", FLOAT, "ke", ("temp",)),
    "etotal": ("TotEng", FLOAT, "etotal", ("temp", "pe")),
    "evdwl": ("E_vdwl", FLOAT, "evdwl", ("pe",)),
    "ecoul": ("E_coul", FLOAT, "ecoul", ("pe",)),
    "epair": ("E_pair", FLOAT, "epair", ("pe",)),
    "ebond": ("E_bond", FLOAT, "zero", ("pe",)),
    "eangle": ("E_angle", FLOAT, "zero", ("pe",)),
    "edihed": ("E_dihed", FLOAT, "zero", ("pe",)),
    "eimp": ("E_impro", FLOAT, "zero", ("pe",)),
    "emol": ("E_mol", FLOAT, "zero", ("pe",)),
    "elong": ("E_long", FLOAT, "zero", ("pe",)),
    "etail": ("E_tail", FLOAT, "zero", ("pe",)),
    "enthalpy": ("Enthalpy", FLOAT, "enthalpy", ("temp", "press", "pe")),
    "ecouple": ("Ecouple", FLOAT, "ecouple", ("pe",)),
    "econserve": ("Econserve", FLOAT, "econserve", ("temp", "pe")),
    "vol": ("Volume", FLOAT, "vol", ()),
    "density": ("Density", FLOAT, "density", ()),
    "lx": ("Lx", FLOAT, ("box_length", 0), ()),
    "ly": ("Ly", FLOAT, ("box_length", 1), ()),
    "lz": ("Lz", FLOAT, ("box_length", 2), ()),
    "xlo": ("Xlo", FLOAT, ("box_lo", 0), ()),
    "xhi": ("Xhi", FLOAT, ("box_hi", 0), ()),
    "ylo": ("Ylo", FLOAT, ("box_lo", 1), ()),
    "yhi": ("Yhi", FLOAT, ("box_hi", 1), ()),
    "zlo": ("Zlo", FLOAT, ("box_lo", 2), ()),
    "zhi": ("Zhi", FLOAT, ("box_hi", 2), ()),
    "xy": ("Xy", FLOAT, ("tilt", 0), ()),
    "xz": ("Xz", FLOAT, ("tilt", 1), ()),
    "yz": ("Yz", FLOAT, ("tilt", 2), ()),
    "avecx": ("Avecx", FLOAT, ("box_length", 0), ()),
    "avecy": ("Avecy", FLOAT, "zero", ()),
    "avecz": ("Avecz", FLOAT, "zero", ()),
    "bvecx": ("Bvecx", FLOAT, ("tilt", 0), ()),
    "bvecy": ("Bvecy", FLOAT, ("box_length", 1), ()),
    "bvecz": ("Bvecz", FLOAT, "zero", ()),
    "cvecx": ("Cvecx", FLOAT, ("tilt", 1), ()),
    "cvecy": ("Cvecy", FLOAT, ("tilt", 2), ()),
    "cvecz": ("Cvecz", FLOAT, ("box_length", 2), ()),
    "xlat": ("Xlat", FLOAT, ("lattice", 0), ()),
    "ylat": ("Ylat", FLOAT, ("lattice", 1), ()),
    "zlat": ("Zlat", FLOAT, ("lattice", 2), ()),
    "bonds": ("Bonds", BIGINT, "zero_int", ()),
    "angles": ("Angles", BIGINT, "zero_int", ()),
    "dihedrals": ("Diheds", BIGINT, "zero_int", ()),
    "impropers": ("Impros", BIGINT, "zero_int", ()),
    "pxx": ("Pxx", FLOAT, ("pcomponent", 0), ("pvector",)),
    "pyy": ("Pyy", FLOAT, ("pcomponent", 1), ("pvector",)),
    "pzz": ("Pzz", FLOAT, ("pcomponent", 2), ("pvector",)),
    "pxy": ("Pxy", FLOAT, ("pcomponent", 3), ("pvector",)),
    "pxz": ("Pxz", FLOAT, ("pcomponent", 4), ("pvector",)),
    "pyz": ("Pyz", FLOAT, ("pcomponent", 5), ("pvector",)),
    "fmax": ("Fmax", FLOAT, "fmax", ()),
    "fnorm": ("Fnorm", FLOAT, "fnorm", ()),
    "nbuild": ("Nbuild", BIGINT, "nbuild", ()),
    "ndanger": ("Ndanger", BIGINT, "ndanger", ()),
    "cella": ("Cella", FLOAT, ("box_length", 0), ()),
    "cellb": ("Cellb", FLOAT, "cellb", ()),
    "cellc": ("Cellc", FLOAT, "cellc", ()),
    "cellalpha": ("CellAlpha", FLOAT, "cellalpha", ()),
    "cellbeta": ("CellBeta", FLOAT, "cellbeta", ()),
    "cellgamma": ("CellGamma", FLOAT, "cellgamma", ()),
}

# keywords a variable may not read between runs (Thermo::evaluate_keyword)
MAXSMALLINT = 0x7FFFFFFF
_RUN_ONLY = ("elapsed", "elaplong", "cpu", "tpcpu", "spcpu", "cpuuse", "cpuremain")


class Thermo:
    """One thermo_style: its fields, formats and thermo_modify settings."""

    def __init__(self, lmp, args: list[str]):
        self.lmp = lmp
        self.style = args[0]
        self.lineflag = ONELINE
        self.modified = False
        self.normuser: bool | None = None
        self.normvalue = False
        self.lostflag = "error"
        self.lostbond = "error"   # lost bond atoms: no bonds in atom_style sphere
        self.lostbefore = False
        self.warnbefore = False
        self.flushflag = False
        self.format_line_user = ""
        self.format_float_user = ""
        self.format_int_user = ""
        if self.style in STYLE_LINES:
            line = STYLE_LINES[self.style]
            self.lineflag = {"one": ONELINE, "multi": MULTILINE, "yaml": YAMLLINE}[self.style]
        elif self.style == "custom":
            if len(args) == 1:
                raise LammpsError("Illegal thermo style custom command")
            line = " ".join(expand_args(lmp, args[1:], peratom=False))
        else:
            raise LammpsError(f"Illegal thermo style {self.style}")
        self.words = line.split()
        self.key2col = {w: i for i, w in enumerate(self.words)}
        self.compute_ids: list[str] = []
        self.compute_which: list[str] = []
        self.fix_ids: list[str] = []
        self.variable_names: list[str] = []
        self.index_temp = self.index_press_scalar = self.index_press_vector = -1
        self.index_pe = -1
        self.fields: list[Field] = []
        for word in self.words:
            self._parse_field(word)
        self.nfield_initial = len(self.fields)
        self.format_column_user = [""] * (self.nfield_initial + 1)
        self.keyword_user = [""] * (self.nfield_initial + 1)
        self.temperature = self.pressure = self.pe = None
        self.computes: list = []
        self.fixes: list = []
        self.active: list[Field] = list(self.fields)
        self.formats: list[str] = []
        self.natoms = 0
        self.normflag = False
        self.firststep = False
        self.results: dict[int, object] = {}
        self.last_per_cpu = {"tpcpu": (0.0, 0.0), "spcpu": (0, 0.0)}   # (progress, cpu)

    # -- parsing ----------------------------------------------------------------------------
    def _add_compute(self, compute_id: str, which: str) -> int:
        for i, (cid, w) in enumerate(zip(self.compute_ids, self.compute_which)):
            if cid == compute_id and w == which:
                return i
        self.compute_ids.append(compute_id)
        self.compute_which.append(which)
        return len(self.compute_ids) - 1

    def _parse_field(self, word: str) -> None:
        entry = KEYWORDS.get(word)
        if entry is not None:
            header, kind, method, needs = entry
            for need in needs:
                if need == "temp":
                    self.index_temp = self._add_compute(ID_TEMP, SCALAR)
                elif need == "press":
                    self.index_press_scalar = self._add_compute(ID_PRESS, SCALAR)
                elif need == "pvector":
                    self.index_press_vector = self._add_compute(ID_PRESS, VECTOR)
                elif need == "pe":
                    self.index_pe = self._add_compute(ID_PE, SCALAR)
            self.fields.append(Field(header, kind, self._keyword_method(word)))
            return
        m = _REFERENCE.match(word)
        indices = re.findall(r"\[([^\]]*)\]", m.group(3)) if m else []
        if m is None or len(indices) > 2 or not all(re.fullmatch(r"\d+", i) for i in indices):
            raise LammpsError(f"Unknown keyword '{word}' in thermo_style custom command")
        kind, name = m.group(1), m.group(2)
        index1 = int(indices[0]) if indices else 0
        index2 = int(indices[1]) if len(indices) > 1 else 0
        system = self.lmp.system
        if kind == "c":
            compute = system.computes.get(name)
            if compute is None:
                raise LammpsError(f"Could not find thermo custom compute ID: {name}")
            self._check_reference("compute", name, compute, index1, index2,
                                  getattr(compute, "size_vector_variable", False))
            which = SCALAR if index1 == 0 else VECTOR if index2 == 0 else ARRAY
            source = self._add_compute(name, which)
            self.fields.append(Field(word, FLOAT, self._compute_value, index1, source, index2))
        elif kind == "f":
            fix = system.find_fix(name)
            if fix is None:
                raise LammpsError(f"Could not find thermo custom fix ID: {name}")
            self._check_reference("fix", name, fix, index1, index2, False)
            self.fix_ids.append(name)
            self.fields.append(Field(word, FLOAT, self._fix_value, index1,
                                     len(self.fix_ids) - 1, index2))
        else:
            if not values.variable_exists(self.lmp, name):
                raise LammpsError(f"Could not find thermo custom variable name: {name}")
            if index2:
                raise LammpsError(f"Thermo custom variable {name} cannot have two indices")
            if index1 == 0 and not values.variable_is_equal_style(self.lmp, name):
                raise LammpsError(f"Thermo custom variable {name} is not an equal-style variable")
            if index1 and not values.variable_is_vector_style(self.lmp, name):
                raise LammpsError(f"Thermo custom variable {name} is not a vector-style variable")
            self.variable_names.append(name)
            self.fields.append(Field(word, FLOAT, self._variable_value, index1,
                                     len(self.variable_names) - 1))

    @staticmethod
    def _check_reference(what: str, name: str, source, index1: int, index2: int,
                         vector_may_grow: bool) -> None:
        """That a compute's or fix's c_ID/f_ID[i][j] field names a value it has: ``what`` is
        "compute" or "fix" in the messages; ``vector_may_grow``, its vector has no fixed
        length to check index1 against."""
        if index1 == 0 and not source.scalar_flag:
            raise LammpsError(f"Thermo custom {what} {name} does not compute a scalar")
        if index1 > 0 and index2 == 0:
            if not source.vector_flag:
                raise LammpsError(f"Thermo custom {what} {name} does not compute a vector")
            if index1 > source.size_vector and not vector_may_grow:
                raise LammpsError(f"Thermo custom {what} {name} vector is accessed "
                                  "out-of-range" + more_info(20))
        if index2 > 0:
            if not source.array_flag:
                raise LammpsError(f"Thermo custom {what} {name} does not compute an array")
            rows_fixed = not getattr(source, "size_array_rows_variable", False)
            if (rows_fixed and index1 > source.size_array_rows) or \
                    index2 > source.size_array_cols:
                raise LammpsError(f"Thermo custom {what} {name} array is accessed "
                                  "out-of-range" + more_info(20))

    # -- thermo_modify ----------------------------------------------------------------------
    def _column(self, word: str, what: str) -> int:
        if re.fullmatch(r"[+-]?\d+", word):
            icol = inumeric(word)
            if icol < 0:
                icol = self.nfield_initial + icol + 1
            icol -= 1
        else:
            icol = self.key2col.get(word, -1)
        if icol < 0 or icol >= self.nfield_initial:
            raise LammpsError(f"Invalid thermo_modify {what} argument: {word}")
        return icol

    def modify_params(self, args: list[str]) -> None:
        if not args:
            raise missing("thermo_modify")
        self.modified = True
        options(Words(args, "thermo_modify"),
                {"temp": self._modify_temp, "press": self._modify_press,
                 "lost": lambda words: self._modify_lost(words, "lost"),
                 "lost/bond": lambda words: self._modify_lost(words, "lost/bond"),
                 "warn": self._modify_warn, "norm": self._modify_norm,
                 "flush": self._modify_flush, "line": self._modify_line,
                 "colname": self._modify_colname, "format": self._modify_format},
                "Unknown thermo_modify keyword: {word}")

    def _modify_temp(self, words: Words) -> None:
        new_id = words.word("thermo_modify temp")
        if self.index_temp < 0:
            raise LammpsError("Thermo style does not use temp")
        system = self.lmp.system
        temperature = system.computes.get(new_id)
        if temperature is None:
            raise LammpsError(f"Could not find thermo_modify temperature compute {new_id}")
        if not temperature.tempflag:
            raise LammpsError(f"Thermo_modify compute {new_id} does not compute temperature")
        self.compute_ids[self.index_temp] = new_id
        self.temperature = temperature
        if temperature.groupbit != 1:
            self.lmp.out.warning("Temperature for thermo pressure is not for group all")
        if self.index_press_scalar >= 0:
            pid = self.compute_ids[self.index_press_scalar]
        elif self.index_press_vector >= 0:
            pid = self.compute_ids[self.index_press_vector]
        else:
            pid = ID_PRESS
        pcompute = system.computes.get(pid)
        if pcompute is None:
            raise LammpsError(f"Pressure compute {pid} for thermo output does not exist")
        pcompute.reset_extra_compute_fix(new_id)

    def _modify_press(self, words: Words) -> None:
        new_id = words.word("thermo_modify press")
        if self.index_press_scalar < 0 and self.index_press_vector < 0:
            raise LammpsError("Thermo style does not use press")
        if self.index_press_scalar >= 0:
            self.compute_ids[self.index_press_scalar] = new_id
        if self.index_press_vector >= 0:
            self.compute_ids[self.index_press_vector] = new_id
        pressure = self.lmp.system.computes.get(new_id)
        if pressure is None:
            raise LammpsError(f"Could not find thermo_modify pressure compute {new_id}")
        if not getattr(pressure, "pressflag", False):
            raise LammpsError(f"Thermo_modify compute {new_id} does not compute pressure")
        self.pressure = pressure

    def _modify_lost(self, words: Words, key: str) -> None:
        value = words.choice(("ignore", "warn", "error"),
                             f"Unknown thermo_modify {key} argument: {{word}}",
                             f"thermo_modify {key}")
        if key == "lost":
            self.lostflag = value
        else:
            self.lostbond = value

    def _modify_warn(self, words: Words) -> None:
        value = words.word("thermo_modify warn")
        out = self.lmp.out
        if value == "ignore":
            out.maxwarn = -1
        elif value == "always":
            out.maxwarn = 0
        elif value in ("reset", "default"):
            out.numwarn = 0
            self.warnbefore = False
            if value == "default":
                out.maxwarn = 100
        else:
            out.maxwarn = inumeric(value)

    def _modify_norm(self, words: Words) -> None:
        self.normuser = words.logical("thermo_modify norm")

    def _modify_flush(self, words: Words) -> None:
        self.flushflag = words.logical("thermo_modify flush")

    def _modify_line(self, words: Words) -> None:
        self.lineflag = words.choice((ONELINE, MULTILINE, YAMLLINE),
                                     "Unknown thermo_modify line argument: {word}",
                                     "thermo_modify line")

    def _modify_colname(self, words: Words) -> None:
        column = words.word("thermo_modify colname")
        if column == "default":
            self.keyword_user = [""] * len(self.keyword_user)
            return
        name = words.word("thermo_modify colname")
        self.keyword_user[self._column(column, "colname")] = name

    def _modify_format(self, words: Words) -> None:
        what = words.word("thermo_modify format")
        if what == "none":
            self.format_line_user = self.format_int_user = self.format_float_user = ""
            self.format_column_user = [""] * len(self.format_column_user)
            return
        fmt = words.word("thermo_modify format")
        if what == "line":
            self.format_line_user = fmt
        elif what == "int":
            found = fmt.find("%")
            if found < 0 or fmt.find("d", found) < 0:
                raise LammpsError(
                    "Thermo_modify int format does not contain a d conversion character")
            self.format_int_user = fmt
        elif what == "float":
            self.format_float_user = fmt
        else:
            self.format_column_user[self._column(what, "format")] = fmt

    # -- run setup --------------------------------------------------------------------------
    def init(self) -> None:
        system = self.lmp.system
        if self.normuser is not None:
            self.normvalue = self.normuser
        else:
            self.normvalue = system.units.style == "lj"
        self.active = list(self.fields)
        # Thermo::init: a box that may change (shrink-wrapping or a fix) shows its volume
        if domain.box_changes(system) and self.style != "custom":
            self.active.append(Field("Volume", FLOAT, self._vol))
        self._build_formats()
        self.computes = []
        for cid in self.compute_ids:
            compute = system.computes.get(cid)
            if compute is None:
                raise LammpsError(f"Could not find thermo compute with ID {cid}")
            self.computes.append(compute)
        self.fixes = []
        every = self.lmp.schedule.thermo_every
        for fid in self.fix_ids:
            fix = system.find_fix(fid)
            if fix is None:
                raise LammpsError(f"Could not find thermo fix ID {fid}")
            if every % getattr(fix, "global_freq", 1):
                raise LammpsError(f"Thermo and fix {fid} not computed at compatible times")
            self.fixes.append(fix)
        for name in self.variable_names:
            if not values.variable_exists(self.lmp, name):
                raise LammpsError(f"Could not find thermo variable {name}")
        if self.index_temp >= 0:
            self.temperature = self.computes[self.index_temp]
        if self.index_press_scalar >= 0:
            self.pressure = self.computes[self.index_press_scalar]
        if self.index_press_vector >= 0:
            self.pressure = self.computes[self.index_press_vector]
        if self.index_pe >= 0:
            self.pe = self.computes[self.index_pe]

    def _build_formats(self) -> None:
        line_formats = self.format_line_user.split() if self.format_line_user else None
        formats = []
        for i, field in enumerate(self.active):
            text = ""
            if self.lineflag == MULTILINE and i % 3 == 0:
                text += "\n"
            if self.lineflag == YAMLLINE and i == 0:
                text += "  - ["
            line_def = ""
            if line_formats is not None:
                if i >= len(line_formats):
                    raise LammpsError("No more tokens")
                line_def = line_formats[i]
            float_default, int_default = DEFAULT_FORMATS[self.lineflag]
            user_col = self.format_column_user[i] if i < len(self.format_column_user) else ""
            if user_col:
                this = user_col
            elif field.kind == FLOAT:
                this = self.format_float_user or line_def or float_default
            else:
                this = self.format_int_user or line_def or int_default
            single_value_format(this)
            if self.lineflag == ONELINE:
                text += this + " "
            elif self.lineflag == YAMLLINE:
                text += this + ", "
            else:
                name = self._header(i, field)
                text += f"{name:<8} = {this} "
            formats.append(text)
        if self.lineflag in (ONELINE, MULTILINE):
            formats[-1] = formats[-1][:-1]
        else:
            formats[-1] += "]"
        formats[-1] += "\n"
        self.formats = formats

    def _header(self, i: int, field: Field) -> str:
        user = self.keyword_user[i] if i < len(self.keyword_user) else ""
        return user or field.header

    # -- printing ---------------------------------------------------------------------------
    def header(self) -> None:
        if self.lineflag == MULTILINE:
            return
        if self.lineflag == YAMLLINE:
            text = "---\nkeywords: ["
            for i, field in enumerate(self.active):
                text += f"'{self._header(i, field)}', "
            text += "]\ndata:"
        else:
            text = ""
            for i, field in enumerate(self.active):
                width = 14 if field.kind == FLOAT else 11
                text += f"{self._header(i, field):^{width}} "
            text = text[:-1]
        self.lmp.out.message(text)

    def footer(self) -> None:
        if self.lineflag == YAMLLINE:
            self.lmp.out.message("...")

    def compute(self, flag: bool) -> None:
        """One thermo line: check for lost atoms, invoke the computes, print the fields."""
        self.firststep = flag
        system = self.lmp.system
        self.natoms = self.lost_check()
        self.normflag = self.normvalue if self.natoms else False
        self._invoke_computes()
        line = ""
        if self.lineflag == MULTILINE:
            cpu = self.lmp.schedule.timer.elapsed() if flag else 0.0
            line += MULTI_HEADER.format(system.ntimestep, cpu)
        for field, fmt in zip(self.active, self.formats):
            line += printf_one(fmt, field.value(field))
        self.lmp.out.message(line[:-1])
        if self.flushflag:
            self.lmp.out.flush()
        self.firststep = True

    def _invoke_computes(self) -> None:
        self.results = {}
        for i, compute in enumerate(self.computes):
            if self.compute_which[i] == SCALAR:
                self.results[i] = compute.compute_scalar()
            elif self.compute_which[i] == VECTOR:
                self.results[i] = compute.compute_vector()
            else:
                self.results[i] = compute.compute_array()

    def lost_check(self) -> int:
        """The current number of atoms; atoms lost through a boundary since the last check
        are an error, a warning (once) or ignored, as thermo_modify lost says. Also where
        LAMMPS notes that further warnings are suppressed (thermo_modify warn)."""
        system = self.lmp.system
        out = self.lmp.out
        if out.maxwarn > 0 and not self.warnbefore and out.numwarn > out.maxwarn:
            self.warnbefore = True
            out.message(f"WARNING: Too many warnings: {out.numwarn} vs {out.maxwarn}. "
                        "All future warnings will be suppressed")
        out.allwarn = min(MAXSMALLINT, out.numwarn)
        ntotal = system.atoms.n
        lost = system.natoms_lost
        if lost == 0:
            return ntotal
        system.natoms_lost = 0
        if self.lostflag == "ignore" or (self.lostflag == "warn" and self.lostbefore):
            return ntotal
        message = f"Lost atoms: original {ntotal + lost} current {ntotal}" + more_info(8)
        if self.lostflag == "error":
            raise LammpsError(message)
        self.lmp.out.warning(message)
        self.lostbefore = True
        return ntotal

    # -- values of compute, fix and variable fields --------------------------------------------
    def _compute_value(self, field: Field) -> float:
        compute = self.computes[field.source]
        result = self.results[field.source]
        if field.index1 == 0:
            value = float(result)
            if self.normflag and compute.extscalar:
                value /= self.natoms
            return value
        if field.index2:
            if field.index1 > len(result):   # a variable-length array shorter now
                raise LammpsError("Thermo compute array is accessed out-of-range"
                                  + more_info(20))
            value = float(result[field.index1 - 1][field.index2 - 1])
            if self.normflag and compute.extarray:
                value /= self.natoms
            return value
        if field.index1 > len(result):   # a variable-length vector shorter now
            raise LammpsError("Thermo compute vector is accessed out-of-range" + more_info(20))
        value = float(result[field.index1 - 1])
        if self.normflag and compute.extvector:
            value /= self.natoms
        return value

    def _fix_value(self, field: Field) -> float:
        fix = self.fixes[field.source]
        if field.index1 == 0:
            value = float(fix.compute_scalar())
            if self.normflag and fix.extscalar:
                value /= self.natoms
            return value
        if field.index2:
            value = float(fix.compute_array(field.index1 - 1, field.index2 - 1))
            if self.normflag and fix.extarray:
                value /= self.natoms
            return value
        value = float(fix.compute_vector(field.index1 - 1))
        extensive = fix.extvector if fix.extlist is None else fix.extlist[field.index1 - 1]
        if self.normflag and extensive:
            value /= self.natoms
        return value

    def _variable_value(self, field: Field) -> float:
        name = self.variable_names[field.source]
        if field.index1 == 0:
            return values.equal_variable(self.lmp, name)
        vector = values.vector_variable(self.lmp, name)
        return float(vector[field.index1 - 1]) if field.index1 <= len(vector) else 0.0

    # -- values of keywords (field argument unused: one signature for every column) ----------
    def _keyword_method(self, word: str):
        """The method giving keyword ``word``'s value, bound to its component if it has one."""
        method = KEYWORDS[word][2]
        if isinstance(method, str):
            return getattr(self, "_" + method)
        name, component = method
        return functools.partial(getattr(self, "_" + name), component)

    def _step(self, _=None):
        return self.lmp.system.ntimestep

    def _run(self):
        run = self.lmp.system.run_state
        return run if run is not None else self.lmp.schedule.last_run

    def _elapsed(self, _=None):
        run = self._run()
        return self.lmp.system.ntimestep - (run.first if run is not None else 0)

    def _elaplong(self, _=None):
        run = self._run()
        return self.lmp.system.ntimestep - (run.begin if run is not None else 0)

    def _dt(self, _=None):
        return self.lmp.system.dt

    def _time(self, _=None):
        system = self.lmp.system
        return system.atime + (system.ntimestep - system.atimestep) * system.dt

    def _cpu(self, _=None):
        return self.lmp.schedule.timer.elapsed() if self.firststep else 0.0

    def _tpcpu(self, _=None):
        system = self.lmp.system
        return self._per_cpu_second("tpcpu", system.ntimestep * system.dt, forward_only=True)

    def _spcpu(self, _=None):
        return self._per_cpu_second("spcpu", self.lmp.system.ntimestep, forward_only=False)

    def _per_cpu_second(self, keyword: str, progress, forward_only: bool) -> float:
        """Thermo::compute_tpcpu and compute_spcpu: how far ``progress`` (simulated time, or
        the step) went per CPU second since this keyword's last value; 0 on a run's first
        line, and (``forward_only``) when it did not go forward."""
        last_progress, last_cpu = self.last_per_cpu[keyword]
        if not self.firststep:
            cpu = 0.0
            value = 0.0
        else:
            cpu = self.lmp.schedule.timer.elapsed()
            cpu_diff = cpu - last_cpu
            diff = progress - last_progress
            value = diff / cpu_diff if cpu_diff > 0.0 and (diff > 0.0 or not forward_only) \
                else 0.0
        self.last_per_cpu[keyword] = (progress, cpu)
        return value

    def _cpuuse(self, _=None):
        return self.lmp.schedule.timer.cpu_use() if self.firststep else 0.0

    def _cpuremain(self, _=None):
        if not self.firststep:
            return 0.0
        run = self._run()
        step = self.lmp.system.ntimestep
        return _div(self.lmp.schedule.timer.elapsed() * (run.last - step), float(step - run.first))

    def _part(self, _=None):
        return 0

    def _timeremain(self, _=None):
        return 0.0

    def _atoms(self, _=None):
        return self.lmp.system.atoms.n

    def _temp(self, _=None):
        return float(self.temperature.scalar)

    def _press(self, _=None):
        return float(self.pressure.scalar)

    def _pe(self, _=None):
        value = float(self.pe.scalar)
        if self.normflag:
            value /= self.natoms
        return value

    def _ke(self, _=None):
        value = float(self.temperature.scalar)
        value *= 0.5 * self.temperature.dof * self.lmp.system.units.boltz
        if self.normflag:
            value /= self.natoms
        return value

    def _etotal(self, _=None):
        pe = self._pe()
        return self._ke() + pe

    def _pair_energy(self, names) -> float:
        pair = self.lmp.system.pair
        value = 0.0
        if pair is not None:
            for name in names:
                value += getattr(pair, name, 0.0)
        if self.normflag:
            value /= self.natoms
        return value

    def _evdwl(self, _=None):
        return self._pair_energy(("eng_vdwl",))

    def _ecoul(self, _=None):
        return self._pair_energy(("eng_coul",))

    def _epair(self, _=None):
        pair = self.lmp.system.pair
        value = 0.0
        if pair is not None:
            value = getattr(pair, "eng_vdwl", 0.0) + getattr(pair, "eng_coul", 0.0)
        if self.normflag:
            value /= self.natoms
        return value

    def _zero(self, _=None):
        return 0.0

    def _zero_int(self, _=None):
        return 0

    def _enthalpy(self, _=None):
        etmp = self._etotal()
        vtmp = self._vol()
        if self.normflag:
            vtmp /= self.natoms
        return etmp + self._press() * vtmp / self.lmp.system.units.nktv2p

    def _ecouple(self, _=None):
        total = 0.0
        for fix in self.lmp.system.fixes:
            if getattr(fix, "ecouple_flag", False):
                total += fix.compute_scalar()
        return total

    def _econserve(self, _=None):
        etotal = self._etotal()
        return self._ecouple() + etotal

    def _vol(self, _=None):
        system = self.lmp.system
        p = system.box.prd
        return float(p[0] * p[1] * p[2]) if system.dimension == 3 else float(p[0] * p[1])

    def _density(self, _=None):
        system = self.lmp.system
        atoms = system.atoms
        mass = sums.group_mass(atoms.rmass, atoms.mask, 1)
        return getattr(system.units, "mv2d", 1.0) * mass / self._vol()

    def _box_length(self, d: int, _=None):
        return float(self.lmp.system.box.prd[d])

    def _box_lo(self, d: int, _=None):
        return float(self.lmp.system.box.lo[d])

    def _box_hi(self, d: int, _=None):
        return float(self.lmp.system.box.hi[d])

    def _lattice(self, d: int, _=None) -> float:
        lattice = self.lmp.system.lattice
        return float(getattr(lattice, "xyz"[d] + "lattice", 1.0)) if lattice is not None else 1.0

    def _pcomponent(self, i: int, _=None) -> float:
        return float(self.pressure.vector[i])

    def _fmax(self, _=None):
        atoms = self.lmp.system.atoms
        return sums.force_max_norm(atoms.f, atoms.mask)[0]

    def _fnorm(self, _=None):
        atoms = self.lmp.system.atoms
        return math.sqrt(sums.force_max_norm(atoms.f, atoms.mask)[1])

    def _nbuild(self, _=None):
        return int(getattr(self.lmp.neighbor, "ncalls", 0))

    def _ndanger(self, _=None):
        return int(getattr(self.lmp.neighbor, "ndanger", 0))

    def _tilt(self, k: int, _=None) -> float:
        box = self.lmp.system.box
        return float(box.tilt[k]) if box.triclinic else 0.0

    # Thermo::compute_cellb ... compute_cellgamma: the cell edges and angles of h
    def _cellb(self, _=None):
        box = self.lmp.system.box
        if not box.triclinic:
            return self._box_length(1)
        h = box.h
        return math.sqrt(h[1] * h[1] + h[5] * h[5])

    def _cellc(self, _=None):
        box = self.lmp.system.box
        if not box.triclinic:
            return self._box_length(2)
        h = box.h
        return math.sqrt(h[2] * h[2] + h[3] * h[3] + h[4] * h[4])

    def _cellalpha(self, _=None):
        return self._cell_angle(lambda h: (h[5] * h[4] + h[1] * h[3]) / math.sqrt(
            (h[1] * h[1] + h[5] * h[5]) * (h[2] * h[2] + h[3] * h[3] + h[4] * h[4])))

    def _cellbeta(self, _=None):
        return self._cell_angle(lambda h: h[4] / math.sqrt(h[2] * h[2] + h[3] * h[3]
                                                           + h[4] * h[4]))

    def _cellgamma(self, _=None):
        return self._cell_angle(lambda h: h[5] / math.sqrt(h[1] * h[1] + h[5] * h[5]))

    def _cell_angle(self, cosine) -> float:
        """An angle of the cell in degrees: 90 in an orthogonal box, else the arc cosine of
        ``cosine(h)``."""
        box = self.lmp.system.box
        if not box.triclinic:
            return 90.0
        return math.acos(cosine(box.h)) * 180.0 / math.pi

    # -- thermo keywords in variables (Thermo::evaluate_keyword) ------------------------------
    def evaluate_keyword(self, word: str) -> float:
        system = self.lmp.system
        self.natoms = system.atoms.n
        self.normflag = self.normvalue if self.natoms else False
        if word in _RUN_ONLY and system.run_state is None:
            raise LammpsError(f"The variable thermo keyword {word} cannot be used between runs")
        needs = KEYWORDS[word][3]
        if "pe" in needs:
            self._make_current(word, self.pe, "potential energy", SCALAR)
        if "temp" in needs:
            self._make_current(word, self.temperature, "temperature", SCALAR)
        if "press" in needs:
            self._make_current(word, self.pressure, "press", SCALAR)
        if "pvector" in needs:
            self._make_current(word, self.pressure, "press", VECTOR)
        return float(self._keyword_method(word)())

    def _make_current(self, word: str, compute, what: str, which: str) -> None:
        """During a run the compute is brought up to this step; between runs LAMMPS uses the
        value it has, computing it only if it has none since the run's setup."""
        if compute is None:
            raise LammpsError(
                f"Thermo keyword {word} in variable requires thermo to use/init {what}")
        invoked = compute.invoked_scalar if which == SCALAR else compute.invoked_vector
        current = (invoked == self.lmp.system.ntimestep if self.lmp.system.run_state is not None
                   else invoked >= 0)
        if not current:
            if which == SCALAR:
                compute.compute_scalar()
            else:
                compute.compute_vector()


def _register_keywords() -> None:
    for name in KEYWORDS:
        keyword(name)(lambda lmp, _name=name: lmp.schedule.thermo.evaluate_keyword(_name))


_register_keywords()
