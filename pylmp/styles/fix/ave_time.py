"""fix ID group ave/time Nevery Nrepeat Nfreq value ... [keyword args ...]
(src/fix_ave_time.cpp, 22 Jul 2025).

Values are global scalars (mode scalar: c_ID, c_ID[i], f_ID, f_ID[i], v_name) or global vectors
(mode vector: c_ID, f_ID), with c_ID[*]-style wildcards. Each is sampled every Nevery steps,
Nrepeat times, ending on multiples of Nfreq; the averages are combined across Nfreq epochs as
``ave one|running|window M`` says, written to ``file`` (flushed at once) and offered to thermo
and variables as f_ID, f_ID[i] (and, for several vectors, f_ID[i][j]).
Keywords: mode, ave, start, off, file, overwrite, format, title1, title2, title3.
"""

from __future__ import annotations

import re

import numpy as np

from ... import virial_steps
from ...arguments import Words, options
from ...errors import LammpsError
from ...formatting import fmt, printf_one
from ...output.expand import expand_args
from ...registry import style
from .ave_schedule import GlobalAveragingFix

_VALUE = re.compile(r"^([cfv])_([^\[\]]+)((?:\[[^\]]*\])*)$")


class Value:
    """One input: kind 'c', 'f' or 'v', its ID, the 1-based index (0: none) and whether it is
    averaged (``off`` keeps the latest sample)."""

    def __init__(self, word: str, style: str = "fix ave/time"):
        m = _VALUE.match(word)
        indices = re.findall(r"\[([^\]]*)\]", m.group(3)) if m else []
        if m is None or len(indices) > 1 or (indices and not indices[0].isdigit()):
            raise LammpsError(f"Invalid {style} argument: {word}")
        self.word = word
        self.kind = m.group(1)
        self.id = m.group(2)
        self.index = int(indices[0]) if indices else 0
        self.averaged = True

    def source(self, fix):
        """The compute or fix the input names (None for a variable), with LAMMPS's message
        naming ``fix`` if it does not exist."""
        system = fix.system
        owner = f"fix {fix.style_name}"
        if self.kind == "c":
            compute = system.computes.get(self.id)
            if compute is None:
                raise LammpsError(f"Compute ID {self.id} for {owner} does not exist")
            return compute
        if self.kind == "f":
            found = system.find_fix(self.id)
            if found is None:
                raise LammpsError(f"Fix ID {self.id} for {owner} does not exist")
            return found
        if not fix.lmp.variables.exists(self.id):
            raise LammpsError(f"Variable name {self.id} for {owner} does not exist")
        return None


