"""Random deck text never escapes as anything but pylmp's own error (or a quit): no Python
exception, whatever the input. The interpreter runs in-process, in a scratch directory."""

from __future__ import annotations

import io

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pylmp.errors import LammpsError, QuitSignal
from pylmp.interpreter import Interpreter
from pylmp.output.log import Output

WORDS = ["variable", "print", "if", "then", "elif", "else", "next", "jump", "SELF", "label",
         "include", "log", "echo", "clear", "quit", "index", "loop", "equal", "string",
         "format", "internal", "delete", "pad", "screen", "file", "append", "none", "both",
         "a", "b", "x", "1", "0", "-2", "3.5", "1e3", "v_a", "v_b", "c_x", "f_y", "sqrt(",
         "ternary(", "random(", "(", ")", ",", "+", "-", "*", "/", "^", "%", "==", "<", "&&",
         "||", "!", "$a", "${b}", "$(", "$(1/3:%.3f)", '"', "'", '"""', "#", "&", "\n",
         "units", "lj", "region", "box", "block", "create_box", "run", "processors",
         "partition", "yes", "timestep", "step", "atoms"]

fragments = st.lists(st.sampled_from(WORDS) | st.text(max_size=4), max_size=25)
decks = fragments.map(" ".join) | st.text(max_size=80)


# the front end's own commands: an "Internal error" (a Python exception turned into an ERROR
# line) in reading a line or in one of these is a front-end bug
FRONT_END = ("reading the command", "command variable", "command print", "command if",
             "command next", "command jump", "command label", "command include",
             "command log", "command echo", "command clear", "command quit",
             "command processors", "command partition")


def _run(text: str) -> None:
    lmp = Interpreter(output=Output(screen=io.StringIO(), log=io.StringIO()))
    try:
        lmp.commands_string(text)
    except QuitSignal:
        pass
    except LammpsError as err:
        assert not err.message.startswith(tuple(f"Internal error in {w}:" for w in FRONT_END)), \
            err.message


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow,
          HealthCheck.function_scoped_fixture])
@given(text=decks)
def test_random_text_only_raises_pylmp_errors(text, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _run(text)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow,
          HealthCheck.function_scoped_fixture])
@given(text=st.lists(fragments.map(" ".join), max_size=8).map("\n".join))
def test_random_multiline_decks_only_raise_pylmp_errors(text, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _run(text)


FORMULA_PIECES = ["1", "0", "2.5", "-", "+", "*", "/", "%", "^", "(", ")", ",", "<", "<=",
                  "==", "!=", "&&", "||", "|^", "!", "sqrt(", "exp(", "ln(", "log(",
                  "atan2(", "ternary(", "random(", "normal(", "ceil(", "round(", "stride(",
                  "logfreq3(", "v_a", "v_s", "v_nope", "c_x", "x[1]", "count(all)", "PI", "1e308",
                  "1e-308", "step", "[", "]", "v_a[2]", " "]


@settings(max_examples=400, deadline=None)
@given(pieces=st.lists(st.sampled_from(FORMULA_PIECES), min_size=1, max_size=14))
def test_random_formulas_give_a_number_or_a_pylmp_error(pieces):
    lmp = Interpreter(output=Output(screen=io.StringIO(), log=io.StringIO()))
    lmp.commands_string("variable a equal 3\nvariable s string abc")
    try:
        value = lmp.evaluate("".join(pieces))
    except LammpsError:
        return
    assert isinstance(value, float)
