"""The checks LAMMPS makes of a c_ID/f_ID per-atom input (FixAveAtom::init, FixAveChunk::init,
ComputeChunkAtom::init, ComputeReduceChunk::init), with their shared message shape, which
FixAveHisto::init gives its per-atom and local inputs too."""

from __future__ import annotations

from ..errors import LammpsError


def check_peratom_columns(source, owner: str, what: str, name: str, index: int) -> None:
    """``source`` (compute or fix ``name``; ``what`` says which) offers per-atom values of the
    shape ``index`` asks for: a vector for 0, else a column that exists. ``owner`` begins each
    message (``Fix ave/atom``)."""
    if not source.peratom_flag:
        raise LammpsError(f"{owner} {what} {name} does not calculate per-atom values")
    check_columns(source.size_peratom_cols, index, f"{owner} {what} {name}", "per-atom")


def check_columns(cols: int, index: int, prefix: str, label: str) -> None:
    """Values with ``cols`` columns (0: a vector) have the shape ``index`` asks for: a vector
    for 0, else a column that exists; ``prefix`` begins each message, ``label`` (per-atom,
    local) names the kind of values."""
    if index == 0 and cols != 0:
        raise LammpsError(f"{prefix} does not calculate a {label} vector")
    if index and cols == 0:
        raise LammpsError(f"{prefix} does not calculate a {label} array")
    if index and index > cols:
        raise LammpsError(f"{prefix} {label} array is accessed out-of-range")
