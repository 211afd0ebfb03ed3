"""The character-level steps of reading a command line (src/input.cpp parse(), substitute()):
strip a # comment outside quotes, check that quotes close, and replace $x, ${name},
$(formula) and $(formula:format) outside quotes, at the time the line executes.

Quotes are tracked one character at a time as LAMMPS does: outside quotes a '\"\"\"' opens a
triple-quoted string, a '\"' or \"'\" a single-character-quoted one; inside, only the matching
quote closes."""

from __future__ import annotations

import re
from typing import Callable

from ..errors import LammpsError, more_info
from ..formatting import check_immediate_format, immediate_text

_COMMENT_SPECIAL = re.compile(r"[\"'#]")
_SUBST_SPECIAL = re.compile(r"[\"'$]")
_UNMATCHED = {1: "Unmatched single quote in command", 2: "Unmatched double quote in command",
              3: "Unmatched triple quote in command"}


def _quote_step(text: str, p: int, quote: int) -> tuple[int, int]:
    """The quote state after the quote character at text[p], and the index after it."""
    c = text[p]
    if quote == 0:
        if text.startswith('"""', p):
            return 3, p + 3
        return (2 if c == '"' else 1), p + 1
    if quote == 3:
        if text.startswith('"""', p):
            return 0, p + 3
        return 3, p + 1
    if (quote == 2 and c == '"') or (quote == 1 and c == "'"):
        return 0, p + 1
    return quote, p + 1


# the non-ASCII characters LAMMPS replaces by ASCII ones (utils::utf8_subst); it leaves others
_ASCII_EQUIVALENTS = str.maketrans(
    {**{chr(c): " " for c in (0x00A0, *range(0x2000, 0x200C), 0x202F, 0x2060, 0xFEFF)},
     "\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"', "\u2212": "-"})


def ascii_equivalents(text: str) -> str:
    """Look-alike Unicode spaces, quotes and minus signs (pasted from documents) as ASCII."""
    return text.translate(_ASCII_EQUIVALENTS)


def strip_comment(text: str) -> str:
    """``text`` up to its first # outside quotes; a quote left open is an error."""
    quote = 0
    i = 0
    while True:
        m = _COMMENT_SPECIAL.search(text, i)
        if m is None:
            break
        p = m.start()
        if text[p] == "#":
            if quote == 0:
                return text[:p]
            i = p + 1
            continue
        quote, i = _quote_step(text, p, quote)
    if quote:
        raise LammpsError(_UNMATCHED[quote])
    return text


class Substituter:
    """Replaces variable references in a line. ``retrieve(name)`` gives a variable's text (None
    if there is none), ``evaluate(formula)`` an immediate variable's value; ``echo(text)``, if
    given, sees the line after each replacement (LAMMPS echoes substitution progress)."""

    def __init__(self, retrieve: Callable[[str], str | None], evaluate: Callable[[str], float]):
        self.retrieve = retrieve
        self.evaluate = evaluate

    def __call__(self, text: str, echo: Callable[[str], None] | None = None) -> str:
        out: list[str] = []
        quote = 0
        i = 0
        while True:
            m = _SUBST_SPECIAL.search(text, i)
            if m is None:
                out.append(text[i:])
                break
            p = m.start()
            if text[p] != "$":
                quote, nxt = _quote_step(text, p, quote)
                out.append(text[i:nxt])
                i = nxt
                continue
            out.append(text[i:p])
            if quote:
                out.append("$")
                i = p + 1
                continue
            value, i = self._expand(text, p)
            out.append(value)
            if echo is not None:
                echo("".join(out) + text[i:])
        if quote:
            raise LammpsError(_UNMATCHED[quote])
        return "".join(out)

    def _expand(self, text: str, p: int) -> tuple[str, int]:
        """The replacement for the reference at text[p] == '$' and the index beyond it."""
        nxt = text[p + 1: p + 2]
        if nxt == "{":
            close = text.find("}", p + 2)
            if close < 0:
                raise LammpsError(f"Invalid variable name {text[p + 2:]}")
            name = text[p + 2: close]
            beyond = close + 1
        elif nxt == "(":
            depth = 0
            k = p + 2
            while k < len(text) and (text[k] != ")" or depth != 0):
                if text[k] == "(":
                    depth += 1
                elif text[k] == ")":
                    depth -= 1
                k += 1
            if k >= len(text):
                raise LammpsError("Invalid immediate variable")
            formula = text[p + 2: k]
            fmt = None
            colon = formula.rfind(":")
            if colon >= 0 and formula[colon + 1: colon + 2] == "%":
                formula, fmt = formula[:colon], formula[colon + 1:]
            check_immediate_format(fmt)
            return immediate_text(self.evaluate(formula), fmt), k + 1
        else:
            name = nxt
            beyond = p + 2
        value = self.retrieve(name)
        if value is None:
            raise LammpsError(f"Substitution for illegal variable {name}{more_info(13)}")
        return value, beyond
