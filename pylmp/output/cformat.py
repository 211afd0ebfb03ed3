"""C printf and {fmt} formatting as LAMMPS writes numbers, in Python.

LAMMPS prints thermo rows and dump lines with C ``snprintf`` formats (possibly given by the user)
and most other text with the {fmt} library. Python's ``%`` operator matches C for the
conversions LAMMPS uses; this module handles the differences (C length modifiers, formats with
no conversion) and the {fmt} spellings (``{}`` and ``{:.8}`` of a double)."""

from __future__ import annotations

import math
import re

from ..errors import LammpsError

# one C conversion: flags, width, precision, length modifier, conversion character
_CONVERSION = re.compile(r"%([-+ #0]*)(\*|\d+)?(?:\.(\*|\d+))?(hh|h|ll|l|L|q|j|z|t)?([a-zA-Z%])")
_ALLOWED = set("diouxXeEfFgGcs")


def to_python(fmt: str) -> tuple[str, int]:
    """The Python %-format equivalent of a C format and its number of value conversions."""
    out = []
    pos = 0
    count = 0
    for m in _CONVERSION.finditer(fmt):
        out.append(fmt[pos:m.start()])
        flags, width, prec, _length, conv = m.groups()
        if conv == "%":
            out.append("%%")
        else:
            if conv not in _ALLOWED or width == "*" or prec == "*":
                raise LammpsError(f"Unsupported conversion '{m.group(0)}' in format '{fmt}'")
            count += 1
            out.append("%" + flags + (width or "") + ("." + prec if prec is not None else "")
                       + ("d" if conv in "iu" else conv))
        pos = m.end()
    out.append(fmt[pos:])
    return "".join(out), count


_CACHE: dict[str, tuple[str, int]] = {}


def compile_format(fmt: str) -> str:
    """A C format with one value conversion (or none) as a Python %-format; raises on more."""
    hit = _CACHE.get(fmt)
    if hit is None:
        hit = _CACHE[fmt] = to_python(fmt)
    spec, count = hit
    if count > 1:
        raise LammpsError(f"Format '{fmt}' has more than one conversion for a single value")
    return spec


def cprintf(fmt: str, value) -> str:
    """``snprintf(buf, fmt, value)`` for a format holding at most one value conversion."""
    spec = compile_format(fmt)
    if _CACHE[fmt][1] == 0:
        return spec % ()
    if isinstance(value, float) and math.isnan(value) and math.copysign(1.0, value) < 0:
        # glibc writes the sign of a NaN; Python does not
        return _CONVERSION.sub(_as_string, spec) % ("-nan",)
    return spec % (value,)


def _as_string(m: re.Match) -> str:
    """A numeric conversion as %s of the same width and side (for "-nan")."""
    flags, width, _prec, _length, conv = m.groups()
    if conv == "%":
        return "%%"
    return "%" + ("-" if "-" in flags else "") + (width or "") + "s"


def fmt_default(x: float) -> str:
    """{fmt}'s ``{}`` of a double: the shortest round-trip digits, no trailing ``.0``."""
    text = repr(float(x))
    if text.endswith(".0"):
        text = text[:-2]
    return text
