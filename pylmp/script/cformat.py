"""Numbers printed as LAMMPS's C printf prints them (Python's %-formatting is C's, except that
glibc writes the sign of a NaN)."""

from __future__ import annotations

import math
import re

from ..errors import LammpsError

# what LAMMPS accepts at the start of the format of $(expr:format)
_IMMEDIATE_FORMAT = re.compile(r"%[0-9 ]*\.[0-9]+[efgEFG]")
_DIRECTIVE = re.compile(r"%[-+ #0]*[0-9]*(\.[0-9]*)?([a-zA-Z%])")


def cformat(fmt: str, value: float) -> str:
    """printf(fmt, value) for a format holding one floating-point conversion."""
    if math.isnan(value):
        # glibc prints "-nan" for a NaN with its sign bit set (x86's default NaN)
        sign = "-" if math.copysign(1.0, value) < 0 else ""
        return _DIRECTIVE.sub(lambda m: "%" if m.group(2) == "%" else sign + "nan", fmt, count=0)
    try:
        return fmt % value
    except (TypeError, ValueError):
        raise LammpsError("Incorrect conversion in format string") from None


def g15(value: float) -> str:
    """An equal-style value as a string (%.15g), as substituted for $x / ${x}."""
    return cformat("%.15g", value)


def check_immediate_format(fmt: str | None) -> None:
    """LAMMPS checks the format of $(expr:fmt) before it evaluates expr."""
    if fmt is not None and not _IMMEDIATE_FORMAT.match(fmt):
        raise LammpsError("Incorrect conversion in format string")


def immediate(value: float, fmt: str | None) -> str:
    """An immediate variable $(expr) or $(expr:fmt); snprintf into LAMMPS's 256-byte buffer."""
    return cformat("%.20g" if fmt is None else fmt, value)[:255]
