"""Reading an input script into commands (src/input.cpp file()): one command per line; a line
whose last printable character is '&' continues on the next line (the '&' and the line break
are removed); an odd number of triple quotes keeps reading, joining the lines with a newline
after their trailing white-space is removed (so blank lines inside triple quotes vanish, as
in LAMMPS). A last line without a newline is taken as it stands."""

from __future__ import annotations

import sys
from typing import TextIO

from ..errors import LammpsError

WHITE = " \t\n\v\f\r"


class Source:
    """An open input script: a file (which ``jump`` can rewind or replace), a string of
    commands, or stdin."""

    def __init__(self, name: str, handle: TextIO):
        self.name = name
        self.handle = handle
        self.lineno = 0

    @classmethod
    def open(cls, path: str) -> "Source":
        try:
            handle = open(path, encoding="utf-8", errors="replace", newline="")
        except OSError as err:
            raise LammpsError(f"Cannot open input script {path}: {err.strerror}") from None
        return cls(path, handle)

    @classmethod
    def stdin(cls) -> "Source":
        return cls("stdin", sys.stdin)

    @classmethod
    def text(cls, name: str, text: str) -> "Source":
        import io

        return cls(name, io.StringIO(text))

    def next_command(self) -> tuple[int, str] | None:
        """(line number of its first line, text) of the next command, None at the end."""
        buf = ""
        first = 0
        while True:
            raw = self.handle.readline()
            if raw == "":
                return (first, buf) if first else None
            self.lineno += 1
            if not first:
                first = self.lineno
            buf += raw
            if not raw.endswith("\n"):
                continue
            stripped = buf.rstrip(WHITE)
            if stripped.endswith("&"):
                buf = stripped[:-1]
                continue
            if stripped.count('"""') % 2:
                buf = stripped + "\n"
                continue
            return first, stripped

    def rewind(self) -> None:
        """jump SELF. Input piped to stdin cannot be rewound; as in LAMMPS (whose rewind()
        fails silently there) reading then simply goes on."""
        if self.handle.seekable():
            self.handle.seek(0)
            self.lineno = 0

    def replace(self, path: str) -> None:
        """jump FILE: continue reading from another file at this nesting level."""
        replacement = Source.open(path)
        self.close()
        self.name, self.handle = path, replacement.handle
        self.lineno = 0

    def close(self) -> None:
        if self.handle is not sys.stdin:
            self.handle.close()
