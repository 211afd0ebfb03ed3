"""The interpreter: reads deck lines, substitutes variables when a line executes, parses it
into words and dispatches the command through the registry. It owns the System."""

from __future__ import annotations

import sys

from .errors import LammpsError, Where
from .output.log import Output
from .registry import lookup_command
from .system import System


class Interpreter:
    def __init__(self, output: Output | None = None, allow_shell: bool = False):
        self.out = output if output is not None else Output(screen=sys.stdout)
        self.allow_shell = allow_shell
        self.where: Where | None = None
        self.clear()

    # -- the lammps-module-like entry points ------------------------------------------------
    def file(self, path: str) -> None:
        with open(path) as fh:
            text = fh.read()
        self._run_lines(text.splitlines(), path)

    def command(self, line: str) -> None:
        self._run_lines([line], "command")

    def commands_string(self, text: str) -> None:
        self._run_lines(text.splitlines(), "string")

    def commands_list(self, lines) -> None:
        self._run_lines(list(lines), "list")

    # -- reading and dispatch -------------------------------------------------------------------
    def _run_lines(self, lines: list[str], name: str) -> None:
        i = 0
        while i < len(lines):
            start = i
            text = lines[i]
            while text.rstrip().endswith("&") and i + 1 < len(lines):
                i += 1
                text = text.rstrip()[:-1] + " " + lines[i]
            i += 1
            words = text.split("#", 1)[0].split()
            if words:
                self.execute(words, Where(name, start + 1, text.strip()))

    def execute(self, words: list[str], where: Where) -> None:
        self.where = where
        self.out.where = where
        try:
            lookup_command(words[0])(self, words[1:])
        except LammpsError as err:
            raise err.located(where)

    def clear(self) -> None:
        """A fresh System with its neighbor engine and output schedule (the clear command)."""
        from .neighbor import Neighbor
        from .output.schedule import OutputSchedule

        self.system = System()
        self.neighbor = Neighbor(self)
        self.output = OutputSchedule(self)

    def check_interrupt(self) -> None:
        """Called between steps; a Ctrl-C handler sets a flag that this turns into a clean stop."""
