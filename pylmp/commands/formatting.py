"""Numbers printed the way LAMMPS's fmt library prints them."""

from __future__ import annotations


def fmt(value: float) -> str:
    """fmt's ``{}`` for a double: the shortest round-trip digits, no trailing ``.0``."""
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


def fmt8(value: float) -> str:
    """fmt's ``{:.8}``: 8 significant digits, general format."""
    return f"{value:.8g}"
