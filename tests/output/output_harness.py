"""Differential helpers for the output tests: the same deck run by LAMMPS (``lmp``) and by
pylmp (``python -m pylmp``), the pieces of their output compared as text, and the error a
deck ends with in each engine (pylmp's in-process, LAMMPS's from a real run)."""

from __future__ import annotations

import os
import re
from pathlib import Path

from shared_harness import run_deck, strip_location

from pylmp.compare.engines import run_lammps
from pylmp.compare.library import lammps_class
from pylmp.compare.testing import run_both

# a small granular scene both engines build identically (random positions from the same seed)
SCENE = """\
units lj
atom_style sphere
boundary p p fm
newton off
comm_modify vel yes
region reg block 0 6 0 6 0 6 units box
create_box 2 reg
create_atoms 1 random 60 12345 NULL overlap 0.9
create_atoms 2 random 30 54321 NULL overlap 0.9
set type 2 diameter 0.8
group big type 1
group small type 2
velocity all create 1.5 4928 loop geom
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
timestep 0.001
fix 1 all nve/sphere
fix 2 all gravity 1.0 vector 0 0 -1
fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 6.0
"""


def both(tmp_path: Path, deck: str):
    """(LAMMPS run, pylmp run) of one deck, each in its own directory; both must succeed."""
    return run_both(deck, tmp_path, extra=["-log", "none"])


_TABLE_START = re.compile(r"^(\s*Step\s|---$|------------ Step)")
_MULTI_CPU = re.compile(r"CPU = +\S+ \(sec\)")


def thermo_blocks(text: str) -> list[list[str]]:
    """Every thermo table as printed: the lines from its header (or first multi/yaml line)
    up to the run's 'Loop time' line; the CPU seconds of thermo_style multi are masked and
    warnings lose their location (LAMMPS names its source file, pylmp the deck line)."""
    blocks: list[list[str]] = []
    current: list[str] | None = None
    for line in text.splitlines():
        if current is None and _TABLE_START.match(line):
            current = []
        if current is not None:
            if line.startswith("Loop time"):
                blocks.append(current)
                current = None
            elif line.startswith(("WARNING", "For more information see")):
                current.append(re.sub(r" \([^()]*\)$", "", line))
            else:
                current.append(_MULTI_CPU.sub("CPU = # (sec)", line))
    return blocks


_NUMBER = re.compile(r"[-+]?\d+(\.\d*)?([eE][-+]?\d+)?")
# the lines that report pylmp's own timings and memory: their numbers are masked
_TIMED = re.compile(r"^(Loop time|Performance|\d+\.\d% CPU|Pair |Neigh |Comm |Output |"
                    r"Modify |Other |Per MPI rank)")


def summary_lines(text: str) -> list[str]:
    """The run setup and summary lines (banner, memory, loop time, performance, CPU,
    timing breakdown, statistics); in the lines reporting timings and memory the numbers
    are masked and the spacing collapsed."""
    out = []
    keep = False
    for line in text.splitlines():
        if line.startswith("Setting up Verlet run") or line.startswith("Loop time"):
            keep = True
        if _TABLE_START.match(line):
            keep = False
        if keep:
            if _TIMED.match(line):
                # the unit prefix of the atom-step rate follows the speed
                line = re.sub(r"[kMG]?atom-step/s", "atom-step/s", _NUMBER.sub("#", line))
                line = " ".join(line.split())   # widths follow the masked numbers
            out.append(line)
        if line.startswith("Dangerous builds"):
            keep = False
    return out


def _lammps_library():
    """LAMMPS's own library (the liblammps.so behind ``lmp``): a deck runs in it in
    milliseconds instead of a process start. None if it cannot be loaded here."""
    try:
        return lammps_class()
    except Exception:   # no mpich wheel or no library: run the lmp executable instead
        return None


def lammps_messages(tmp_path: Path, deck: str) -> list[str]:
    """The ERROR and WARNING lines LAMMPS prints for a deck, without its source locations."""
    workdir = tmp_path / "lammps_error"
    workdir.mkdir(parents=True, exist_ok=True)
    library = _lammps_library()
    if library is None:
        result = run_lammps(deck, workdir, extra=["-log", "none"])
        lines = (result.stdout + result.stderr).splitlines()
        return [strip_location(line) for line in lines if line.startswith(("ERROR", "WARNING"))]
    screen = workdir / "screen.txt"
    here = os.getcwd()
    os.chdir(workdir)
    error = []
    try:
        lmp = library(cmdargs=["-screen", str(screen), "-log", "none", "-nocite"])
        try:
            lmp.commands_string(deck)
        except Exception as exc:
            text = str(exc).split("\nLast input line:")[0]
            error = [strip_location(text)]
        finally:
            lmp.close()
    finally:
        os.chdir(here)
    return _warnings(screen.read_text(), strip_location) + error


def _warnings(text: str, strip) -> list[str]:
    """WARNING lines, each with the 'For more information' line LAMMPS may add to it."""
    out: list[str] = []
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if not line.startswith("WARNING"):
            continue
        if i + 1 < len(lines) and lines[i + 1].startswith("For more information see"):
            line = line + "\n" + lines[i + 1]
        out.append(strip(line))
    return out


def pylmp_messages(tmp_path: Path, deck: str) -> list[str]:
    """The same lines from pylmp run in-process (without deck locations)."""
    ran = run_deck(deck, tmp_path / "pylmp_error")
    error = [] if ran.error is None else ["ERROR: " + ran.error]
    return _warnings(ran.screen, strip_location) + error
