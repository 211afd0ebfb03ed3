"""Running script decks in real LAMMPS (subprocess) and in pylmp (in-process, for speed) and
reducing what they print to the lines that must agree."""

from __future__ import annotations

import contextlib
import io
import os
import re
import shutil
from dataclasses import dataclass
from pathlib import Path

from shared_harness import strip_location

from pylmp.cli import main
from pylmp.compare.engines import run_lammps

DECKS = Path(__file__).resolve().parents[1] / "decks" / "script"

# lines that differ by design: the engines' banners, LAMMPS's OpenMP notes, the wall time
_BANNER = re.compile(r"^(LAMMPS \(|pylmp \d|OMP_NUM_THREADS|  using \d+ OpenMP|Total wall time)")


@dataclass
class Run:
    stdout: str
    log: str
    returncode: int
    workdir: Path


def printed(text: str) -> list[str]:
    """What a deck printed, without banners; error reports reduced to their ERROR line."""
    lines = []
    for line in text.splitlines():
        if _BANNER.match(line):
            continue
        if line.startswith(("Last input line:", "Last command:", "For more information see")):
            continue
        if line.startswith(("ERROR", "WARNING")):
            line = error_message(line)
        elif line.startswith(" ") and lines and lines[-1].startswith("ERROR"):
            continue   # LAMMPS's caret line under "Last input line"
        lines.append(line)
    return lines


def error_message(line: str) -> str:
    """An ERROR or WARNING line without the place it names (LAMMPS's source, pylmp's deck)."""
    return strip_location(line.replace("ERROR on proc 0:", "ERROR:"))


def error_lines(text: str) -> list[str]:
    return [line for line in printed(text) if line.startswith("ERROR")]


def _stage(deck: str, workdir: Path, files) -> Path:
    workdir.mkdir(parents=True, exist_ok=True)
    for f in files:
        shutil.copy(DECKS / f, workdir / Path(f).name)
    source = DECKS / deck
    if source.exists():
        target = workdir / source.name
        shutil.copy(source, target)
    else:
        target = workdir / "in.deck"
        target.write_text(deck)
    return target


def _var_args(variables) -> list[str]:
    args: list[str] = []
    for name, value in (variables or {}).items():
        values = value if isinstance(value, (list, tuple)) else [value]
        args += ["-var", name, *map(str, values)]
    return args


def run_pylmp(deck: str, workdir: Path, variables=None, files=(), extra=()) -> Run:
    """pylmp's main() in-process, in ``workdir``, with stdout captured."""
    target = _stage(deck, workdir, files)
    buffer = io.StringIO()
    cwd = os.getcwd()
    os.chdir(workdir)
    try:
        with contextlib.redirect_stdout(buffer):
            status = main(["-in", target.name, *_var_args(variables), *extra])
    finally:
        os.chdir(cwd)
    log = workdir / "log.lammps"
    return Run(buffer.getvalue(), log.read_text() if log.exists() else "", status, workdir)


def run_reference(deck: str, workdir: Path, variables=None, files=(), extra=()) -> Run:
    """Real LAMMPS (``lmp``) in ``workdir``."""
    source = DECKS / deck
    ran = run_lammps(source if source.exists() else deck, workdir, variables=variables,
                     files=[DECKS / f for f in files], extra=extra, timeout=120)
    return Run(ran.stdout, ran.log, ran.returncode, Path(workdir))
