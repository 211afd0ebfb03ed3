"""Periodic restart files during runs: the restart command and its share of Output::setup and
Output::write (src/output.cpp create_restart, setup, write)."""

from __future__ import annotations

from ..errors import LammpsError
from ..numeric import inumeric
from . import write


class RestartSchedule:
    """restart 0 | restart N file | restart N file1 file2 (toggling) [fileper/nfile N];
    N may be v_name (an equal-style variable giving the next step)."""

    def __init__(self, lmp):
        self.lmp = lmp
        self.single: tuple | None = None   # (every, variable, file)
        self.double: tuple | None = None   # (every, variable, file_a, file_b)
        self.toggle = 0
        self.next_single = self.next_double = 0
        self.next = 0
        self.last = -1

    @property
    def active(self) -> bool:
        return self.single is not None or self.double is not None

    def create(self, args: list[str]) -> None:
        from .commands import multiproc_options

        if not args:
            raise LammpsError("Illegal restart command")
        variable = args[0][2:] if args[0].startswith("v_") else None
        every = 0 if variable is not None else inumeric(args[0])
        if variable is None and every == 0:
            if len(args) != 1:
                raise LammpsError("Illegal restart command")
            self.single = self.double = None
            self.last = -1
            return
        if len(args) < 2:
            raise LammpsError("Illegal restart command")
        nfile = 1 if len(args) % 2 == 0 else 2
        files = args[1: 1 + nfile]
        if nfile == 2 and ("%" in files[0]) != ("%" in files[1]):
            raise LammpsError("Both restart files must use % or neither")
        multiproc_options(args[1 + nfile:], "%" in files[0])
        if nfile == 1:
            self.single = (every, variable, files[0])
        else:
            self.double = (every, variable, files[0], files[1])
            self.toggle = 0

    def _next(self, every: int, variable: str | None, step: int) -> int:
        from ..output import values

        if variable is None:
            return (step // every) * every + every
        if not values.variable_exists(self.lmp, variable):
            raise LammpsError("Variable name for restart does not exist")
        if not values.variable_is_equal_style(self.lmp, variable):
            raise LammpsError("Variable for restart is invalid style")
        nxt = int(values.equal_variable(self.lmp, variable))
        if nxt <= step:
            raise LammpsError("Restart variable returned a bad timestep")
        return nxt

    def setup(self, run) -> None:
        step = self.lmp.system.ntimestep
        never = run.last + 1
        self.next_single = (self._next(*self.single[:2], step) if self.single is not None
                            else never)
        self.next_double = (self._next(*self.double[:2], step) if self.double is not None
                            else never)
        self.next = min(self.next_single, self.next_double)

    def write(self, step: int) -> None:
        if self.single is not None and self.next_single == step:
            if self.last != step:
                write.write(self.lmp, self.single[2].replace("*", str(step), 1))
            self.next_single = self._next(*self.single[:2], step)
        if self.double is not None and self.next_double == step:
            if self.last != step:
                write.write(self.lmp, self.double[2 + self.toggle])
                self.toggle = 1 - self.toggle
            self.next_double = self._next(*self.double[:2], step)
        self.last = step
        run = self.lmp.system.run_state
        never = run.last + 1 if run is not None else step + 1
        if self.single is None:
            self.next_single = never
        if self.double is None:
            self.next_double = never
        self.next = min(self.next_single, self.next_double)
