"""Parsing numbers and flags exactly as LAMMPS's utils::numeric / inumeric / logical / bounds do,
with LAMMPS's messages."""

from __future__ import annotations

import re

from .errors import LammpsError

_FLOAT = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")
_INT = re.compile(r"^[+-]?\d+$")


def _parse(word: str, pattern: re.Pattern, kind: str, convert):
    if word is None or word == "":
        raise LammpsError(
            f"Expected {kind} parameter instead of NULL or empty string in input script or "
            "data file")
    if not pattern.match(word):
        raise LammpsError(
            f"Expected {kind} parameter instead of '{word}' in input script or data file")
    return convert(word)


def numeric(word: str) -> float:
    """A floating point parameter."""
    return _parse(word, _FLOAT, "floating point", float)


def inumeric(word: str) -> int:
    """An integer parameter."""
    return _parse(word, _INT, "integer", int)


def logical(word: str) -> bool:
    """yes/no, on/off, true/false, 1/0 (case-insensitive, as LAMMPS)."""
    w = word.lower() if word else ""
    if w in ("yes", "on", "true", "1"):
        return True
    if w in ("no", "off", "false", "0"):
        return False
    raise LammpsError(
        f"Expected boolean parameter instead of '{word}' in input script or data file")


def bounds(word: str, nmin: int, nmax: int) -> tuple[int, int]:
    """A type range as LAMMPS reads it: ``N``, ``*``, ``*N``, ``N*`` or ``M*N`` within
    [nmin, nmax]; returns (lo, hi) inclusive. Errors as utils::bounds words them."""
    if not word or word.strip("*-0123456789"):
        raise LammpsError(f"Invalid range string: {word}")
    star = word.find("*")
    try:
        if star < 0:
            lo = hi = _strtol(word)
        elif word == "*":
            lo, hi = nmin, nmax
        elif star == 0:
            lo, hi = nmin, _strtol(word[1:])
        elif star == len(word) - 1:
            lo, hi = _strtol(word[:-1]), nmax
        else:
            lo, hi = _strtol(word[:star]), _strtol(word[star + 1:])
    except ValueError:
        raise LammpsError(f"Invalid range string: {word}") from None
    if lo <= 0 or hi <= 0:
        raise LammpsError(f"Invalid range string: {word}")
    if lo < nmin:
        raise LammpsError(f"Numeric index {lo} is out of bounds ({nmin}-{nmax})")
    if hi > nmax:
        raise LammpsError(f"Numeric index {hi} is out of bounds ({nmin}-{nmax})")
    if lo > hi:
        raise LammpsError(f"Numeric index {lo} is out of bounds ({nmin}-{hi})")
    return lo, hi


def _strtol(text: str) -> int:
    """C strtol: the leading integer of ``text`` (0 if none)."""
    m = re.match(r"[+-]?\d+", text)
    return int(m.group()) if m else 0
