"""The interpreter (LAMMPS's Input class): reads commands from scripts, substitutes variables
when a line executes, splits it into words and dispatches the command through the registry.
It owns the System, the variables and the screen/log output.

A command runs as LAMMPS runs it (src/input.cpp): the line is echoed (``echo``), its comment
is stripped, variables are substituted (except while ``jump`` is skipping to a label) and its
first word names the command; while skipping to a label only ``label`` commands execute."""

from __future__ import annotations

import sys
import time
from contextlib import contextmanager

from .errors import LammpsError, QuitSignal, Where
from .output.log import Output
from .registry import lookup_command
from .script.parser import split_words
from .script.reader import Source
from .script.substitution import Substituter, ascii_equivalents, strip_comment
from .script.variables import Variables
from .system import System

MAX_NESTING = 16   # nested include files (LAMMPS grows its stack; this catches runaway recursion)


@contextmanager
def _located(where: Where | None, doing: str):
    """Errors raised inside name the deck line; any other exception (a pylmp bug, or Python's
    recursion limit) still ends as an ERROR naming the line, never as a traceback."""
    try:
        yield
    except LammpsError as err:
        raise err.located(where)
    except QuitSignal:
        raise
    except RecursionError:
        raise LammpsError("Too many nested levels of input scripts, variables or formula "
                          "parentheses", where) from None
    except Exception as exc:
        raise LammpsError(f"Internal error in {doing}: {type(exc).__name__}: {exc}",
                          where) from exc


class Interpreter:
    def __init__(self, output: Output | None = None, allow_shell: bool = False):
        self.out = output if output is not None else Output(screen=sys.stdout)
        self.allow_shell = allow_shell
        self.start_time = time.perf_counter()
        self.variables = Variables(self)
        self._substituter = Substituter(self.variables.retrieve, self.variables.compute_equal)
        self.echo_screen = False
        self.echo_log = True
        self.sources: list[Source] = []
        self.label_active = False
        self.label: str | None = None
        self.label_where: Where | None = None
        self.jump_skip = False
        self.where: Where | None = None
        self.interrupted = False
        self.warned_non_ascii = False
        self.system = System()
        self._output_schedule = None
        self.clear()

    # -- the lammps-module-like entry points ------------------------------------------------
    def file(self, path: str | None = None) -> None:
        """Run a whole script (stdin if ``path`` is None)."""
        self.read(Source.stdin() if path is None else Source.open(path))

    def command(self, line: str) -> None:
        """One command, as LAMMPS's one(): echoed, substituted, executed."""
        self.one(line, Where("command", 1, line))

    def commands_string(self, text: str) -> None:
        """Several commands in one string, read like a script (continuations, triple quotes,
        labels and jumps within the string)."""
        self.read(Source.text("string", text))

    def commands_list(self, lines) -> None:
        self.commands_string("\n".join(lines))

    def evaluate(self, formula: str) -> float:
        """The value of an equal-style formula, as $(formula) computes it."""
        return self.variables.compute_equal(formula)

    # -- reading ----------------------------------------------------------------------------
    def read(self, source: Source) -> None:
        """Execute every command of ``source`` (Input::file())."""
        if len(self.sources) >= MAX_NESTING:
            source.close()
            raise LammpsError("Too many nested levels of input scripts")
        self.sources.append(source)
        try:
            while True:
                item = source.next_command()
                if item is None:
                    if self.label_active:
                        raise LammpsError("Label wasn't found in input script",
                                          self.label_where)
                    return
                lineno, line = item
                self.one(line, Where(source.name, lineno, line.rstrip()))
                if self.interrupted:
                    self.check_interrupt()
        finally:
            self.sources.pop()
            source.close()

    def one(self, line: str, where: Where) -> None:
        """Echo, parse and execute one command line."""
        if not self.label_active:
            self.echo(line)
        with _located(where, "reading the command"):
            words = self.parse(line, where)
        if not words:
            return
        if self.label_active and words[0] != "label":
            return
        self.execute(words, where)

    def parse(self, line: str, where: Where | None = None) -> list[str]:
        """Comment stripped, variables substituted (unless skipping to a label), words."""
        if not line.isascii():
            line = ascii_equivalents(line)
            if not self.warned_non_ascii:   # LAMMPS warns once
                self.warned_non_ascii = True
                at = f" ({where})" if where is not None else ""
                self.out.message("WARNING: Detected non-ASCII characters in input. Will try to "
                                 f"continue by replacing with ASCII equivalents where known.{at}")
        text = strip_comment(line)
        if not self.label_active and "$" in text:
            text = self.substitute(text, echo=True)
        return split_words(text)

    def substitute(self, text: str, echo: bool = False) -> str:
        """Replace $x, ${name}, $(formula) outside quotes; ``echo`` shows each step as
        LAMMPS does for command lines and string-variable definitions."""
        return self._substituter(text, self.echo if echo and not self.label_active else None)

    def echo(self, text: str) -> None:
        if self.echo_screen:
            self.out.screen_only(text)
        if self.echo_log:
            self.out.log_only(text)

    def execute(self, words: list[str], where: Where | None) -> None:
        outer = self.where   # a command run by another (if, partition) returns to it
        self.where = self.out.where = where
        try:
            with _located(where, f"command {words[0]}"):
                lookup_command(words[0], words)(self, words[1:])
        finally:
            self.where = self.out.where = outer

    # -- state --------------------------------------------------------------------------------
    def clear(self) -> None:
        """A fresh System (the clear command); variables and the output survive it."""
        self.release()
        self.system = System()
        self._neighbor = None
        self._output_schedule = None

    def release(self) -> None:
        """Every fix lets go of what it holds (its files get their last lines) and every dump
        closes its file, as LAMMPS's destructors do at clear and at exit."""
        for fix in self.system.fixes:
            fix.unfix()
        if self._output_schedule is not None:
            for dump in self._output_schedule.dumps:
                dump.close()

    @property
    def neighbor(self):
        """The neighbor-list engine, built on first use (it brings in the numba kernels)."""
        if self._neighbor is None:
            from .neighbor import Neighbor

            self._neighbor = Neighbor(self)
        return self._neighbor

    @property
    def schedule(self):
        """The thermo/dump output schedule, built on first use."""
        if self._output_schedule is None:
            from .output.schedule import OutputSchedule

            self._output_schedule = OutputSchedule(self)
        return self._output_schedule

    def check_interrupt(self) -> None:
        """Called between steps: a Ctrl-C (which sets ``interrupted``) stops the deck cleanly."""
        if self.interrupted:
            self.interrupted = False
            raise QuitSignal(1, "Received interrupt (Ctrl-C): stopping")
