"""The checks LAMMPS makes of a c_ID/f_ID per-atom input (FixAveAtom::init, FixAveChunk::init,
ComputeChunkAtom::init, ComputeReduceChunk::init), with their shared message shape."""

from __future__ import annotations

from ..errors import LammpsError


def check_peratom_columns(source, owner: str, what: str, name: str, index: int) -> None:
    """``source`` (compute or fix ``name``; ``what`` says which) offers per-atom values of the
    shape ``index`` asks for: a vector for 0, else a column that exists. ``owner`` begins each
    message (``Fix ave/atom``)."""
    if not source.peratom_flag:
        raise LammpsError(f"{owner} {what} {name} does not calculate per-atom values")
    cols = source.size_peratom_cols
    if index == 0 and cols != 0:
        raise LammpsError(f"{owner} {what} {name} does not calculate a per-atom vector")
    if index and cols == 0:
        raise LammpsError(f"{owner} {what} {name} does not calculate a per-atom array")
    if index and index > cols:
        raise LammpsError(f"{owner} {what} {name} array is accessed out-of-range")
