"""Differential harness for the setup commands: the same deck run by real LAMMPS (the library
behind ``lmp``, a fresh instance per deck, many decks in one batch process: lammps_batch.py)
and by pylmp in-process (pylmp.interpreter.Interpreter, which runs the very command handlers
``python -m pylmp`` runs). Decks write their state with ``write_data {data}``; the
harness points ``{data}`` at a file per engine and compares the files and the printed text."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from shared_harness import run_deck, strip_location

BATCH = Path(__file__).with_name("lammps_batch.py")
BANNER = ("LAMMPS (", "OMP_NUM_THREADS environment", "  using 1 OpenMP thread")


@dataclass
class Result:
    lines: list[str]          # printed lines, normalised (see normalise)
    error: str | None         # the ERROR message without its location, if the deck failed
    data: str | None          # the text of {data} if the deck wrote it
    workdir: Path
    lmp: object = None        # pylmp's interpreter after the deck (in-process runs)


def normalise(lines, errors: bool = True) -> list[str]:
    """Printed lines with what legitimately differs removed: timings, the source location
    LAMMPS and pylmp append to warnings and errors, the lines that follow an error, and (with
    ``errors`` False) the error itself, which is compared on its own."""
    out = []
    for line in lines:
        if line.startswith(("Total wall time", "Last input line", "Last command",
                            "For more information see") + BANNER) or \
                re.fullmatch(r"\s*\^+\s*", line):
            continue
        line = re.sub(r"CPU = \d+\.\d+ seconds", "CPU = <t> seconds", line)
        if line.startswith(("WARNING", "ERROR")):
            line = line.replace("ERROR on proc 0:", "ERROR:")
            line = strip_location(line)
            if line.startswith("ERROR"):
                if errors:
                    out.append(line)
                continue
        out.append(line)
    return out


def _substitute(deck: str, workdir: Path) -> str:
    return deck.replace("{data}", str(workdir / "out.data")).replace("{dir}", str(workdir))


def lammps_runs(decks: dict[str, str], root: Path, files: dict[str, str] | None = None
                ) -> dict[str, Result]:
    """Run every deck in real LAMMPS, each from its own workdir holding ``files``, all in one
    batch process (lammps_batch.py); a deck that crashes LAMMPS is reported as such."""
    entries = []
    for name, deck in decks.items():
        workdir = root / "lammps" / name
        workdir.mkdir(parents=True, exist_ok=True)
        for fname, text in (files or {}).items():
            (workdir / fname).write_text(text)
        entries.append([name, str(workdir), _substitute(deck, workdir)])
    pending = entries
    env = dict(os.environ, OMP_NUM_THREADS="1")
    while pending:
        manifest = root / "manifest.json"
        manifest.write_text(json.dumps(pending))
        subprocess.run([sys.executable, str(BATCH), str(manifest)], env=env,
                       capture_output=True, check=False)
        done = [e for e in pending if (Path(e[1]) / "done").exists()]
        if len(done) < len(pending):
            crashed = pending[len(done)]
            (Path(crashed[1]) / "error.txt").write_text("ERROR: LAMMPS crashed")
            (Path(crashed[1]) / "done").touch()
        pending = [e for e in pending if not (Path(e[1]) / "done").exists()]
    return {name: _lammps_result(Path(workdir)) for name, workdir, _ in entries}


def _lammps_result(workdir: Path) -> Result:
    screen = workdir / "screen.txt"
    lines = screen.read_text().splitlines() if screen.exists() else []
    error_file = workdir / "error.txt"
    error = None
    if error_file.exists():
        error = normalise([error_file.read_text().strip()])[0][len("ERROR: "):]
    data = workdir / "out.data"
    return Result(normalise(lines, errors=False), error,
                  data.read_text() if data.exists() else None, workdir)


def pylmp_run(deck: str, workdir: Path, files: dict[str, str] | None = None) -> Result:
    """Run the deck in pylmp in-process, from ``workdir``."""
    ran = run_deck(_substitute(deck, workdir), workdir, files)
    data = workdir / "out.data"
    return Result(normalise(ran.screen.splitlines(), errors=False), ran.error,
                  data.read_text() if data.exists() else None, workdir, ran.lmp)


def pylmp_runs(decks: dict[str, str], root: Path, files=None) -> dict[str, Result]:
    return {name: pylmp_run(deck, root / "pylmp" / name, files) for name, deck in decks.items()}


def assert_same_output(ref: Result, got: Result) -> None:
    assert got.error == ref.error, f"error: LAMMPS {ref.error!r}, pylmp {got.error!r}"
    assert got.lines == ref.lines, "\n".join(
        ["printed lines differ", "LAMMPS:"] + ref.lines + ["pylmp:"] + got.lines)


def assert_same_data(ref: Result, got: Result, rtol: float = 0.0) -> None:
    """The data files agree: text-identical (rtol 0: every double equal), or every number
    within ``rtol`` relative to the largest magnitude of its section's column."""
    assert ref.data is not None and got.data is not None, "a data file is missing"
    if rtol == 0.0:
        assert got.data == ref.data, _first_difference(ref.data, got.data)
        return
    a, b = parse_data(ref.data), parse_data(got.data)
    assert a.keys() == b.keys()
    for key in a:
        if isinstance(a[key], np.ndarray) and a[key].dtype == float:
            scale = np.maximum(np.abs(a[key]).max(axis=0), 1e-300)
            np.testing.assert_array_less(np.abs(a[key] - b[key]) / scale, rtol + 1e-300)
        else:
            assert np.array_equal(a[key], b[key]), key


def _first_difference(a: str, b: str) -> str:
    for n, (x, y) in enumerate(zip(a.splitlines(), b.splitlines()), start=1):
        if x != y:
            return f"data files differ at line {n}:\n  LAMMPS: {x}\n  pylmp:  {y}"
    return f"data files differ in length ({len(a.splitlines())} vs {len(b.splitlines())} lines)"


def parse_data(text: str) -> dict:
    """A write_data file of atom_style sphere as arrays: header lines, box, and the Atoms
    (ids/types/images as ints, diameter/density/x as floats) and Velocities columns."""
    lines = text.splitlines()
    out: dict = {"header": [ln for ln in lines[1:] if ln.endswith(("atoms", "atom types"))]}
    out["box"] = np.array([[float(w) for w in ln.split()[:2]] for ln in lines
                           if ln.endswith(("xlo xhi", "ylo yhi", "zlo zhi"))])
    for name in ("Atoms", "Velocities"):
        start = next((k for k, ln in enumerate(lines) if ln.startswith(name)), None)
        if start is None:
            continue
        rows = []
        for ln in lines[start + 2:]:
            if not ln.strip():
                break
            rows.append(ln.split())
        table = np.array(rows, dtype=object)
        if name == "Atoms":
            out["ids"] = table[:, :2].astype(int)
            out["atoms"] = table[:, 2:7].astype(float)
            out["images"] = table[:, 7:10].astype(int)
        else:
            out["vids"] = table[:, 0].astype(int)
            out["velocities"] = table[:, 1:].astype(float)
    return out
