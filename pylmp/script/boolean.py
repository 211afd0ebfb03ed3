"""The Boolean expression of the ``if`` command (src/variable.cpp evaluate_boolean()).

Unlike an equal-style formula it compares strings as well as numbers and has no arithmetic:
operands are numbers (which may start with '-') or words (letters, digits, underscores), and
the operators are ( ) ! == != < <= > >= && || |^ with the formula precedences, evaluated
left to right on an operator stack as LAMMPS does."""

from __future__ import annotations

import re

from ..errors import LammpsError
from .expression import _atof

_PRECEDENCE = {"done": 0, "||": 1, "|^": 1, "&&": 2, "==": 3, "!=": 3, "<": 4, "<=": 4,
               ">": 4, ">=": 4, "!": 8}
_NUMBER = re.compile(r"[0-9.]*([eE][+-]?[0-9]*)?")
_WORD = re.compile(r"[A-Za-z0-9_]*")
_WHITE = " \t\n\v\f\r"


def _syntax() -> LammpsError:
    return LammpsError("Invalid Boolean syntax in if command")


def evaluate_boolean(text: str) -> float:
    args: list[tuple[bool, float, str]] = []   # (is_string, number, string)
    ops: list[str] = []
    expect_arg = True
    i = 0
    n = len(text)
    while True:
        c = text[i] if i < n else ""
        i += 1
        if c and c in _WHITE:
            continue
        if c == "(":
            if not expect_arg:
                raise _syntax()
            expect_arg = False
            close = _matching_paren(text, i)
            args.append((False, evaluate_boolean(text[i:close]), ""))
            i = close + 1
        elif c and (c.isdigit() or c in ".-"):
            if not expect_arg:
                raise _syntax()
            expect_arg = False
            m = _NUMBER.match(text, i)
            args.append((False, _atof_signed(text[i - 1: m.end()]), ""))
            i = m.end()
        elif c and c.isalpha() and c.isascii():
            if not expect_arg:
                raise _syntax()
            expect_arg = False
            m = _WORD.match(text, i)
            args.append((True, 0.0, text[i - 1: m.end()]))
            i = m.end()
        elif c == "" or c in "<>=!&|":
            nxt = text[i] if i < n else ""
            if c == "":
                op = "done"
            elif c == "=":
                if nxt != "=":
                    raise _syntax()
                op, i = "==", i + 1
            elif c == "!":
                op, i = ("!=", i + 1) if nxt == "=" else ("!", i)
            elif c in "<>":
                op, i = (c + "=", i + 1) if nxt == "=" else (c, i)
            elif c == "&":
                if nxt != "&":
                    raise _syntax()
                op, i = "&&", i + 1
            elif c == "|":
                if nxt not in ("|", "^"):
                    raise _syntax()
                op, i = c + nxt, i + 1
            if op == "!" and expect_arg:
                ops.append(op)
                continue
            if expect_arg:
                raise _syntax()
            expect_arg = True
            while ops and _PRECEDENCE[ops[-1]] >= _PRECEDENCE[op]:
                _apply(ops.pop(), args)
            if op == "done":
                break
            ops.append(op)
        else:
            raise _syntax()
    if ops or len(args) != 1:
        raise _syntax()
    if args[0][0]:
        raise LammpsError("If command boolean cannot be single string")
    return args[0][1]


def _atof_signed(token: str) -> float:
    if token.startswith("-"):
        return -_atof(token[1:])
    return _atof(token)


def _matching_paren(text: str, start: int) -> int:
    depth = 1
    for k in range(start, len(text)):
        if text[k] == "(":
            depth += 1
        elif text[k] == ")":
            depth -= 1
            if depth == 0:
                return k
    raise LammpsError("Invalid Boolean syntax in if command")


def _apply(op: str, args: list) -> None:
    s2, v2, t2 = args.pop()
    if op == "!":
        if s2:
            raise LammpsError("If command boolean not cannot operate on string")
        args.append((False, 1.0 if v2 == 0.0 else 0.0, ""))
        return
    s1, v1, t1 = args.pop()
    if op in ("==", "!="):
        if s1 != s2:
            raise LammpsError("If command boolean is comparing string to number")
        equal = (t1 == t2) if s1 else (v1 == v2)
        result = equal if op == "==" else not equal
    else:
        if s1 or s2:
            raise LammpsError("If command boolean can only operate on numbers")
        result = {
            "<": v1 < v2, "<=": v1 <= v2, ">": v1 > v2, ">=": v1 >= v2,
            "&&": v1 != 0.0 and v2 != 0.0, "||": v1 != 0.0 or v2 != 0.0,
            "|^": (v1 == 0.0) != (v2 == 0.0),
        }[op]
    args.append((False, 1.0 if result else 0.0, ""))
