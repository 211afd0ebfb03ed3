"""fix ID group ave/correlate Nevery Nrepeat Nfreq value ... [keyword args ...]
(src/fix_ave_correlate.cpp, 22 Jul 2025).

Global scalars (c_ID, c_ID[i], f_ID, f_ID[i], v_name, with wildcards) sampled every Nevery
steps (from ``start``); the last Nrepeat samples are kept in a ring and every new sample adds
the products of each kept sample with it to the correlation of its time lag (Cij(dt) =
<Vi(t) Vj(t+dt)>). Every Nfreq steps the averages (times ``prefactor``) are written to ``file``
and offered as f_ID[i][j] (column 1 the lag in steps, 2 the count, then the pairs); ``ave one``
starts over after each output (keeping the latest sample as the new origin), ``ave running``
keeps accumulating. ``type`` chooses the pairs: auto (Vi*Vi), upper (i < j), lower (j < i),
auto/upper, auto/lower, full. Keywords: type, ave, start, prefactor, file, overwrite,
title1-3."""

from __future__ import annotations

import re

import numpy as np

from ... import virial_steps
from ...arguments import Words, options
from ...errors import LammpsError
from ...formatting import printf_one
from ...output.expand import expand_args
from ...registry import style
from .ave_schedule import GlobalAveragingFix
from .ave_time import Value

# type -> the (i, j) value pairs correlated, in LAMMPS's order
PAIRS = {
    "auto": lambda n: [(i, i) for i in range(n)],
    "upper": lambda n: [(i, j) for i in range(n) for j in range(i + 1, n)],
    "lower": lambda n: [(i, j) for i in range(n) for j in range(i)],
    "auto/upper": lambda n: [(i, j) for i in range(n) for j in range(i, n)],
    "auto/lower": lambda n: [(i, j) for i in range(n) for j in range(i + 1)],
    "full": lambda n: [(i, j) for i in range(n) for j in range(n)],
}


