"""Numbers as text, the way LAMMPS prints them: one implementation for every writer.

LAMMPS prints through two libraries:

- C ``printf`` (glibc) for user-visible formats: thermo columns (src/thermo.cpp), dump lines
  (src/dump_custom.cpp, src/dump_atom.cpp), equal-style variable text (``%.15g``), immediate
  variables ``$(expr)`` / ``$(expr:%fmt)`` and format-style variables (src/variable.cpp,
  src/input.cpp). Python's ``%`` operator prints finite doubles digit for digit as glibc does;
  this module adds glibc's non-finite forms (``nan`` ``-nan`` ``inf`` ``-inf``, upper case for
  ``%E %F %G``; a sign-bit NaN prints ``-nan``; the ``0`` flag pads them with spaces), drops C's
  length modifiers, lets the ``0`` flag yield to an integer precision, prints nothing for 0 at
  integer precision 0, and refuses conversions it cannot print as C does (``*`` widths, ``%a``,
  ``%n``, ``%p``, ``#`` with ``%o %x %X``). Not reproduced: glibc's ``%#g`` of a value that
  rounds up to a new power of ten (999999.5 prints ``1.e+06``) and the unsigned conversions of
  negative values (C prints the two's complement of its integer type); no LAMMPS writer needs
  either.
- the {fmt} library for messages and write_data: ``{}`` of a double is the shortest text that
  reads back to the same double, ``{:.N}`` is ``%.Ng``; both print non-finite values as ``nan``
  ``-nan`` ``inf`` ``-inf``.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from .errors import LammpsError

# -- C printf ---------------------------------------------------------------------------------

# one C conversion: flags, width, precision, length modifier, conversion character
_CONVERSION = re.compile(r"%([-+ #0]*)(\*|\d+)?(?:\.(\*|\d*))?(hh|h|ll|l|L|q|j|z|t)?([a-zA-Z%])?")
_ALLOWED = set("diouxXeEfFgGcs")
_FLOATING = set("eEfFgG")
_INTEGER = set("diouxX")


@dataclass(frozen=True)
class Conversion:
    """One value conversion of a C format, with the Python %-spec that prints it."""

    flags: str
    width: int
    conversion: str
    spec: str
    no_zero_digit: bool = False   # an integer conversion with precision 0: C prints 0 as ""

    def special(self, value) -> bool:
        """Whether C prints this value otherwise than Python's % does."""
        return ((self.conversion in _FLOATING and _nonfinite(value))
                or (self.no_zero_digit and value == 0))

    def one(self, value) -> str:
        if self.conversion in _FLOATING and _nonfinite(value):
            return self._pad(self._sign(math.copysign(1.0, value) < 0)
                             + self._case("nan" if math.isnan(value) else "inf"))
        if self.no_zero_digit and value == 0:
            return self._pad(self._sign(False) if self.conversion in "di" else "")
        return self.spec % (value,)

    def _sign(self, negative: bool) -> str:
        if negative:
            return "-"
        return "+" if "+" in self.flags else " " if " " in self.flags else ""

    def _case(self, text: str) -> str:
        return text.upper() if self.conversion in "EFG" else text

    def _pad(self, text: str) -> str:
        """glibc pads with spaces what has no digits to pad (nan, inf, an empty 0)."""
        return text.ljust(self.width) if "-" in self.flags else text.rjust(self.width)


def _nonfinite(value) -> bool:
    return isinstance(value, (float, np.floating)) and not math.isfinite(value)


@dataclass(frozen=True)
class CFormat:
    """A C format compiled once: literal text pieces around its value conversions, and the
    whole as one Python %-format for values known to be finite."""

    text: str
    literals: tuple[str, ...]           # len(conversions) + 1 pieces of plain text
    conversions: tuple[Conversion, ...]
    spec: str

    @property
    def count(self) -> int:
        return len(self.conversions)

    def __call__(self, *values) -> str:
        """``snprintf(buf, text, values...)``: the first ``count`` values; C ignores the rest."""
        if len(values) < self.count:
            raise LammpsError(f"Format '{self.text}' has {self.count} conversions for "
                              f"{len(values)} values")
        values = values[:self.count]
        if not any(c.special(v) for c, v in zip(self.conversions, values)):
            return self.spec % values
        return self._piecewise(values)

    def _piecewise(self, values) -> str:
        parts = [self.literals[0]]
        for conv, value, literal in zip(self.conversions, values, self.literals[1:]):
            parts.append(conv.one(value))
            parts.append(literal)
        return "".join(parts)

    def rows(self, columns: list[np.ndarray]) -> str:
        """One line per row of ``columns`` (the first ``count`` of them feed the conversions):
        the dump writers' bulk path, piecewise only where a column holds a non-finite value."""
        if len(columns) < self.count:
            raise LammpsError(f"Format '{self.text}' has {self.count} conversions for "
                              f"{len(columns)} values")
        columns = columns[:self.count]
        rows = zip(*[c.tolist() for c in columns])
        if not any(c.no_zero_digit for c in self.conversions) and all(
                c.dtype.kind != "f" or np.isfinite(c).all() for c in columns):
            spec = self.spec
            return "".join([spec % row for row in rows])
        return "".join([self._piecewise(row) for row in rows])


def _python_spec(flags: str, width: str | None, precision: str | None,
                 conversion: str) -> str:
    if conversion in _INTEGER and precision is not None:
        flags = flags.replace("0", "")   # C: a precision given to an integer ignores the 0 flag
    return ("%" + flags + (width or "") + ("." + (precision or "0") if precision is not None
                                           else "") + ("d" if conversion in "iu" else conversion))


_CACHE: dict[str, CFormat] = {}


