"""Run one deck in real LAMMPS (the ``lmp`` of the lammps PyPI package) or in pylmp, each in
its own scratch directory, and read back what it printed."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path


@dataclass
class EngineRun:
    engine: str
    returncode: int
    stdout: str
    stderr: str
    log: str
    workdir: Path

    def thermo(self) -> list[dict[str, str]]:
        return thermo_tables(self.log or self.stdout)


def lmp_executable() -> str:
    exe = shutil.which("lmp")
    if exe is None:
        raise RuntimeError("no lmp executable: pip install 'lammps[mpi]'")
    return exe


def _prepare(deck: str | Path, workdir: Path, files=()) -> Path:
    workdir.mkdir(parents=True, exist_ok=True)
    deck_path = Path(deck)
    if "\n" in str(deck) or not deck_path.exists():
        target = workdir / "in.deck"
        target.write_text(str(deck))
    else:
        target = workdir / deck_path.name
        shutil.copy(deck_path, target)
    for f in files:
        shutil.copy(f, workdir / Path(f).name)
    return target


def pylmp_env() -> dict:
    """The environment for a pylmp subprocess: the same pylmp this process imported (a source
    checkout or an installed copy), one OpenMP thread like the serial LAMMPS it is compared to."""
    import pylmp

    root = str(Path(pylmp.__file__).resolve().parent.parent)
    path = os.environ.get("PYTHONPATH")
    return dict(os.environ, OMP_NUM_THREADS="1",
                PYTHONPATH=root + (os.pathsep + path if path else ""))


def _run(engine: str, argv: list[str], workdir: Path, timeout: float) -> EngineRun:
    env = pylmp_env()
    proc = subprocess.run(argv, cwd=workdir, capture_output=True, text=True, timeout=timeout,
                          env=env, stdin=subprocess.DEVNULL)
    log_path = workdir / "log.lammps"
    log = log_path.read_text() if log_path.exists() else ""
    return EngineRun(engine, proc.returncode, proc.stdout, proc.stderr, log, workdir)


def _var_args(variables: dict | None) -> list[str]:
    args: list[str] = []
    for name, value in (variables or {}).items():
        args += ["-var", name] + ([str(v) for v in value] if isinstance(value, (list, tuple))
                                  else [str(value)])
    return args


def run_lammps(deck, workdir, variables=None, files=(), extra=(), timeout=600.0) -> EngineRun:
    target = _prepare(deck, Path(workdir), files)
    argv = [lmp_executable(), "-in", target.name, *_var_args(variables), *extra]
    return _run("lammps", argv, Path(workdir), timeout)


def run_pylmp(deck, workdir, variables=None, files=(), extra=(), timeout=600.0) -> EngineRun:
    target = _prepare(deck, Path(workdir), files)
    argv = [sys.executable, "-m", "pylmp", "-in", target.name, *_var_args(variables), *extra]
    return _run("pylmp", argv, Path(workdir), timeout)


_HEADER = re.compile(r"^\s*Step\s")


def thermo_tables(text: str) -> list[dict[str, str]]:
    """Every thermo row LAMMPS printed (thermo_style one/custom/multi-free tables), as the
    printed strings keyed by column name; rows of all runs in order."""
    rows: list[dict[str, str]] = []
    columns: list[str] | None = None
    for line in text.splitlines():
        if _HEADER.match(line):
            columns = line.split()
            continue
        if columns is None:
            continue
        words = line.split()
        if len(words) == len(columns) and re.match(r"^-?\d+$", words[0]):
            rows.append(dict(zip(columns, words)))
        elif line.startswith("Loop time") or line.startswith("ERROR"):
            columns = None
    return rows
