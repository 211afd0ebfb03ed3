"""Where and by how much two engines' outputs differ: thermo tables, dump files, printed lines.

Pure functions over text; pylmp.compare.command runs the engines and reports."""

from __future__ import annotations

import difflib
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .engines import thermo_tables


@dataclass
class ThermoDiff:
    rows_compared: int = 0
    rows_missing: int = 0                 # rows one engine printed and the other did not
    first_step: int | None = None         # first step whose printed values differ
    first_columns: list = field(default_factory=list)
    worst: dict = field(default_factory=dict)  # column -> worst relative difference
    worst_step: dict = field(default_factory=dict)


def relative_difference(a: float, b: float) -> float:
    if a == b:
        return 0.0
    if not (math.isfinite(a) and math.isfinite(b)):
        return math.inf
    return abs(a - b) / max(abs(a), abs(b))


def compare_thermo(reference: str, candidate: str) -> ThermoDiff:
    """Rows matched in order (each run prints its own table); values compared as printed."""
    ref_rows, cand_rows = thermo_tables(reference), thermo_tables(candidate)
    out = ThermoDiff(rows_missing=abs(len(ref_rows) - len(cand_rows)))
    for r, c in zip(ref_rows, cand_rows):
        out.rows_compared += 1
        step = int(r.get("Step", c.get("Step", "0")))
        differing = []
        for col, rv in r.items():
            cv = c.get(col)
            if cv is None:
                differing.append(col)
                out.worst[col] = math.inf
                continue
            if cv != rv:
                differing.append(col)
            try:
                rel = relative_difference(float(rv), float(cv))
            except ValueError:
                rel = 0.0 if rv == cv else math.inf
            if rel > out.worst.get(col, -1.0):
                out.worst[col] = rel
                out.worst_step[col] = step
        if differing and out.first_step is None:
            out.first_step = step
            out.first_columns = differing
    return out


@dataclass
class Frame:
    step: int
    columns: list
    data: np.ndarray   # rows sorted by atom id


def read_dump(path: Path) -> list[Frame]:
    """Frames of a LAMMPS dump atom/custom text file."""
    frames: list[Frame] = []
    lines = Path(path).read_text().splitlines()
    i = 0
    while i < len(lines):
        if not lines[i].startswith("ITEM: TIMESTEP"):
            i += 1
            continue
        step = int(lines[i + 1])
        natoms = int(lines[i + 3])
        i += 4
        while not lines[i].startswith("ITEM: ATOMS"):
            i += 1
        columns = lines[i].split()[2:]
        rows = [ln.split() for ln in lines[i + 1: i + 1 + natoms]]
        data = np.array(rows, dtype=float).reshape(natoms, len(columns))
        if "id" in columns:
            data = data[np.argsort(data[:, columns.index("id")], kind="stable")]
        frames.append(Frame(step, columns, data))
        i += 1 + natoms
    return frames


@dataclass
class FrameDiff:
    step: int
    worst_scaled_error: float
    column: str | None
    atom_id: int | None
    note: str = ""


def scaled_errors(ref: np.ndarray, cand: np.ndarray) -> np.ndarray:
    """|difference| over the column's largest finite magnitude in the reference (per column);
    a value that is non-finite in one engine only is an infinite error, in both none."""
    finite = np.isfinite(ref)
    scale = np.where(finite, np.abs(ref), 0.0).max(axis=0)
    scale[scale == 0.0] = 1.0
    with np.errstate(invalid="ignore"):
        err = np.abs(cand - ref) / scale
    same = (ref == cand) | (np.isnan(ref) & np.isnan(cand))
    err[same] = 0.0
    err[~same & ~np.isfinite(err)] = np.inf
    return err


def compare_dump(ref_path: Path, cand_path: Path) -> list[FrameDiff]:
    ref_frames, cand_frames = read_dump(ref_path), read_dump(cand_path)
    cand_by_step = {f.step: f for f in cand_frames}
    out = []
    for rf in ref_frames:
        cf = cand_by_step.get(rf.step)
        if cf is None:
            out.append(FrameDiff(rf.step, math.inf, None, None, "frame missing"))
            continue
        if cf.columns != rf.columns:
            out.append(FrameDiff(rf.step, math.inf, None, None, "columns differ"))
            continue
        if cf.data.shape != rf.data.shape:
            out.append(FrameDiff(rf.step, math.inf, None, None,
                                 f"{len(rf.data)} atoms vs {len(cf.data)}"))
            continue
        if "id" in rf.columns:
            ic = rf.columns.index("id")
            if not np.array_equal(rf.data[:, ic], cf.data[:, ic]):
                out.append(FrameDiff(rf.step, math.inf, "id", None, "atom ids differ"))
                continue
        if rf.data.size == 0:
            out.append(FrameDiff(rf.step, 0.0, None, None))
            continue
        err = scaled_errors(rf.data, cf.data)
        row, col = np.unravel_index(int(np.argmax(err)), err.shape)
        if err[row, col] == 0.0:
            out.append(FrameDiff(rf.step, 0.0, None, None))
            continue
        atom = int(rf.data[row, rf.columns.index("id")]) if "id" in rf.columns else None
        out.append(FrameDiff(rf.step, float(err[row, col]), rf.columns[col], atom))
    return out


# Lines whose text legitimately differs between engines or between runs: banners, timings,
# memory, performance, and the thermo rows (compared numerically above).
_VOLATILE = re.compile(
    r"^(LAMMPS \(|pylmp |OMP_NUM_THREADS|  using \d+ OpenMP|Loop time|Performance:|"
    r"\d+\.\d+% CPU use|Per MPI rank memory|Total wall time|  \S+ CPU = |"
    r"Section \||-{5,}|Pair  |Neigh |Comm  |Output|Modify|Other |Nlocal:|Nghost:|Neighs:|"
    r"Histogram:|MPI task timing|  1 by 1 by 1 MPI|WARNING: Using|Total # of|Ave neighs|"
    r"Neighbor list builds|Dangerous builds|\s*Step\s|\s*-?\d+\s+)")


# LAMMPS ends a WARNING/ERROR line with its source location, pylmp with the deck's
_LOCATION = re.compile(r" \((?:src/[^)]*|[^()\s]+:\d+)\)$")


def _unlocated(line: str) -> str:
    return _LOCATION.sub("", line) if line.startswith(("WARNING", "ERROR")) else line


def compare_lines(reference: str, candidate: str) -> list[tuple[int, str, str]]:
    """The printed lines that differ (after dropping volatile ones), aligned as a diff does so
    one extra line counts once: (index in the reference, reference line, candidate line),
    with "<missing>" for a line only one engine printed."""
    ref = [_unlocated(ln) for ln in reference.splitlines() if not _VOLATILE.match(ln)]
    cand = [_unlocated(ln) for ln in candidate.splitlines() if not _VOLATILE.match(ln)]
    diffs = []
    matcher = difflib.SequenceMatcher(a=ref, b=cand, autojunk=False)
    for op, i1, i2, j1, j2 in matcher.get_opcodes():
        if op == "equal":
            continue
        for k in range(max(i2 - i1, j2 - j1)):
            a = ref[i1 + k] if i1 + k < i2 else "<missing>"
            b = cand[j1 + k] if j1 + k < j2 else "<missing>"
            diffs.append((i1 + k, a, b))
    return diffs
