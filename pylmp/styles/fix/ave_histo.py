"""fix ID group ave/histo Nevery Nrepeat Nfreq lo hi Nbin value ... [keywords]: one histogram of
all the input values, sampled every Nevery steps Nrepeat times before each multiple of Nfreq,
then averaged over Nfreq outputs (``ave one|running|window M``) (src/fix_ave_histo.cpp,
22 Jul 2025).

Inputs are all global (scalars in ``mode scalar``; vectors or array columns in ``mode
vector``), all per-atom (atom attributes x..fz, per-atom computes and fixes, atom-style
variables; only the group's atoms count) or all local; ``kind`` says which when a source
offers several. ``beyond ignore|end|extra`` decides where values outside [lo, hi] go. The
global vector is (total count, count not binned, min, max); the global array has a row per
bin (coordinate, count, count/total). The ``file`` output and its header lines are LAMMPS's."""

from __future__ import annotations

import numpy as np

from ... import virial_steps
from ...arguments import Words, options
from ...errors import LammpsError
from ...formatting import fmt, printf
from ...numeric import inumeric, numeric
from ...output.expand import expand_args
from ...registry import style
from ..peratom_source import check_columns
from .ave_schedule import GlobalAveragingFix, next_valid
from .ave_time import Value
from .peratom_inputs import ATOM_ATTRIBUTES, atom_attribute

BIG = 1.0e20
KINDS = ("global", "peratom", "local")


