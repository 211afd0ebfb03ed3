"""When the fix ave/* styles sample (FixAveAtom, FixAveChunk, FixAveHisto, FixAveTime:
nextvalid(), init, end_of_step): every Nevery steps, Nrepeat samples ending on each multiple
of Nfreq at or after ``start``; and the keywords fix ave/time and fix ave/histo share."""

from __future__ import annotations

import re

from ...arguments import Words
from ...errors import LammpsError
from ...hooks import END_OF_STEP
from ..base import Fix


def next_valid(step: int, nevery: int, nrepeat: int, nfreq: int, startstep: int = 0) -> int:
    """The first step of the Nrepeat samples (Nevery apart) that end on the next multiple of
    Nfreq at or after ``startstep``: this step itself when it is such a multiple and Nrepeat
    is 1."""
    nvalid = (step // nfreq) * nfreq + nfreq
    while nvalid < startstep:
        nvalid += nfreq
    if nvalid - nfreq == step and nrepeat == 1:
        nvalid = step
    else:
        nvalid -= (nrepeat - 1) * nevery
    if nvalid < step:
        nvalid += nfreq
    return nvalid


class SamplingFix(Fix):
    """A fix ave/* style's schedule: ``nvalid`` is the next step to sample, ``irepeat`` how
    many samples of the current Nfreq epoch are taken; end_of_step samples on nvalid only
    (and at setup, if setup falls on it)."""

    hooks = (END_OF_STEP,)
    startstep = 0

    def next_valid(self) -> int:
        return next_valid(self.system.ntimestep, self.nevery, self.nrepeat, self.nfreq,
                          self.startstep)

    def reschedule(self) -> bool:
        """Run init: a schedule left behind (the run starts past nvalid) starts again at the
        next valid step; True if it did."""
        if self.nvalid >= self.system.ntimestep:
            return False
        self.irepeat = 0
        self.nvalid = self.next_valid()
        return True

    def sampled(self, step: int) -> bool:
        """After the sample of ``step``: the next step to sample; True when this sample was
        the last of its epoch (the averages are due)."""
        self.irepeat += 1
        if self.irepeat < self.nrepeat:
            self.nvalid += self.nevery
            return False
        self.irepeat = 0
        self.nvalid = step + self.nfreq - (self.nrepeat - 1) * self.nevery
        return True

    def setup(self) -> None:
        self.end_of_step()

    def due_checked(self) -> bool:
        """This step is the next sample's (the fixes keeping nvalid_last, after LAMMPS's
        check that the timestep was not reset past or before the schedule)."""
        step = self.system.ntimestep
        if step < self.nvalid_last or step > self.nvalid:
            raise LammpsError(f"Invalid timestep reset for fix {self.style_name}")
        if step != self.nvalid:
            return False
        self.nvalid_last = self.nvalid
        return True

    def read_schedule(self, words: Words) -> list[str]:
        """Nevery Nrepeat Nfreq and the value words after them (c_, f_, v_), as the global
        fix ave/* styles read them."""
        words.need(4)
        self.nevery, self.nrepeat, self.nfreq = words.int(), words.int(), words.int()
        self.global_freq = self.nfreq
        value_words = []
        while words and re.match(r"^[cfv]_", words.peek()):
            value_words.append(words.word())
        return value_words


class GlobalAveragingFix(SamplingFix):
    """What fix ave/time and fix ave/histo share besides the schedule: the keywords file,
    ave, start, mode, overwrite, title1-3 and the checks of Nevery/Nrepeat/Nfreq, with the
    messages that differ between the two named by each style."""

    unknown_ave = "Unknown fix ave/time ave keyword {word}"
    unknown_mode = "Unknown fix ave/time mode {word}"
    overwrite_needs_running = "Fix ave/time overwrite keyword requires ave running setting"
    title_keyword = "fix ave/time title{line}"

    def keyword_table(self) -> dict:
        """The option functions of the shared keywords, for pylmp.arguments.options."""
        return {"file": self._file, "ave": self._ave, "start": self._start,
                "mode": self._mode, "overwrite": self._overwrite, "title1": self._title(0),
                "title2": self._title(1), "title3": self._title(2)}

    def _file(self, words: Words) -> None:
        what = f"fix {self.style_name}"
        path = words.word(f"{what} file")
        if self.file is not None:
            self.file.close()
        try:
            self.file = open(path, "w")
        except OSError as err:
            raise LammpsError(f"Cannot open {what} file {path}: {err.strerror}") from None

    def _ave(self, words: Words) -> None:
        what = f"fix {self.style_name}"
        self.ave = words.choice(("one", "running", "window"), self.unknown_ave, f"{what} ave")
        if self.ave == "window":
            self.nwindow = words.int(f"{what} ave window")
            if self.nwindow <= 0:
                raise LammpsError(
                    f"Illegal {what} ave window argument {self.nwindow}; must be > 0")

    def _start(self, words: Words) -> None:
        self.startstep = words.int(f"fix {self.style_name} start")

    def _mode(self, words: Words) -> None:
        self.mode = words.choice(("scalar", "vector"), self.unknown_mode,
                                 f"fix {self.style_name} mode")

    def _overwrite(self, words: Words) -> None:
        self.overwrite = True

    def _title(self, line: int):
        def title(words: Words) -> None:
            self.titles[line] = words.word(self.title_keyword.format(line=line + 1))
        return title

    def check_frequencies(self) -> None:
        what = f"fix {self.style_name}"
        for name in ("nevery", "nrepeat", "nfreq"):
            if getattr(self, name) <= 0:
                raise LammpsError(f"Illegal {what} {name} value: {getattr(self, name)}")
        if self.nfreq % self.nevery or self.nrepeat * self.nevery > self.nfreq:
            raise LammpsError(f"Inconsistent {what} nevery/nrepeat/nfreq values")
        if self.ave != "running" and self.overwrite:
            raise LammpsError(self.overwrite_needs_running)
