"""Screen and log file, as LAMMPS writes them: most text goes to both; echoed commands go to
the log only by default; some text goes to one of them only."""

from __future__ import annotations

import sys
from typing import TextIO


class Output:
    def __init__(self, screen: TextIO | None = sys.stdout, log: TextIO | None = None):
        self.screen = screen
        self.log = log
        self.where = None   # the deck location of the command being executed (for warnings)
        # Error's warning count and limit (thermo_modify warn): past maxwarn warnings are
        # suppressed; allwarn is the count thermo last saw
        self.numwarn = 0
        self.maxwarn = 100
        self.allwarn = 0

    def open_log(self, path: str | None, append: bool = False) -> None:
        """log FILE [append]: close the current log file, open another (None: no log).
        Raises OSError if the file cannot be opened (the log command reports it)."""
        if self.log is not None:
            self.log.close()
            self.log = None
        if path:
            self.log = open(path, "a" if append else "w")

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
        self.numwarn += 1
        if self.maxwarn != 0 and (self.numwarn > self.maxwarn or self.allwarn > self.maxwarn
                                  or self.maxwarn < 0):
            return
        loc = f" ({self.where})" if self.where is not None else ""
        self.message(f"WARNING: {text}{loc}")

    def flush(self) -> None:
        for stream in (self.screen, self.log):
            if stream is not None:
                try:
                    stream.flush()
                except (OSError, ValueError):   # a closed pipe or file: nothing more to save
                    pass

    def close(self) -> None:
        """Flush both; close the log file and a screen file (not the terminal)."""
        self.flush()
        if self.log is not None:
            self.log.close()
            self.log = None
        if self.screen is not None and self.screen not in (sys.stdout, sys.stderr):
            self.screen.close()
            self.screen = None
