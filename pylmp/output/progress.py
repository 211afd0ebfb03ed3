"""A live progress line for long runs on an interactive terminal: step, steps/s, ETA, atoms.

It is drawn on the terminal only (standard error, when both standard output and standard error
are a terminal), cleared before any screen text is written and redrawn after, so the screen
reads as LAMMPS's would and the log file and a redirected screen never see it."""

from __future__ import annotations

import os
import shutil
import sys

# Only runs that last longer than this show a line (tqdm's delay), so short runs stay quiet.
DELAY_SECONDS = 1.0
ATOMS_EVERY = 100   # steps between updates of the atom count shown


def interactive(screen) -> bool:
    return (screen is sys.stdout and sys.stdout.isatty() and sys.stderr.isatty()
            and os.environ.get("TERM", "") != "dumb")


class _ClearingScreen:
    """The screen stream while a progress line is up: each write lifts the line first."""

    def __init__(self, stream, bar):
        self._stream = stream
        self._bar = bar

    def write(self, text: str) -> int:
        self._bar.clear()
        n = self._stream.write(text)
        self._stream.flush()
        self._bar.refresh()
        return n

    def __getattr__(self, name):
        return getattr(self._stream, name)


class Progress:
    def __init__(self, lmp, nsteps: int):
        self.out = lmp.out
        self.atoms = lmp.system.atoms
        self.bar = None
        self.count = 0
        if nsteps <= 0 or not interactive(self.out.screen):
            return
        from tqdm import tqdm

        # a terminal that reports no size (some pseudo-terminals) counts as 80 x 24; tqdm
        # would otherwise hide the line as if the window had no room for it
        size = shutil.get_terminal_size((80, 24))
        self.bar = tqdm(total=nsteps, unit="step", file=sys.stderr, leave=False,
                        delay=DELAY_SECONDS, mininterval=0.5, ncols=size.columns,
                        nrows=size.lines)
        self._screen = self.out.screen
        self.out.screen = _ClearingScreen(self._screen, self.bar)

    @property
    def active(self) -> bool:
        return self.bar is not None

    def step(self) -> None:
        self.count += 1
        if self.count % ATOMS_EVERY == 0:
            self.bar.set_postfix_str(f"{self.atoms.n} atoms", refresh=False)
        self.bar.update(1)

    def close(self) -> None:
        if self.bar is None:
            return
        self.out.screen = self._screen
        self.bar.close()
        self.bar = None
