"""Split one command line into words (grammar/script.lark), as LAMMPS's nextword() does:
quoted words lose their quotes, and a closing quote must be followed by white-space."""

from __future__ import annotations

import re

from ..errors import LammpsError
from .grammars import parser


def _words_transformer():
    """The grammar's tree to words (made on first use: lines without quotes need no lark)."""
    import lark

    class _Words(lark.Transformer):
        def start(self, words):
            return words

        def triple(self, tokens):
            return str(tokens[0])[3:-3]

        def quoted(self, tokens):
            return str(tokens[0])[1:-1]

        def bare(self, tokens):
            return str(tokens[0])

    return _Words()


_PARSER = None
_CACHE: dict[str, tuple[str, ...]] = {}
_CACHE_LIMIT = 4096
_BLANKS = re.compile(r"[ \t\n\v\f\r]+")


def split_words(text: str) -> list[str]:
    """The words of ``text`` (comment already stripped, variables already substituted)."""
    if '"' not in text and "'" not in text:
        # without quotes the grammar's words are exactly the runs of non-blanks
        return [word for word in _BLANKS.split(text) if word]
    cached = _CACHE.get(text)
    if cached is None:
        cached = tuple(_parse(text))
        if len(_CACHE) >= _CACHE_LIMIT:
            _CACHE.clear()
        _CACHE[text] = cached
    return list(cached)


def _parse(text: str) -> list[str]:
    global _PARSER
    if _PARSER is None:
        _PARSER = parser("script.lark", transformer=_words_transformer())
    import lark

    try:
        return _PARSER.parse(text)
    except lark.exceptions.UnexpectedToken:
        # the only way two words can touch is a closing quote followed by more text
        raise LammpsError("Input line quote not followed by white-space") from None
    except lark.exceptions.UnexpectedCharacters:
        # a quote that opens a word and is never closed (text from a substituted variable)
        raise LammpsError("Unbalanced quotes in input line") from None