def c_format(fmt: str) -> CFormat:
    """The compiled form of a C format (cached); refuses conversions C would print otherwise."""
    hit = _CACHE.get(fmt)
    if hit is not None:
        return hit
    literals, conversions, spec = [], [], []
    literal, pos = "", 0
    for m in _CONVERSION.finditer(fmt):
        literal += fmt[pos:m.start()]
        pos = m.end()
        flags, width, precision, _length, conversion = m.groups()
        if conversion == "%":
            literal += "%"
            continue
        if (conversion not in _ALLOWED or width == "*" or precision == "*"
                or ("#" in flags and conversion in "oxX")):
            raise LammpsError(f"Unsupported conversion '{m.group(0)}' in format '{fmt}'")
        literals.append(literal)
        spec.append(literal.replace("%", "%%"))
        literal = ""
        python = _python_spec(flags, width, precision, conversion)
        conversions.append(Conversion(flags, int(width or 0), conversion, python,
                                      conversion in _INTEGER and precision in ("", "0")))
        spec.append(python)
    literal += fmt[pos:]
    literals.append(literal)
    spec.append(literal.replace("%", "%%"))
    hit = _CACHE[fmt] = CFormat(fmt, tuple(literals), tuple(conversions), "".join(spec))
    return hit


_SINGLE_CACHE: dict[str, CFormat] = {}


def single_value_format(fmt: str) -> CFormat:
    """A C format that prints one value (thermo, dump columns): at most one conversion."""
    compiled = _SINGLE_CACHE.get(fmt)
    if compiled is None:
        compiled = c_format(fmt)
        if compiled.count > 1:
            raise LammpsError(f"Format '{fmt}' has more than one conversion for a single value")
        _SINGLE_CACHE[fmt] = compiled
    return compiled


_LINE_CACHE: dict[tuple[tuple[str, ...], str, str], CFormat] = {}


def line_format(formats: list[str], sep: str = " ", end: str = "\n") -> CFormat:
    """One line from one format per value, as a dump prints a line with one fprintf per column:
    each value goes to its own format (one without a conversion prints its text only)."""
    key = (tuple(formats), sep, end)
    hit = _LINE_CACHE.get(key)
    if hit is not None:
        return hit
    literals, conversions = [""], []
    for i, fmt in enumerate(formats):
        one = single_value_format(fmt)
        conv = one.conversions[0] if one.count else Conversion("", 0, "s", "%.0s")
        literals[-1] += (sep if i else "") + one.literals[0]
        conversions.append(conv)
        literals.append(one.literals[-1] if one.count else "")
    literals[-1] += end
    spec = "".join(lit.replace("%", "%%") + conv.spec
                   for lit, conv in zip(literals, conversions)) + literals[-1].replace("%", "%%")
    hit = _LINE_CACHE[key] = CFormat(sep.join(formats) + end, tuple(literals),
                                     tuple(conversions), spec)
    return hit


def printf(fmt: str, *values) -> str:
    """``snprintf(buf, fmt, values...)`` as glibc prints it."""
    return c_format(fmt)(*values)


def printf_one(fmt: str, value) -> str:
    """A format holding at most one value conversion applied to one value (a thermo field)."""
    compiled = _SINGLE_CACHE.get(fmt) or single_value_format(fmt)
    if not compiled.conversions:
        return compiled.spec % ()
    if compiled.conversions[0].special(value):
        return compiled._piecewise((value,))
    return compiled.spec % (value,)


# -- the text of variables (src/variable.cpp, src/input.cpp) ----------------------------------

# what LAMMPS accepts at the start of the format of $(expr:format)
_IMMEDIATE_FORMAT = re.compile(r"%[0-9 ]*\.[0-9]+[efgEFG]")


def equal_text(value: float) -> str:
    """An equal-style value as the text $x / ${x} substitute and v_x reads back (%.15g)."""
    return printf("%.15g", value)


def check_immediate_format(fmt: str | None) -> None:
    """LAMMPS checks the format of $(expr:fmt) before it evaluates expr."""
    if fmt is not None and not _IMMEDIATE_FORMAT.match(fmt):
        raise LammpsError("Incorrect conversion in format string")


def variable_format_text(fmt: str, value: float) -> str:
    """A format-style variable's text: its C format applied to the value."""
    try:
        return printf(fmt, value)
    except (LammpsError, TypeError, ValueError):
        raise LammpsError("Incorrect conversion in format string") from None


def immediate_text(value: float, fmt: str | None) -> str:
    """An immediate variable $(expr) or $(expr:fmt); snprintf into LAMMPS's 256-byte buffer."""
    return variable_format_text("%.20g" if fmt is None else fmt, value)[:255]


# -- the {fmt} library -----------------------------------------------------------------------

def _fmt_nonfinite(value: float) -> str:
    return ("-" if math.copysign(1.0, value) < 0 else "") + ("nan" if math.isnan(value)
                                                            else "inf")


def fmt(value: float) -> str:
    """{fmt}'s ``{}`` of a double: the shortest round-trip digits, no trailing ``.0``."""
    value = float(value)
    if not math.isfinite(value):
        return _fmt_nonfinite(value)
    return repr(value).removesuffix(".0")


def fmt_general(value: float, precision: int) -> str:
    """{fmt}'s ``{:.N}`` of a double: N significant digits, general format (``%.Ng``)."""
    value = float(value)
    if not math.isfinite(value):
        return _fmt_nonfinite(value)
    return f"{value:.{precision}g}"


def fmt8(value: float) -> str:
    """{fmt}'s ``{:.8}``, LAMMPS's choice for box and lattice extents."""
    return fmt_general(value, 8)
