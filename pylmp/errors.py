"""The one error type. Raised anywhere; the interpreter attaches the deck location and the
top level formats it once, as LAMMPS does: ``ERROR: message (file:line)`` + ``Last command:``."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Where:
    """A place in a deck: file name as given, 1-based line of the command's first physical line,
    and the command text as read."""

    file: str
    line: int
    text: str = ""

    def __str__(self) -> str:
        return f"{self.file}:{self.line}"


def more_info(number: int) -> str:
    """The line LAMMPS 22 Jul 2025 appends to some messages (utils::errorurl)."""
    return f"\nFor more information see https://docs.lammps.org/err{number:04d}"


class LammpsError(Exception):
    """An input or run-time error reported the LAMMPS way, never as a traceback."""

    def __init__(self, message: str, where: Where | None = None):
        super().__init__(message)
        self.message = message
        self.where = where

    def located(self, where: Where) -> "LammpsError":
        """Attach the deck location unless a deeper frame (an included file) already did."""
        if self.where is None:
            self.where = where
        return self

    def format(self) -> str:
        """The text LAMMPS prints: the ERROR line, then the last command when known."""
        if self.where is None:
            return f"ERROR: {self.message}"
        head = f"ERROR: {self.message} ({self.where})"
        if self.where.text:
            return f"{head}\nLast command: {self.where.text}"
        return head


class QuitSignal(Exception):
    """Raised by the ``quit`` command (and a Ctrl-C between steps) to end the deck cleanly."""

    def __init__(self, status: int = 0, message: str = ""):
        super().__init__(message)
        self.status = status
        self.message = message