@style("fix", "ave/time")
class FixAveTime(GlobalAveragingFix):
    dynamic_group_allow = True

    def settings(self, args):
        words = Words(args, "fix ave/time")
        value_words = self.read_schedule(words)
        if not value_words:
            raise LammpsError(
                "No values from computes, fixes, or variables used in fix ave/time command")
        self.file = None
        self.yaml = False
        self.ave = "one"
        self.nwindow = 0
        self.startstep = 0
        self.mode = "scalar"
        self.off: list[int] = []
        self.overwrite = False
        self.format = " %g"
        self.titles: list[str | None] = [None, None, None]
        options(words, {**self.keyword_table(), "off": self._off, "format": self._format},
                "Unknown fix ave/time keyword {word}")

        expanded = (expand_args(self.lmp, value_words, peratom=False) if self.mode == "scalar"
                    else expand_args(self.lmp, value_words, peratom=False, array=True))
        self.values = [Value(w) for w in expanded]
        for column in self.off:
            if column < 1 or column > len(self.values):
                raise LammpsError(f"Invalid fix ave/time off column: {column}")
            self.values[column - 1].averaged = False
        self.check_frequencies()
        for value in self.values:
            self._check(value)
        self.nrows = self._column_length() if self.mode == "vector" else len(self.values)
        self._declare_outputs()
        self._write_header()
        self._allocate()
        self.irepeat = 0
        self.iwindow = 0
        self.window_full = False
        self.norm = 0
        self.yaml_header = False
        self.nvalid = self.next_valid()
        # which computes the values invoke is known only once they are read
        virial_steps.addstep_compute_all(self.system, self.nvalid)

    # -- keywords -----------------------------------------------------------------------------
    def _file(self, words: Words) -> None:
        path = words.peek()
        self.yaml = path is not None and re.search(r"\.[yY][aA]?[mM][lL]$", path) is not None
        super()._file(words)

    def _off(self, words: Words) -> None:
        self.off.append(words.int("fix ave/time off"))

    def _format(self, words: Words) -> None:
        self.format = words.word("fix ave/time format")

    # -- checks -------------------------------------------------------------------------------
    def _source(self, value: Value):
        return value.source(self)

    def _check(self, value: Value) -> None:
        source = self._source(value)
        what = {"c": "compute", "f": "fix"}.get(value.kind)
        if value.kind == "v":
            if self.mode == "vector" or value.index:
                # vector-style variables are not modelled: no variable qualifies
                raise LammpsError(
                    f"Fix ave/time variable {value.id} is not vector-style variable")
            if not self.lmp.variables.is_equal_style(value.id):
                raise LammpsError(f"Fix ave/time variable {value.id} is not equal-style variable")
            return
        if self.mode == "scalar":
            if value.index == 0 and not source.scalar_flag:
                raise LammpsError(f"Fix ave/time {what} {value.id} does not calculate a scalar")
            if value.index and not source.vector_flag:
                raise LammpsError(f"Fix ave/time {what} {value.id} does not calculate a vector")
            if value.index > source.size_vector:
                raise LammpsError(
                    f"Fix ave/time {what} {value.id} vector is accessed out-of-range")
        else:
            if value.index == 0 and not source.vector_flag:
                raise LammpsError(f"Fix ave/time {what} {value.id} does not calculate a vector")
            if value.index and not source.array_flag:
                raise LammpsError(f"Fix ave/time {what} {value.id} does not calculate an array")
            if value.index and value.index > source.size_array_cols:
                raise LammpsError(
                    f"Fix ave/time {what} {value.id} array is accessed out-of-range")
        if value.kind == "f" and self.nevery % getattr(source, "global_freq", 1):
            raise LammpsError(
                f"Fix {value.id} for fix ave/time not computed at compatible time")

    def _allocate(self) -> None:
        shape = (len(self.values),) if self.mode == "scalar" else (self.nrows, len(self.values))
        self.sample = np.zeros(shape)
        self.total = np.zeros(shape)
        self.window = np.zeros((self.nwindow,) + shape) if self.ave == "window" else None

    def _variable_length(self) -> bool:
        """An input whose length the run may change (a per-chunk compute)."""
        return self.mode == "vector" and any(
            getattr(self._source(v), "size_array_rows_variable" if v.index
                    else "size_vector_variable", False) for v in self.values if v.kind == "c")

    def _resize(self, columns: list) -> None:
        """column_length(1): a per-chunk compute's current row count, the length of the
        columns just read (LAMMPS locks the chunk count); the averages restart when it
        changes."""
        lengths = {len(column) for column in columns}
        if len(lengths) > 1:
            raise LammpsError("Fix ave/time columns have inconsistent lengths")
        nrows = lengths.pop()
        if nrows != self.nrows:
            self.nrows = nrows
            self._declare_outputs()
            self._allocate()
            self.norm = 0
            self.iwindow = 0
            self.window_full = False

    def _column_length(self) -> int:
        length = 0
        for value in self.values:
            source = self._source(value)
            size = source.size_array_rows if value.index else source.size_vector
            if length == 0:
                length = size
            elif size != length:
                raise LammpsError("Fix ave/time columns have inconsistent lengths")
        return length

    def _declare_outputs(self) -> None:
        """What this fix offers (scalar, vector or array) and whether each output is extensive,
        from the inputs, as LAMMPS sets them."""
        def extensive(value: Value) -> bool:
            if value.kind == "v":
                return False
            source = self._source(value)
            if self.mode == "vector" and value.index:
                return bool(source.extarray)
            return bool(source.extscalar if value.index == 0 and self.mode == "scalar"
                        else source.extvector)

        n = len(self.values)
        if self.mode == "scalar" and n == 1:
            self.scalar_flag = True
            self.extscalar = extensive(self.values[0])
        elif self.mode == "scalar":
            self.vector_flag = True
            self.size_vector = n
            self.extlist = [extensive(v) for v in self.values]
            self.extvector = any(self.extlist) and all(self.extlist)
        elif n == 1:
            self.vector_flag = True
            self.size_vector = self.nrows
            self.extvector = extensive(self.values[0])
        else:
            self.array_flag = True
            self.size_array_rows = self.nrows
            self.size_array_cols = n
            flags = {extensive(v) for v in self.values}
            if len(flags) > 1:
                raise LammpsError("Fix ave/time cannot set output array intensive/extensive "
                                  "from these inputs")
            self.extarray = flags.pop()

    def _write_header(self) -> None:
        if self.file is None:
            return
        names = " ".join(v.word for v in self.values)
        lines = [self.titles[0] or f"# Time-averaged data for fix {self.id}"]
        if self.titles[1] is not None:
            lines.append(self.titles[1])
        elif self.mode == "scalar":
            lines.append(f"# TimeStep {names}")
        else:
            lines.append("# TimeStep Number-of-rows")
        if self.mode == "vector":
            lines.append(self.titles[2] if self.titles[2] is not None else f"# Row {names}")
        text = "\n".join(lines) + "\n" + ("---\n" if self.yaml else "")
        self.file.write(text)
        self.file.flush()
        self.filepos = self.file.tell()

    # -- schedule -----------------------------------------------------------------------------
    def init(self) -> None:
        for value in self.values:
            self._source(value)
        if self.reschedule():
            virial_steps.addstep_compute_all(self.system, self.nvalid)

    def end_of_step(self) -> None:
        step = self.system.ntimestep
        if step != self.nvalid:
            return
        virial_steps.clearstep_compute(self.system)   # the values may invoke computes
        columns = [self._read(value) for value in self.values]
        if self.irepeat == 0:
            if self._variable_length():
                self._resize(columns)
            self.sample[...] = 0.0
        for j, (value, column) in enumerate(zip(self.values, columns)):
            if self.mode == "scalar":
                self.sample[j] = self.sample[j] + column if value.averaged else column
            else:
                self.sample[:, j] = self.sample[:, j] + column if value.averaged else column
        epoch_done = self.sampled(step)
        virial_steps.addstep_compute(self.system, self.nvalid)
        if not epoch_done:
            return
        averaged = np.array([v.averaged for v in self.values])
        self.sample[..., averaged] /= float(self.nrepeat)
        self._combine()
        self._write(step)

    def _read(self, value: Value):
        source = self._source(value)
        if value.kind == "v":
            return float(self.lmp.variables.evaluate(value.id))
        if self.mode == "vector":
            column = value.index - 1
            if value.kind == "c":
                data = source.compute_array()[:, column] if value.index else \
                    source.compute_vector()
                return np.asarray(data, dtype=np.float64)
            if value.index:
                return np.array([source.compute_array(i, column) for i in range(self.nrows)])
            return np.array([source.compute_vector(i) for i in range(self.nrows)])
        if value.kind == "c":
            if value.index == 0:
                return float(source.compute_scalar())
            return float(source.compute_vector()[value.index - 1])
        if value.index == 0:
            return float(source.compute_scalar())
        return float(source.compute_vector(value.index - 1))

    def _combine(self) -> None:
        """ave one | running | window: fold this epoch's averages into the totals."""
        if self.ave == "one":
            self.total[...] = self.sample
            self.norm = 1
        elif self.ave == "running":
            self.total += self.sample
            self.norm += 1
        else:
            self.total += self.sample
            if self.window_full:
                self.total -= self.window[self.iwindow]
            self.window[self.iwindow] = self.sample
            self.iwindow += 1
            if self.iwindow == self.nwindow:
                self.iwindow = 0
                self.window_full = True
            self.norm = self.nwindow if self.window_full else self.iwindow
        off = np.array([not v.averaged for v in self.values])
        self.total[..., off] = self.norm * self.sample[..., off]

    def _write(self, step: int) -> None:
        if self.file is None:
            return
        if self.overwrite:
            self.file.seek(self.filepos)
        result = self.total / self.norm
        names = [v.word for v in self.values]
        if self.yaml:
            text = self._yaml(step, result, names)
        elif self.mode == "scalar":
            text = f"{step}" + "".join(printf_one(self.format, float(x)) for x in result) + "\n"
        else:
            text = f"{step} {self.nrows}\n" + "".join(
                f"{i + 1}" + "".join(printf_one(self.format, float(x)) for x in row) + "\n"
                for i, row in enumerate(result))
        self.file.write(text)
        self.file.flush()
        if self.overwrite:
            self.file.truncate()

    def _yaml(self, step: int, result, names: list[str]) -> str:
        keys = "".join(f"'{n}', " for n in names)
        header = ""
        if not self.yaml_header or self.overwrite:
            self.yaml_header = True
            header = (f"keywords: ['Step', {keys}]\n" if self.mode == "scalar"
                      else f"keywords: [{keys}]\n") + "data:\n"
        if self.mode == "scalar":
            return header + f"  - [{step}, " + "".join(
                f"{fmt(x)}, " for x in result) + "]\n"
        return header + f"  {step}:\n" + "".join(
            "  - [" + "".join(f"{fmt(x)}, " for x in row) + "]\n" for row in result)

    # -- outputs ------------------------------------------------------------------------------
    def compute_scalar(self) -> float:
        return float(self.total[0] / self.norm) if self.norm else 0.0

    def compute_vector(self, i: int) -> float:
        if i >= self.nrows or not self.norm:
            return 0.0
        if self.mode == "scalar":
            return float(self.total[i] / self.norm)
        return float(self.total[i, 0] / self.norm)

    def compute_array(self, i: int, j: int) -> float:
        if i >= self.nrows or not self.norm:
            return 0.0
        return float(self.total[i, j] / self.norm)

    def unfix(self) -> None:
        if self.file is not None:
            if self.yaml:
                self.file.write("...\n")
            self.file.close()
            self.file = None
