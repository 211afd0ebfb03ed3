"""A reference argument as LAMMPS's ArgInfo reads one (src/arg_info.cpp): c_ID, f_ID, v_name
and, where allowed, d_name/i_name (d2_, i2_) custom properties, each with at most one [index]
for the styles that take a single value (fix store/state, fix vector)."""

from __future__ import annotations

import re

from ..errors import LammpsError

_GLOBAL = re.compile(r"^([cfv])_([^\[\]]+)(.*)$")
_CUSTOM = re.compile(r"^(c|f|v|d2?|i2?)_([^\[\]]+)(.*)$")
_INDEX = re.compile(r"^\[(\d+)\]$")


def reference(word: str, invalid: str, custom: bool = False):
    """(kind, name, index) of ``word``, kind one of c f v (d i with ``custom``), index 0
    without brackets; None if ``word`` is no reference (ArgInfo::NONE); LAMMPS's error
    ``invalid`` (formatted with ``{word}``) if the brackets are malformed or there are two
    (ArgInfo::UNKNOWN, or a second dimension)."""
    m = (_CUSTOM if custom else _GLOBAL).match(word)
    if m is None:
        return None
    kind, name, tail = m.groups()
    index = 0
    if tail:
        bracket = _INDEX.match(tail)
        if bracket is None:
            raise LammpsError(invalid.format(word=word))
        index = int(bracket.group(1))
    return kind[0], name, index