@style("fix", "ave/correlate")
class FixAveCorrelate(GlobalAveragingFix):
    array_flag = True
    extarray = False
    unknown_ave = "Unknown fix ave/correlate ave mode: {word}"
    overwrite_needs_running = "Fix ave/correlate overwrite keyword requires ave running setting"
    title_keyword = "fix ave/correlate title{line}"

    def settings(self, args):
        words = Words(args, "fix ave/correlate")
        value_words = self.read_schedule(words)
        self.file = None
        self.ave = "one"
        self.startstep = 0
        self.prefactor = 1.0
        self.overwrite = False
        self.type = "auto"
        self.titles: list[str | None] = [None, None, None]
        table = {k: v for k, v in self.keyword_table().items() if k != "mode"}
        table.update(ave=self._ave_mode, type=self._type, prefactor=self._prefactor)
        options(words, table, "Unkown fix ave/correlate keyword: {word}")
        self.check_frequencies()
        expanded = expand_args(self.lmp, value_words, peratom=False)
        self.values = []
        for word in expanded:
            if re.search(r"\]\[", word):
                raise LammpsError(f"Unknown fix ave/correlate data type: {word}")
            self.values.append(Value(word, "fix ave/correlate"))
        for value in self.values:
            self._check(value)
        self.pairs = PAIRS[self.type](len(self.values))
        self.first = np.array([i for i, _ in self.pairs], dtype=np.int64)
        self.second = np.array([j for _, j in self.pairs], dtype=np.int64)
        self.size_array_rows = self.nrepeat
        self.size_array_cols = len(self.pairs) + 2
        self._write_header(expanded)
        self.samples = np.zeros((self.nrepeat, len(self.values)))
        self.count = np.zeros(self.nrepeat, dtype=np.int64)
        self.corr = np.zeros((self.nrepeat, len(self.pairs)))
        self.save_count = np.zeros(self.nrepeat, dtype=np.int64)
        self.save_corr = np.zeros((self.nrepeat, len(self.pairs)))
        self._restart_ring()
        self.nvalid_last = -1
        virial_steps.addstep_compute_all(self.system, self.nvalid)

    def _ave_mode(self, words: Words) -> None:
        self.ave = words.choice(("one", "running"), self.unknown_ave, "fix ave/correlate ave")

    def _type(self, words: Words) -> None:
        self.type = words.choice(tuple(PAIRS), "Unknown fix ave/correlate type: {word}",
                                 "fix ave/correlate type")

    def _prefactor(self, words: Words) -> None:
        self.prefactor = words.float("fix ave/correlate prefactor")

    def _restart_ring(self) -> None:
        self.lastindex = -1
        self.firstindex = 0
        self.nsample = 0
        step = max(self.system.ntimestep, self.startstep)
        self.nvalid = step if step % self.nevery == 0 else (step // self.nevery + 1) * self.nevery

    def _check(self, value: Value) -> None:
        source = value.source(self)
        if value.kind == "v":
            if value.index:
                # vector-style variables are not modelled: no variable qualifies
                raise LammpsError(
                    f"Fix ave/correlate variable {value.id} is not vector-style variable")
            if not self.lmp.variables.is_equal_style(value.id):
                raise LammpsError(
                    f"Fix ave/correlate variable {value.id} is not equal-style variable")
            return
        what = "compute" if value.kind == "c" else "fix"
        problems = ((value.index == 0 and not source.scalar_flag, "does not calculate a scalar"),
                    (value.index and not source.vector_flag, "does not calculate a vector"),
                    (value.index > source.size_vector, "vector is accessed out-of-range"))
        for failed, problem in problems:
            if failed:
                raise LammpsError(f"Fix ave/correlate {what} {value.id} {problem}")
        if value.kind == "f" and self.nevery % getattr(source, "global_freq", 1):
            raise LammpsError(
                f"Fix {value.id} for fix ave/correlate not computed at compatible time")

    def _write_header(self, names: list[str]) -> None:
        if self.file is None:
            return
        # LAMMPS's header names the pairs j < i-1 for type lower (the data has j < i) and
        # j < i for auto/lower (the data has j <= i)
        if self.type == "lower":
            named = [(i, j) for i in range(len(names)) for j in range(i - 1)]
        elif self.type == "auto/lower":
            named = PAIRS["lower"](len(names))
        else:
            named = self.pairs
        lines = [self.titles[0] or f"# Time-correlated data for fix {self.id}",
                 self.titles[1] or "# Timestep Number-of-time-windows",
                 self.titles[2] or "# Index TimeDelta Ncount"
                 + "".join(f" {names[i]}*{names[j]}" for i, j in named)]
        self.file.write("\n".join(lines) + "\n")
        self.file.flush()
        self.filepos = self.file.tell()

    def init(self) -> None:
        for value in self.values:
            value.source(self)
        if self.nvalid < self.system.ntimestep:
            self._restart_ring()
            virial_steps.addstep_compute_all(self.system, self.nvalid)

    def _read(self, value: Value) -> float:
        source = value.source(self)
        if value.kind == "v":
            return float(self.lmp.variables.evaluate(value.id))
        if value.index == 0:
            return float(source.compute_scalar())
        if value.kind == "c":
            return float(source.compute_vector()[value.index - 1])
        return float(source.compute_vector(value.index - 1))

    def end_of_step(self) -> None:
        if not self.due_checked():
            return
        step = self.system.ntimestep
        virial_steps.clearstep_compute(self.system)   # the values may invoke computes
        self.lastindex = (self.lastindex + 1) % self.nrepeat
        self.samples[self.lastindex] = [self._read(value) for value in self.values]
        if self.nsample < self.nrepeat:
            self.nsample += 1
        else:
            self.firstindex = (self.firstindex + 1) % self.nrepeat
        self.nvalid += self.nevery
        virial_steps.addstep_compute(self.system, self.nvalid)
        self._accumulate()
        if step % self.nfreq:
            return
        self.save_count[:] = self.count
        averaged = self.count > 0
        self.save_corr[:] = 0.0
        self.save_corr[averaged] = (self.prefactor * self.corr[averaged]
                                    / self.count[averaged, None])
        self._write(step)
        if self.ave == "one":
            self.count[:] = 0
            self.corr[:] = 0.0
            self.nsample = 1
            self._accumulate()

    def _accumulate(self) -> None:
        """Each kept sample (lag k back from the latest) times the latest, pair by pair."""
        k = np.arange(self.nsample)
        self.count[:self.nsample] += 1
        older = self.samples[(self.lastindex - k) % self.nrepeat]
        latest = self.samples[self.lastindex]
        self.corr[:self.nsample] += older[:, self.first] * latest[self.second]

    def _write(self, step: int) -> None:
        if self.file is None:
            return
        if self.overwrite:
            self.file.seek(self.filepos)
        rows = [f"{step} {self.nrepeat}\n"]
        for i in range(self.nrepeat):
            cells = (" 0.0" * len(self.pairs) if not self.count[i] else "".join(
                printf_one(" %g", float(x)) for x in self.save_corr[i]))
            rows.append(f"{i + 1} {i * self.nevery} {self.count[i]}{cells}\n")
        self.file.write("".join(rows))
        self.file.flush()
        if self.overwrite:
            self.file.truncate()

    def compute_array(self, i: int, j: int) -> float:
        if j == 0:
            return 1.0 * i * self.nevery
        if j == 1:
            return float(self.save_count[i])
        return float(self.save_corr[i, j - 2]) if self.save_count[i] else 0.0

    def unfix(self) -> None:
        if self.file is not None:
            self.file.close()
            self.file = None
