"""Reading a command's words with LAMMPS's conversions and messages.

``Words`` is a cursor over the arguments of one command or style. Each read converts with
LAMMPS's rules (pylmp.numeric) and, when words run out, raises LAMMPS's
``Illegal <what> command: missing argument(s)`` (utils::missing_cmd_args); ``TerseWords`` raises
one fixed message instead, for the older styles that say only ``Illegal <what> command``.
``options`` reads the keyword/value tail most commands end with from a table of per-keyword
functions, so a command declares its keywords instead of hand-writing the loop; ``value``
makes the function of a keyword with one plain value. ``options_or`` hands words no table
names to another reader in place (fix_modify, compute_modify, dump_modify pass a style's own
keywords on), and ``option_count`` serves a style's ``modify_param(words) -> count`` from a
table. The interpreter attaches the deck location to every error raised here.
"""

from __future__ import annotations

from typing import Callable

from .errors import LammpsError
from .numeric import bounds, inumeric, logical, numeric


def missing(what: str) -> LammpsError:
    """LAMMPS's utils::missing_cmd_args message for command (or command keyword) ``what``."""
    return LammpsError(f"Illegal {what} command: missing argument(s)")


class Words:
    """The words of one command, read left to right.

    ``what`` names the command in messages, e.g. ``"fix pour"`` gives
    ``Illegal fix pour command: missing argument(s)``; a keyword function passes its own
    (``words.need(2, "fix pour vel")``) where LAMMPS names the keyword.
    """

    def __init__(self, words: list[str], what: str, pos: int = 0):
        self.words = list(words)
        self.what = what
        self.pos = pos

    def __bool__(self) -> bool:
        return self.pos < len(self.words)

    def __len__(self) -> int:
        """How many words are left."""
        return len(self.words) - self.pos

    def need(self, n: int, what: str | None = None) -> None:
        """At least ``n`` words are left, else LAMMPS's missing-argument error."""
        if self.pos + n > len(self.words):
            raise missing(what or self.what)

    def peek(self, offset: int = 0) -> str | None:
        """The word ``offset`` ahead without consuming it (None past the end)."""
        i = self.pos + offset
        return self.words[i] if i < len(self.words) else None

    def word(self, what: str | None = None) -> str:
        self.need(1, what)
        self.pos += 1
        return self.words[self.pos - 1]

    def take(self, n: int, what: str | None = None) -> list[str]:
        """The next ``n`` words as they are."""
        self.need(n, what)
        self.pos += n
        return self.words[self.pos - n:self.pos]

    def ahead(self) -> list[str]:
        """Every word left, without consuming them."""
        return self.words[self.pos:]

    def rest(self) -> list[str]:
        """Every word left."""
        out = self.words[self.pos:]
        self.pos = len(self.words)
        return out

    def float(self, what: str | None = None) -> float:
        return numeric(self.word(what))

    def floats(self, n: int, what: str | None = None) -> list[float]:
        return [numeric(w) for w in self.take(n, what)]

    def int(self, what: str | None = None) -> int:
        return inumeric(self.word(what))

    def logical(self, what: str | None = None) -> bool:
        return logical(self.word(what))

    def bounds(self, nmin: int, nmax: int, what: str | None = None) -> tuple[int, int]:
        return bounds(self.word(what), nmin, nmax)

    def choice(self, choices, error: str, what: str | None = None) -> str:
        """One of ``choices``; otherwise ``error`` (formatted with ``{word}``)."""
        word = self.word(what)
        if word not in choices:
            raise LammpsError(error.format(word=word))
        return word


class TerseWords(Words):
    """Words of an older LAMMPS command or style that says one thing, ``message`` (e.g.
    ``Illegal fix deposit command``), whatever argument is missing: ``what`` is not used."""

    def __init__(self, words: list[str], message: str, pos: int = 0):
        super().__init__(words, message, pos)
        self.message = message

    def need(self, n: int, what: str | None = None) -> None:
        if self.pos + n > len(self.words):
            raise LammpsError(self.message)


Option = Callable[[Words], None]


def options(words: Words, table: dict[str, Option],
            unknown: str | Callable[[str], LammpsError]) -> None:
    """Read keyword/value pairs until the words run out: each keyword's function in ``table``
    reads its own values from ``words`` (positioned after the keyword). A word that is no
    keyword raises ``unknown`` formatted with ``{word}`` (LAMMPS words this per command), or,
    where the message depends on the word beyond naming it, the error ``unknown(word)`` returns."""
    while words:
        key = words.word()
        handler = table.get(key)
        if handler is None:
            if callable(unknown):
                raise unknown(key)
            raise LammpsError(unknown.format(word=key))
        handler(words)


def options_or(words: Words, table: dict[str, Option], other: Option) -> None:
    """``options`` where a word that is no keyword of ``table`` goes to ``other`` with the
    cursor still on it: ``other`` consumes what it reads or raises (fix_modify and
    compute_modify hand a style's own keywords to the style this way)."""
    while words:
        handler = table.get(words.peek())
        if handler is None:
            other(words)
        else:
            words.pos += 1
            handler(words)


def option_count(args: list[str], table: dict[str, Option], what: str) -> int:
    """One keyword of a style's own ``modify_param(words) -> count``: runs ``table``'s function
    for ``args[0]`` on the words after it and returns how many words it read (0: ``args[0]`` is
    no keyword of the style, so the caller reports it)."""
    read = table.get(args[0])
    if read is None:
        return 0
    words = Words(args, what, pos=1)
    read(words)
    return words.pos


def value(settings: dict, key: str, read: Callable[[Words, str], object], what: str) -> Option:
    """The ``options`` function of a keyword with one value: ``read`` (``Words.int``,
    ``Words.logical``, ...) converts it, naming ``what`` if it is missing, into
    ``settings[key]``."""
    def handler(words: Words) -> None:
        settings[key] = read(words, what)
    return handler
