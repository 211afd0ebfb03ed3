"""The argument reader: LAMMPS's conversions and messages, keyword tables."""

import pytest

from pylmp.arguments import TerseWords, Words, options
from pylmp.errors import LammpsError


def test_reads_in_order_with_lammps_conversions():
    words = Words(["1.5", "7", "yes", "2*3", "a", "b"], "fix demo")
    assert words.float() == 1.5
    assert words.int() == 7
    assert words.logical() is True
    assert words.bounds(1, 4) == (2, 3)
    assert len(words) == 2 and words.peek() == "a"
    assert words.rest() == ["a", "b"] and not words


def test_missing_argument_names_the_command_or_keyword():
    words = Words(["1.0"], "fix demo")
    with pytest.raises(LammpsError, match=r"^Illegal fix demo command: missing argument\(s\)$"):
        words.floats(2)
    with pytest.raises(LammpsError, match=r"^Illegal fix demo vel command: missing"):
        Words([], "fix demo").word("fix demo vel")


def test_terse_words_say_one_message_whatever_is_missing():
    words = TerseWords(["1", "2"], "Illegal fix demo command")
    assert words.floats(2) == [1.0, 2.0]
    for read in (lambda: words.word("fix demo vel"), lambda: words.int(), words.logical):
        with pytest.raises(LammpsError, match=r"^Illegal fix demo command$"):
            read()


def test_conversion_errors_are_lammps_texts():
    with pytest.raises(LammpsError, match="Expected floating point parameter instead of 'x'"):
        Words(["x"], "fix demo").float()
    with pytest.raises(LammpsError, match="Expected integer parameter instead of '1.5'"):
        Words(["1.5"], "fix demo").int()


def test_options_dispatch_and_unknown_keyword():
    seen = {}
    table = {"rate": lambda w: seen.__setitem__("rate", w.float("fix demo rate")),
             "vel": lambda w: seen.__setitem__("vel", w.floats(2, "fix demo vel"))}
    options(Words(["vel", "1", "2", "rate", "3"], "fix demo"), table,
            "Illegal fix demo command argument: {word}")
    assert seen == {"rate": 3.0, "vel": [1.0, 2.0]}
    with pytest.raises(LammpsError, match="^Illegal fix demo command argument: bogus$"):
        options(Words(["bogus"], "fix demo"), table, "Illegal fix demo command argument: {word}")
    with pytest.raises(LammpsError, match=r"^Illegal fix demo vel command: missing"):
        options(Words(["vel", "1"], "fix demo"), table, "x {word}")


def test_choice():
    assert Words(["in"], "region").choice(("in", "out"), "Illegal side: {word}") == "in"
    with pytest.raises(LammpsError, match="^Illegal side: up$"):
        Words(["up"], "region").choice(("in", "out"), "Illegal side: {word}")


def test_options_unknown_may_depend_on_the_word():
    def unknown(word):
        return LammpsError(f"{word} is not modelled" if word == "far" else f"Unknown: {word}")
    with pytest.raises(LammpsError, match="^far is not modelled$"):
        options(Words(["far"], "fix demo"), {}, unknown)
    with pytest.raises(LammpsError, match="^Unknown: near$"):
        options(Words(["near"], "fix demo"), {}, unknown)


def test_options_or_hands_other_words_over_in_place():
    from pylmp.arguments import options_or
    seen = []

    def other(words):
        seen.append(words.ahead())
        words.take(2)
    options_or(Words(["rate", "3", "own", "1", "rate", "4"], "fix demo"),
               {"rate": lambda w: seen.append(w.float())}, other)
    assert seen == [3.0, ["own", "1", "rate", "4"], 4.0]


def test_option_count_reports_words_read_or_zero():
    from pylmp.arguments import option_count
    table = {"scale": lambda w: w.logical("dump_modify scale")}
    assert option_count(["scale", "no", "image", "yes"], table, "dump_modify") == 2
    assert option_count(["image", "yes"], table, "dump_modify") == 0
    with pytest.raises(LammpsError, match=r"^Illegal dump_modify scale command: missing"):
        option_count(["scale"], table, "dump_modify")


def test_value_stores_one_converted_word():
    from pylmp.arguments import value
    settings = {"start": None, "pre": True}
    table = {"start": value(settings, "start", Words.int, "run start"),
             "pre": value(settings, "pre", Words.logical, "run pre")}
    options(Words(["pre", "no", "start", "5"], "run"), table, "Unknown run keyword: {word}")
    assert settings == {"start": 5, "pre": False}
    with pytest.raises(LammpsError, match=r"^Illegal run start command: missing"):
        options(Words(["start"], "run"), table, "Unknown run keyword: {word}")
