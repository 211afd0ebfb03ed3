"""Parsing numbers and flags exactly as LAMMPS's utils::numeric / inumeric / logical / bounds do,
with LAMMPS's messages."""

from __future__ import annotations

import re

from .errors import LammpsError

_FLOAT = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")
_INT = re.compile(r"^[+-]?\d+$")


def numeric(word: str) -> float:
    """A floating point parameter."""
    if word is None or word == "":
        raise LammpsError(
            "Expected floating point parameter instead of NULL or empty string in input script "
            "or data file")
    if not _FLOAT.match(word):
        raise LammpsError(
            f"Expected floating point parameter instead of '{word}' in input script or data file")
    return float(word)


def inumeric(word: str) -> int:
    """An integer parameter."""
    if word is None or word == "":
        raise LammpsError(
            "Expected integer parameter instead of NULL or empty string in input script or "
            "data file")
    if not _INT.match(word):
        raise LammpsError(
            f"Expected integer parameter instead of '{word}' in input script or data file")
    return int(word)


def logical(word: str) -> bool:
    """yes/no, on/off, true/false, 1/0 (case-insensitive, as LAMMPS)."""
    w = word.lower() if word else ""
    if w in ("yes", "on", "true", "1"):
        return True
    if w in ("no", "off", "false", "0"):
        return False
    raise LammpsError(f"Expected boolean parameter instead of '{word}' in input script")


def bounds(word: str, nmin: int, nmax: int) -> tuple[int, int]:
    """A type range as LAMMPS reads it: ``N``, ``*``, ``*N``, ``N*`` or ``M*N`` within
    [nmin, nmax]; returns (lo, hi) inclusive."""
    star = word.find("*")
    try:
        if star < 0:
            lo = hi = int(word)
        elif word == "*":
            lo, hi = nmin, nmax
        elif star == 0:
            lo, hi = nmin, int(word[1:])
        elif star == len(word) - 1:
            lo, hi = int(word[:-1]), nmax
        else:
            lo, hi = int(word[:star]), int(word[star + 1:])
    except ValueError:
        raise LammpsError(f"Invalid range string: {word}") from None
    if lo < nmin or hi > nmax or lo > hi:
        raise LammpsError(f"Numeric index {word} is out of bounds ({nmin}-{nmax})")
    return lo, hi
