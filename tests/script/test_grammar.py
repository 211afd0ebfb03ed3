"""The grammars of grammar/: found from the source tree or from the installed package
pylmp.grammar, built once per process; and the word rules of a command line."""

from __future__ import annotations

import pytest

import pylmp
from pylmp.errors import LammpsError
from pylmp.script import grammars
from pylmp.script.parser import split_words


def test_grammars_load_from_the_source_tree():
    assert "TRIPLE" in grammars.grammar_text("script.lark")
    assert "CALL" in grammars.grammar_text("expression.lark")


def test_installed_package_grammar_is_preferred(tmp_path, monkeypatch):
    package = tmp_path / "grammar"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "script.lark").write_text("// installed copy\n")
    monkeypatch.setattr(pylmp, "__path__", [str(tmp_path)] + list(pylmp.__path__))
    import sys

    monkeypatch.delitem(sys.modules, "pylmp.grammar", raising=False)
    try:
        assert grammars.grammar_text("script.lark") == "// installed copy\n"
    finally:   # later tests must not see the stand-in package
        sys.modules.pop("pylmp.grammar", None)


def test_parsers_are_built_once():
    assert grammars.parser("expression.lark") is grammars.parser("expression.lark")


@pytest.mark.parametrize("text, words", [
    ('print "a b"  c', ["print", "a b", "c"]),
    ("  x\t y ", ["x", "y"]),
    ("", []),
    ('a """x\ny""" \'q\'', ["a", "x\ny", "q"]),
    ('x ""', ["x", ""]),
    ('a"b c\'d', ['a"b', "c'd"]),
    ("'it\"s'", ['it"s']),
])
def test_words(text, words):
    assert split_words(text) == words


@pytest.mark.parametrize("text, message", [
    ('print "a"b', "Input line quote not followed by white-space"),
    ("label 'abc", "Unbalanced quotes in input line"),
])
def test_word_errors(text, message):
    with pytest.raises(LammpsError, match=message):
        split_words(text)