@style("fix", "ave/histo")
class FixAveHisto(GlobalAveragingFix):
    dynamic_group_allow = True
    vector_flag = True
    size_vector = 4
    array_flag = True
    size_array_cols = 3
    extvector = False
    extarray = False
    unknown_ave = "Unknown fix ave/histo ave option: {word}"
    unknown_mode = "Unknown fix ave/histo mode option: {word}"
    overwrite_needs_running = "fix ave/histo overwrite keyword requires ave running setting"
    title_keyword = "fix ave/histo  title{line}"   # LAMMPS's message has two spaces here

    def settings(self, args):
        if len(args) < 7:
            raise LammpsError("Illegal fix ave/histo command: missing argument(s)")
        self.nevery, self.nrepeat, self.nfreq = (inumeric(w) for w in args[:3])
        self.lo, self.hi = numeric(args[3]), numeric(args[4])
        nbins = inumeric(args[5])
        words = Words(args, "fix ave/histo", pos=6)
        value_words = []
        while words and (words.peek() in ATOM_ATTRIBUTES
                         or words.peek()[:2] in ("c_", "f_", "v_")):
            value_words.append(words.word())
        self.file = None
        self.ave = "one"
        self.nwindow = 0
        self.startstep = 0
        self.mode = "scalar"
        self.beyond = "ignore"
        self.overwrite = False
        self.kind = None
        self.titles: list[str | None] = [None, None, None]
        options(words, {**self.keyword_table(), "kind": self._kind, "beyond": self._beyond},
                "Unknown fix ave/histo option: {word}")
        self.check_frequencies()
        expanded = expand_args(self.lmp, value_words, peratom=False,
                               array=self.mode == "vector")
        self.values = [Value(w, "fix ave/histo") if w not in ATOM_ATTRIBUTES else None
                       for w in expanded]
        self.words = expanded
        self._settle_kind()
        for word, value in zip(self.words, self.values):
            if value is not None:
                self._check(word, value)
        self.nbins = nbins + 2 if self.beyond == "extra" else nbins
        self.size_array_rows = self.nbins
        self.binsize = (self.hi - self.lo) / nbins if nbins else 0.0
        self.bininv = 1.0 / self.binsize if self.binsize else 0.0
        self.coord = self.lo + (np.arange(self.nbins) + 0.5) * self.binsize
        if self.beyond == "extra":
            self.coord[0] = self.lo
            self.coord[1:-1] = self.lo + (np.arange(nbins) + 0.5) * self.binsize
            self.coord[-1] = self.hi
        self.bin = np.zeros(self.nbins)
        self.bin_total = np.zeros(self.nbins)
        self.stats = np.zeros(4)
        self.stats_total = np.zeros(4)
        self.bin_list = np.zeros((self.nwindow, self.nbins))
        self.stats_list = np.zeros((self.nwindow, 4))
        self.irepeat = 0
        self.iwindow = 0
        self.window_limit = False
        self._write_header()
        self.nvalid = next_valid(self.system.ntimestep, self.nevery, self.nrepeat, self.nfreq)
        virial_steps.addstep_compute_all(self.system, self.nvalid)

    # -- keywords -----------------------------------------------------------------------------
    def _kind(self, words: Words) -> None:
        kind = words.word("fix ave/histo kind")
        if kind not in KINDS:
            raise LammpsError(f"Unknown fix ave/histo kind option: {kind}")
        self.kind = kind

    def _beyond(self, words: Words) -> None:
        self.beyond = words.word("fix ave/histo beyond")
        if self.beyond not in ("ignore", "end", "extra"):
            raise LammpsError(f"Unknown fix ave/histo beyond option: {self.beyond}")

    # -- checks -------------------------------------------------------------------------------
    def _source(self, value: Value):
        return value.source(self)

    def _kinds_of(self, value: Value | None) -> tuple[bool, bool, bool]:
        """(global, per-atom, local): what the input offers."""
        if value is None:
            return False, True, False
        source = self._source(value)
        if source is None:
            atom = self.lmp.variables.is_atom_style(value.id)
            return not atom, atom, False
        return (bool(source.scalar_flag or source.vector_flag or source.array_flag),
                bool(source.peratom_flag), bool(source.local_flag))

    def _settle_kind(self) -> None:
        for value in self.values:
            offers = self._kinds_of(value)
            if self.kind is None:
                self.kind = next((k for k, ok in zip(KINDS, offers) if ok), "global")
            if not offers[KINDS.index(self.kind)]:
                raise LammpsError(f"fix ave/histo input kind is not {self.kind}")
        if self.kind is None:
            self.kind = "global"
        if self.kind == "peratom" and self.mode == "scalar":
            raise LammpsError("fix ave/histo cannot process per-atom values in scalar mode")
        if self.kind == "local" and self.mode == "scalar":
            raise LammpsError("fix ave/histo cannot process local values in scalar mode")

    def _check(self, word: str, value: Value) -> None:
        source = self._source(value)
        what = {"c": "compute", "f": "fix"}.get(value.kind)
        index = value.index
        if source is None:
            variables = self.lmp.variables
            if self.kind == "global" and self.mode == "vector":
                raise LammpsError(
                    f"fix ave/histo variable {value.id} is not vector-style variable")
            if self.kind == "global" and not variables.is_equal_style(value.id):
                raise LammpsError(
                    f"fix ave/histo variable {value.id} is not equal-style variable")
            return
        prefix = f"fix ave/histo {what} {value.id}"
        if self.kind == "global" and self.mode == "scalar":
            if index and index > source.size_vector:
                raise LammpsError(f"{prefix} vector is accessed out-of-range")
        elif self.kind == "global":
            if index and not source.array_flag:
                raise LammpsError(f"{prefix} does not calculate a global array")
            if index and index > source.size_array_cols:
                raise LammpsError(f"{prefix} array is accessed out-of-range")
        else:
            if self.kind == "peratom":
                check_columns(source.size_peratom_cols, index, prefix, "per-atom")
            else:
                check_columns(source.size_local_cols, index, prefix, "local")
        if value.kind == "f" and self.nevery % getattr(source, "global_freq", 1):
            raise LammpsError(f"Fix {value.id} for fix ave/histo not computed at compatible "
                              "time")

    # -- output -------------------------------------------------------------------------------
    def _write_header(self) -> None:
        if self.file is None:
            return
        lines = [self.titles[0] or f"# Histogrammed data for fix {self.id}",
                 self.titles[1] or "# TimeStep Number-of-bins Total-counts Missing-counts "
                                   "Min-value Max-value",
                 self.titles[2] or "# Bin Coord Count Count/Total"]
        self.file.write("\n".join(lines) + "\n")
        self.file.flush()
        self.filepos = self.file.tell()

    def _write(self, step: int) -> None:
        if self.file is None:
            return
        if self.overwrite:
            self.file.seek(self.filepos)
        s = self.stats_total
        text = [f"{step} {self.nbins} {fmt(s[0])} {fmt(s[1])} {fmt(s[2])} {fmt(s[3])}\n"]
        for i in range(self.nbins):
            count = self.bin_total[i] if s[0] != 0.0 else 0.0
            fraction = self.bin_total[i] / s[0] if s[0] != 0.0 else 0.0
            text.append(printf("%d %g %g %g", i + 1, self.coord[i], count, fraction) + "\n")
        self.file.write("".join(text))
        self.file.flush()
        if self.overwrite:
            self.file.truncate()

    # -- sampling -----------------------------------------------------------------------------
    def _bin_values(self, values: np.ndarray) -> None:
        """bin_one for each value: min/max over all, then the bin or the missing count."""
        if not len(values):
            return
        stats = self.stats
        stats[2] = min(stats[2], float(values.min()))
        stats[3] = max(stats[3], float(values.max()))
        below = values < self.lo
        above = values > self.hi
        inside = ~below & ~above
        if self.beyond == "ignore":
            stats[1] += float(np.count_nonzero(below) + np.count_nonzero(above))
            counted = np.count_nonzero(inside)
        else:
            self.bin[0] += float(np.count_nonzero(below))
            self.bin[-1] += float(np.count_nonzero(above))
            counted = np.count_nonzero(below) + np.count_nonzero(above) \
                + np.count_nonzero(inside)
        ibin = ((values[inside] - self.lo) * self.bininv).astype(np.int64)
        ibin = np.minimum(ibin, self.nbins - 1)
        if self.beyond == "extra":
            ibin += 1
        np.add.at(self.bin, ibin, 1.0)
        stats[0] += float(counted)

    def _group_rows(self) -> np.ndarray:
        a = self.system.atoms
        return (a.mask[:a.n] & self.groupbit) != 0

    def _sample(self, word: str, value: Value | None) -> np.ndarray:
        system = self.system
        a = system.atoms
        if value is None:
            return atom_attribute(a, word)[self._group_rows()]
        source = self._source(value)
        index = value.index
        if source is None:
            if self.kind == "peratom":
                data = self.lmp.variables.compute_atom(value.id, self.groupbit)
                return np.asarray(data, dtype=np.float64)[: a.n][self._group_rows()]
            return np.array([self.lmp.variables.evaluate(value.id)])
        if self.kind == "global" and self.mode == "scalar":
            if value.kind == "c":
                return np.array([source.compute_scalar() if index == 0
                                 else source.compute_vector()[index - 1]], dtype=np.float64)
            return np.array([source.compute_scalar() if index == 0
                             else source.compute_vector(index - 1)])
        if self.kind == "global":
            if value.kind == "c":
                data = source.compute_vector() if index == 0 else \
                    source.compute_array()[:, index - 1]
                return np.asarray(data, dtype=np.float64)
            rows = source.size_vector if index == 0 else source.size_array_rows
            return np.array([source.compute_vector(i) if index == 0
                             else source.compute_array(i, index - 1) for i in range(rows)])
        data = np.asarray(source.compute_peratom() if self.kind == "peratom"
                          else source.compute_local(), dtype=np.float64)
        column = data[:, index - 1] if index else data
        if self.kind == "peratom":
            return column[: a.n][self._group_rows()]
        return column

    def end_of_step(self) -> None:
        step = self.system.ntimestep
        if step != self.nvalid:
            return
        if self.irepeat == 0:
            self.stats[:] = (0.0, 0.0, BIG, -BIG)
            self.bin[:] = 0.0
        virial_steps.clearstep_compute(self.system)   # the values may invoke computes
        for word, value in zip(self.words, self.values):
            self._bin_values(self._sample(word, value))
        epoch_done = self.sampled(step)
        virial_steps.addstep_compute(self.system, self.nvalid)
        if not epoch_done:
            return
        if step >= self.startstep:
            self._combine()
        self._write(step)

    def _combine(self) -> None:
        stats, total = self.stats, self.stats_total
        if self.ave == "one":
            total[:] = stats
            self.bin_total[:] = self.bin
        elif self.ave == "running":
            total[0] += stats[0]
            total[1] += stats[1]
            total[2] = min(total[2], stats[2])
            total[3] = max(total[3], stats[3])
            self.bin_total += self.bin
        else:
            k = self.iwindow
            for c in (0, 1):
                total[c] += stats[c]
                if self.window_limit:
                    total[c] -= self.stats_list[k, c]
                self.stats_list[k, c] = stats[c]
            self.stats_list[k, 2:] = stats[2:]
            used = self.nwindow if self.window_limit else k + 1
            total[2] = self.stats_list[:used, 2].min()
            total[3] = self.stats_list[:used, 3].max()
            self.bin_total += self.bin
            if self.window_limit:
                self.bin_total -= self.bin_list[k]
            self.bin_list[k] = self.bin
            self.iwindow += 1
            if self.iwindow == self.nwindow:
                self.iwindow = 0
                self.window_limit = True

    def compute_vector(self, i: int) -> float:
        return float(self.stats_total[i])

    def compute_array(self, i: int, j: int) -> float:
        if j == 0:
            return float(self.coord[i])
        if j == 1:
            return float(self.bin_total[i])
        if self.stats_total[0] != 0.0:
            return float(self.bin_total[i] / self.stats_total[0])
        return 0.0
