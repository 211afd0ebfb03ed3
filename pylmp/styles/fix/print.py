"""fix ID group print N|v_name string [file F | append F] [screen yes|no] [title T]
(src/fix_print.cpp, 22 Jul 2025).

Every N steps (or on the steps an equal-style variable names, each evaluation giving the next
one) the string is substituted ($x, ${x}, $(formula)) and printed to screen and log and/or a
file. The first print is at setup when the step is a multiple of N. The file gets a title line
when opened and is flushed after every line, so nothing printed is lost if the run dies.
"""

from __future__ import annotations

from ... import virial_steps
from ...arguments import Words, options
from ...errors import LammpsError
from ...hooks import END_OF_STEP
from ...registry import style
from ..base import Fix


@style("fix", "print")
class FixPrint(Fix):
    hooks = (END_OF_STEP,)
    def settings(self, args):
        words = Words(args, "fix print")
        words.need(2)
        every = words.word()
        self.variable = every[2:] if every.startswith("v_") else None
        self.nevery = 1
        if self.variable is None:
            self.nevery = Words([every], "fix print").int()
            if self.nevery <= 0:
                raise LammpsError(f"Illegal fix print nevery value {self.nevery}; must be > 0")
        self.text = words.word()
        self.screen = True
        self.title = None
        self.file = None
        self.next_print = 0
        options(words, {"file": self._file("w"), "append": self._file("a"),
                        "screen": self._screen, "title": self._title},
                "Unknown fix print keyword: {word}")
        if self.file is not None:
            self.file.write((self.title if self.title is not None
                             else f"# Fix print output for fix {self.id}") + "\n")
            self.file.flush()

    def _file(self, mode: str):
        def open_file(words: Words) -> None:
            path = words.word(f"fix print {'file' if mode == 'w' else 'append'}")
            if self.file is not None:
                self.file.close()
            try:
                self.file = open(path, mode)
            except OSError as err:
                raise LammpsError(
                    f"Cannot open fix print file {path}: {err.strerror}") from None
        return open_file

    def _screen(self, words: Words) -> None:
        self.screen = words.logical("fix print screen")

    def _title(self, words: Words) -> None:
        self.title = words.word("fix print title")

    def init(self) -> None:
        step = self.system.ntimestep
        if self.variable is not None:
            self.next_print = self._variable_step()
        elif step % self.nevery:
            self.next_print = (step // self.nevery) * self.nevery + self.nevery
        else:
            self.next_print = step
        # which computes the string's variables invoke is known once it is printed
        virial_steps.addstep_compute_all(self.system, self.next_print)

    def _variable_step(self) -> int:
        variables = self.lmp.variables
        if not variables.exists(self.variable):
            raise LammpsError(f"Variable {self.variable} for fix print timestep does not exist")
        if not variables.is_equal_style(self.variable):
            raise LammpsError(f"Variable {self.variable} for fix print timestep is invalid style")
        step = int(variables.evaluate(self.variable))   # static_cast<bigint>: toward zero
        if step <= self.system.ntimestep:
            raise LammpsError(f"Fix print timestep variable {self.variable} returned a bad "
                              f"timestep: {step}")
        return step

    def setup(self) -> None:
        self.end_of_step()

    def end_of_step(self) -> None:
        step = self.system.ntimestep
        if step != self.next_print:
            return
        virial_steps.clearstep_compute(self.system)   # the variables may invoke computes
        line = self.lmp.substitute(self.text)
        if self.variable is not None:
            self.next_print = self._variable_step()
        else:
            self.next_print = (step // self.nevery) * self.nevery + self.nevery
        virial_steps.addstep_compute(self.system, self.next_print)
        if self.screen:
            self.lmp.out.message(line)
        if self.file is not None:
            self.file.write(line + "\n")
            self.file.flush()

    def unfix(self) -> None:
        if self.file is not None:
            self.file.close()
            self.file = None
