"""Screen and log file, as LAMMPS writes them: most text goes to both; some to one only."""

from __future__ import annotations

import sys
from typing import TextIO


class Output:
    def __init__(self, screen: TextIO | None = sys.stdout, log: TextIO | None = None):
        self.screen = screen
        self.log = log
        self.where = None   # the deck location of the command being executed (for warnings)

    def open_log(self, path: str | None, append: bool = False) -> None:
        """log FILE [append]: close the current log file, open another (None: no log)."""
        if self.log is not None:
            self.log.close()
        self.log = open(path, "a" if append else "w") if path else None

    def message(self, text: str) -> None:
        """A line (or lines) for screen and log."""
        for stream in (self.screen, self.log):
            if stream is not None:
                stream.write(text + "\n")

    def screen_only(self, text: str) -> None:
        if self.screen is not None:
            self.screen.write(text + "\n")

    def log_only(self, text: str) -> None:
        if self.log is not None:
            self.log.write(text + "\n")

    def warning(self, text: str) -> None:
        loc = f" ({self.where})" if self.where is not None else ""
        self.message(f"WARNING: {text}{loc}")

    def flush(self) -> None:
        for stream in (self.screen, self.log):
            if stream is not None:
                stream.flush()

    def close(self) -> None:
        self.flush()
        if self.log is not None:
            self.log.close()
            self.log = None
