"""Checks on numeric text tables (data file sections) before they are parsed in bulk (numba)."""

from __future__ import annotations

import numpy as np

from .jit import kernel

SPACE, TAB, NEWLINE = 32, 9, 10


@kernel
def uniform_rows(buf, nwords):
    """True if every line of the ASCII bytes ``buf`` (lines joined by newlines) has exactly
    ``nwords`` words separated by spaces or tabs."""
    words = 0
    in_word = False
    for i in range(buf.shape[0]):
        c = buf[i]
        if c == NEWLINE:
            if words != nwords:
                return False
            words = 0
            in_word = False
        elif c == SPACE or c == TAB:
            in_word = False
        elif not in_word:
            in_word = True
            words += 1
    return words == nwords


def plain_numbers(text: str, nwords: int) -> bool:
    """Only digits, signs, points, exponents and blanks, ``nwords`` words on every line."""
    try:
        raw = text.encode("ascii")
    except UnicodeEncodeError:
        return False
    if raw.translate(None, b"0123456789eE+-. \t\n"):
        return False
    return bool(uniform_rows(np.frombuffer(raw, dtype=np.uint8), nwords))
