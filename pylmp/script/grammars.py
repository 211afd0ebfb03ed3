"""The Lark grammars of grammar/ (installed as the package ``pylmp.grammar``), each built into
an LALR parser once per process."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

_SOURCE_DIR = Path(__file__).resolve().parents[2] / "grammar"


def grammar_text(name: str) -> str:
    """The text of grammar/<name>: from the installed package, else from the source tree."""
    try:
        from importlib.resources import files

        return files("pylmp.grammar").joinpath(name).read_text()
    except (ModuleNotFoundError, FileNotFoundError, NotADirectoryError):
        return (_SOURCE_DIR / name).read_text()


@lru_cache(maxsize=None)
def parser(name: str, **options):
    """The LALR parser of grammar/<name> (lark is imported here, when a line needs it)."""
    import lark

    return lark.Lark(grammar_text(name), parser="lalr", **options)
