"""Wildcard expansion of c_ID[*] and f_ID[*] arguments (utils::expand_args): thermo_style
custom expands over a global vector, dump custom and compute reduce over per-atom columns."""

from __future__ import annotations

import re

from ..numeric import bounds

_WILDCARD = re.compile(r"^([cf])_([^\[\]]+)\[(\d*\*\d*)\]$")


def _size(lmp, kind: str, name: str, peratom: bool, local: bool, array: bool) -> int:
    system = lmp.system
    source = system.computes.get(name) if kind == "c" else system.find_fix(name)
    if source is None:
        return 0
    if array:
        return getattr(source, "size_array_cols", 0) if getattr(source, "array_flag",
                                                                False) else 0
    if local:
        return getattr(source, "size_local_cols", 0) if getattr(source, "local_flag",
                                                                False) else 0
    if peratom:
        return getattr(source, "size_peratom_cols", 0) if getattr(source, "peratom_flag",
                                                                  False) else 0
    return getattr(source, "size_vector", 0) if getattr(source, "vector_flag", False) else 0


def expand_args(lmp, words: list[str], peratom: bool, local: bool = False,
                array: bool = False) -> list[str]:
    """Each c_ID[*]-style word (also [n*], [*n], [m*n]) replaced by one word per column;
    words whose ID does not name a vector or per-atom (``local``: local, ``array``: global)
    array are kept as written."""
    out: list[str] = []
    for word in words:
        m = _WILDCARD.match(word)
        size = _size(lmp, m.group(1), m.group(2), peratom, local, array) if m else 0
        if not size:
            out.append(word)
            continue
        lo, hi = bounds(m.group(3), 1, size)
        out.extend(f"{m.group(1)}_{m.group(2)}[{i}]" for i in range(lo, hi + 1))
    return out
