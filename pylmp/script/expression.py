"""Equal-style formulas (src/variable.cpp evaluate()): grammar/expression.lark parses a formula
once into a tree of closures; each evaluation calls the tree with a context that answers
references (v_name, c_ID, f_ID, thermo keywords, atom values, group functions).

Arithmetic is IEEE double as in C: an invalid operation gives NaN and an overflow infinity
(Python would raise), and LAMMPS's own checks (divide by 0, log of a negative, ...) raise its
messages."""

from __future__ import annotations

import math
import re
from typing import TYPE_CHECKING, Callable

from ..errors import LammpsError
from .grammars import parser

if TYPE_CHECKING:
    import lark

Node = Callable[["object"], float]

VERSION = 20250722   # the LAMMPS release whose input syntax pylmp reads

CONSTANTS = {"PI": math.pi, "version": float(VERSION), "yes": 1.0, "no": 0.0, "on": 1.0,
             "off": 0.0, "true": 1.0, "false": 0.0}

# per-atom properties an equal-style formula may ask of one atom: x[12], mass[3], ...
ATOM_VALUES = ("id", "mass", "type", "mol", "radius", "q", "x", "y", "z", "vx", "vy", "vz",
               "fx", "fy", "fz")

_DEFAULT_NAN = -math.nan   # the NaN an invalid x86 operation produces (sign bit set)


class FormulaError(LammpsError):
    """An error of formula evaluation; the variable being evaluated prefixes its name once
    ("Variable a: Divide by 0 in variable formula"), as LAMMPS's print_var_error does."""

    def __init__(self, message: str):
        super().__init__(message)
        self.variable_named = False


def _syntax() -> FormulaError:
    return FormulaError("Invalid syntax in variable formula")


def _math_error() -> FormulaError:
    return FormulaError("Invalid math function in variable formula")


def _atof(text: str) -> float:
    """C's atof(): the value of the longest numeric prefix (LAMMPS reads '1.2.3' as 1.2)."""
    m = re.match(r"(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", text)
    return float(m.group(0)) if m else 0.0


# -- C semantics for the operations Python refuses ------------------------------------------

def c_pow(x: float, y: float) -> float:
    try:
        return math.pow(x, y)
    except ValueError:
        return _DEFAULT_NAN
    except OverflowError:
        odd_integer = y == math.floor(y) and math.fmod(y, 2.0) != 0.0
        return -math.inf if x < 0 and odd_integer else math.inf


def _c_unary(fn: Callable[[float], float]) -> Callable[[float], float]:
    def wrapped(x: float) -> float:
        try:
            return fn(x)
        except ValueError:
            return _DEFAULT_NAN
        except OverflowError:
            return math.inf

    return wrapped


c_exp = _c_unary(math.exp)
c_sin = _c_unary(math.sin)
c_cos = _c_unary(math.cos)
c_tan = _c_unary(math.tan)


def c_fmod(x: float, y: float) -> float:
    try:
        return math.fmod(x, y)
    except ValueError:
        return _DEFAULT_NAN


def c_ceil(x: float) -> float:
    if not math.isfinite(x):
        return x
    r = float(math.ceil(x))
    return math.copysign(r, x) if r == 0.0 else r


def c_floor(x: float) -> float:
    if not math.isfinite(x):
        return x
    r = float(math.floor(x))
    return math.copysign(r, x) if r == 0.0 else r


def lammps_round(x: float) -> float:
    """LAMMPS's MYROUND: halves go up (round(-2.5) = -2)."""
    return c_ceil(x) if (x - c_floor(x)) >= 0.5 else c_floor(x)


# -- math functions: name -> (number of arguments, implementation on the values) ---------------

def _sqrt(x):
    if x < 0.0:
        raise FormulaError("Sqrt of negative value in variable formula")
    return math.sqrt(x)


def _ln(x):
    if x <= 0.0:
        raise FormulaError("Log of zero/negative value in variable formula")
    return math.log(x)


def _log10(x):
    if x <= 0.0:
        raise FormulaError("Log of zero/negative value in variable formula")
    return math.log10(x)


def _asin(x):
    if x < -1.0 or x > 1.0:
        raise FormulaError("Arcsin of invalid value in variable formula")
    return math.asin(x)


def _acos(x):
    if x < -1.0 or x > 1.0:
        raise FormulaError("Arccos of invalid value in variable formula")
    return math.acos(x)


def _sign(x):
    return 1.0 if x >= 0.0 else -1.0


PURE_FUNCTIONS: dict[str, tuple[int, Callable]] = {
    "sqrt": (1, _sqrt), "exp": (1, c_exp), "ln": (1, _ln), "log": (1, _log10),
    "abs": (1, math.fabs), "sin": (1, c_sin), "cos": (1, c_cos), "tan": (1, c_tan),
    "asin": (1, _asin), "acos": (1, _acos), "atan": (1, math.atan), "atan2": (2, math.atan2),
    "ceil": (1, c_ceil), "floor": (1, c_floor), "round": (1, lammps_round), "sign": (1, _sign),
}


def _int(x: float) -> int:
    """static_cast<int> of a double: truncation toward zero; x86 gives INT_MIN for values an
    int cannot hold (and NaN)."""
    if not -2147483649.0 < x < 2147483648.0:
        return -2147483648
    return int(x)


def _random(ev, lo, hi, seed):
    return ev.random_equal(_int(seed)).uniform() * (hi - lo) + lo


def _normal(ev, mu, sigma, seed):
    if sigma < 0.0:
        raise _math_error()
    return mu + sigma * ev.random_equal(_int(seed)).gaussian()


def _ramp(ev, x, y):
    if not ev.in_run():
        return x       # LAMMPS's ramp between runs has not begun
    step, begin, end = ev.run_window()
    delta = float(step - begin)
    if delta != 0.0:
        delta /= end - begin
    return x + delta * (y - x)


def _stagger(ev, x, y):
    a, b = _int(x), _int(y)
    if a <= 0 or b <= 0 or a <= b:
        raise _math_error()
    step = ev.ntimestep()
    lower = step // a * a
    return float(lower + b) if step - lower < b else float(lower + a)


def _logfreq(ev, x, y, z):
    a, b, c = _int(x), _int(y), _int(z)
    if a <= 0 or b <= 0 or c <= 0 or b >= c:
        raise _math_error()
    step = ev.ntimestep()
    if step < a:
        return float(a)
    lower = a
    while step >= c * lower:
        lower *= c
    multiple = step // lower
    return float((multiple + 1) * lower) if multiple < b else float(lower * c)


def _logfreq2(ev, x, y, z):
    a, b, c = _int(x), _int(y), _int(z)
    if a <= 0 or b <= 0 or c <= 0:
        raise _math_error()
    step = ev.ntimestep()
    if step < a:
        return float(a)
    value = float(a)
    delta = a * (c - 1.0) / b
    count = 0
    while step >= value:
        value += delta
        count += 1
        if count % b == 0:
            delta *= c
    return c_ceil(value)


def _logfreq3(ev, x, y, z):
    a, b, c = _int(x), _int(y), _int(z)
    if a <= 0 or b <= 1 or c <= 0 or c - a + 1 < b:
        raise _math_error()
    step = ev.ntimestep()
    value = float(a)
    if step >= a:
        logsp = float(a)
        factor = c_pow(float(c) / a, 1.0 / (b - 1))
        linsp = a
        while step >= value:
            logsp *= factor
            linsp += 1
            if linsp > logsp:
                value = float(linsp)
            else:
                up = c_ceil(logsp)
                value = up - (int(up) - 1) // c
    if step > c:
        raise LammpsError("Calls to variable exceeded limit")
    return value


# what stride() returns once its steps are over: the largest double below 2^63
MAXBIGINT_DOUBLE = 9223372036854774784.0


def _stride(ev, x, y, z):
    a, b, c = _int(x), _int(y), _int(z)
    if a < 0 or b < 0 or c <= 0 or a > b:
        raise _math_error()
    step = ev.ntimestep()
    if step < a:
        return float(a)
    if step < b:
        value = float(a + (step - a) // c * c + c)
        return MAXBIGINT_DOUBLE if value > b else value
    return MAXBIGINT_DOUBLE


def _stride2(ev, x1, x2, x3, x4, x5, x6):
    a, b, c, d, e, f = (_int(v) for v in (x1, x2, x3, x4, x5, x6))
    if a < 0 or b < 0 or c <= 0 or a > b or d < 0 or e < 0 or f <= 0 or d > e \
            or d < a or e > b:
        raise _math_error()
    step = ev.ntimestep()
    if step < a:
        return float(a)
    if step >= b:
        return MAXBIGINT_DOUBLE
    if step < d or step > e:
        istep = a + (step - a) // c * c + c
        if step < d and istep > d:
            istep = d
        return float(istep)
    istep = d + (step - d) // f * f + f
    if istep > e:
        istep = a + (e - a) // c * c + c
        if istep > b:
            return MAXBIGINT_DOUBLE
    return float(istep)


def _vdisplace(ev, x, y):
    step, begin, _ = ev.run_window()
    return x + y * (step - begin) * ev.dt()


def _swiggle(ev, x, y, period):
    if period == 0.0:
        raise _math_error()
    step, begin, _ = ev.run_window()
    omega = 2.0 * math.pi / period
    return x + y * c_sin(omega * (step - begin) * ev.dt())


def _cwiggle(ev, x, y, period):
    if period == 0.0:
        raise _math_error()
    step, begin, _ = ev.run_window()
    omega = 2.0 * math.pi / period
    return x + y * (1.0 - c_cos(omega * (step - begin) * ev.dt()))


CONTEXT_FUNCTIONS: dict[str, tuple[int, Callable]] = {
    "random": (3, _random), "normal": (3, _normal), "ramp": (2, _ramp),
    "stagger": (2, _stagger), "logfreq": (3, _logfreq), "logfreq2": (3, _logfreq2),
    "logfreq3": (3, _logfreq3), "stride": (3, _stride), "stride2": (6, _stride2),
    "vdisplace": (2, _vdisplace), "swiggle": (3, _swiggle),
    "cwiggle": (3, _cwiggle),
}

# LAMMPS formula functions pylmp does not model (special, feature and other group functions)
NOT_MODELLED_FUNCTIONS = frozenset("""
sum min max ave trap slope sort rsort gmask rmask grmask next is_active is_available
is_defined_label is_file is_os extract_setting label2type is_typelabel charge gyration angmom
torque inertia omega
""".split())

# group functions: name -> allowed argument counts (group, [dim,] [region])
GROUP_FUNCTIONS = {"count": (1, 2), "mass": (1, 2), "xcm": (2, 3), "vcm": (2, 3),
                   "fcm": (2, 3), "bound": (2, 3), "ke": (1, 2)}


# -- compilation of a parse tree into closures ------------------------------------------------

def _div(x, y):
    if y == 0.0:
        raise FormulaError("Divide by 0 in variable formula")
    return x / y


def _mod(x, y):
    if y == 0.0:
        raise FormulaError("Modulo 0 in variable formula")
    return c_fmod(x, y)


def _pow(x, y):
    if y == 0.0:
        return 1.0
    if x == 0.0 and y < 0.0:
        raise FormulaError("Invalid power expression in variable formula")
    return c_pow(x, y)


BINARY: dict[str, Callable[[float, float], float]] = {
    "or_": lambda x, y: 1.0 if (x != 0.0 or y != 0.0) else 0.0,
    "xor": lambda x, y: 1.0 if ((x == 0.0) != (y == 0.0)) else 0.0,
    "and_": lambda x, y: 1.0 if (x != 0.0 and y != 0.0) else 0.0,
    "eq": lambda x, y: 1.0 if x == y else 0.0,
    "ne": lambda x, y: 1.0 if x != y else 0.0,
    "lt": lambda x, y: 1.0 if x < y else 0.0,
    "le": lambda x, y: 1.0 if x <= y else 0.0,
    "gt": lambda x, y: 1.0 if x > y else 0.0,
    "ge": lambda x, y: 1.0 if x >= y else 0.0,
    "add": lambda x, y: x + y,
    "sub": lambda x, y: x - y,
    "mul": lambda x, y: x * y,
    "div": _div,
    "mod": _mod,
    "pow": _pow,
}


def _build(tree: lark.Tree) -> Node:
    """The closure evaluating one node of the parse tree."""
    kind = tree.data
    children = tree.children
    if kind in BINARY:
        op = BINARY[kind]
        a, b = _build(children[0]), _build(children[1])
        return lambda ev: op(a(ev), b(ev))
    if kind == "neg":
        a = _build(children[0])
        return lambda ev: -a(ev)
    if kind == "not_":
        a = _build(children[0])
        return lambda ev: 1.0 if a(ev) == 0.0 else 0.0
    if kind == "number":
        value = _atof(str(children[0]))
        return lambda ev: value
    if kind == "name":
        return _reference(str(children[0]))
    if kind == "indexed":
        word, inside, second = split_indexed(str(children[0]))
        if second is not None:
            return _element_reference(word, inside, second)
        return _indexed_reference(word, inside)
    if kind == "call":
        args = children[1].children if children[1] is not None else []
        return _call(str(children[0])[:-1], args)
    raise _syntax()


def _lazy(tree: lark.Tree) -> Node:
    """A node built the first time it is evaluated."""
    built: list[Node] = []

    def node(ev):
        if not built:
            built.append(_build(tree))
        return built[0](ev)

    return node


def _reference(word: str) -> Node:
    if word.startswith("v_"):
        name = word[2:]
        return lambda ev: ev.variable_scalar(name)
    if word.startswith("c_"):
        cid = word[2:]
        return lambda ev: ev.compute_scalar(cid)
    if word.startswith("f_"):
        fid = word[2:]
        return lambda ev: ev.fix_scalar(fid)
    if word in CONSTANTS:
        value = CONSTANTS[word]
        return lambda ev: value
    if word in ATOM_VALUES:
        def atom_vector(ev):
            raise FormulaError("Atom vector in equal-style variable formula")
        return atom_vector
    return lambda ev: ev.keyword(word)


def _index(text: str) -> Callable[[object], int]:
    """The index between brackets: a positive integer, or v_name evaluated as an integer."""
    if text.startswith("v_"):
        name = text[2:]
        if not re.fullmatch(r"[A-Za-z0-9_]*", name):
            raise FormulaError(
                "Variable name between brackets must be alphanumeric or underscore characters")

        def from_variable(ev):
            index = _int(_atof(ev.variable_text(name)))
            if index <= 0:
                raise FormulaError("Index between variable brackets must be positive")
            return index
        return from_variable
    if text == "":
        raise FormulaError("Empty brackets in variable")
    if not text.isdigit():
        raise FormulaError("Non digit character between brackets in variable")
    index = int(text)
    if index == 0:
        raise FormulaError("Index between variable brackets must be positive")
    return lambda ev: index


def split_indexed(text: str) -> tuple[str, str, str | None]:
    """name[i] or name[i][j]: the name and the text between each pair of brackets."""
    bracket = text.index("[")
    word, rest = text[:bracket], text[bracket + 1:]
    first, _, rest = rest.partition("]")
    second = rest[1:-1] if rest else None
    return word, first, second


def _element_reference(word: str, inside: str, second: str) -> Node:
    """c_ID[i][j] and f_ID[i][j]: an element of a global array."""
    index1, index2 = _index(inside), _index(second)
    if word.startswith("c_"):
        cid = word[2:]
        return lambda ev: ev.compute_array_element(cid, index1(ev), index2(ev))
    if word.startswith("f_"):
        fid = word[2:]
        return lambda ev: ev.fix_array_element(fid, index1(ev), index2(ev))
    raise _syntax()


def _indexed_reference(word: str, inside: str) -> Node:
    index = _index(inside)
    if word.startswith("v_"):
        name = word[2:]
        return lambda ev: ev.variable_element(name, index(ev))
    if word.startswith("c_"):
        cid = word[2:]
        return lambda ev: ev.compute_element(cid, index(ev))
    if word.startswith("f_"):
        fid = word[2:]
        return lambda ev: ev.fix_element(fid, index(ev))
    if word in ATOM_VALUES:
        return lambda ev: ev.atom_value(word, index(ev))
    raise FormulaError(f"Invalid thermo keyword '{word}' in variable formula")


def _call(name: str, arg_trees: list) -> Node:
    if name in GROUP_FUNCTIONS:
        words = _id_arguments(arg_trees)
        if words is None or len(words) not in GROUP_FUNCTIONS[name]:
            raise FormulaError("Invalid group function in variable formula")
        return lambda ev: ev.group_function(name, words)
    if name == "is_defined":
        words = _id_arguments(arg_trees)
        if words is None or len(words) != 2:
            raise FormulaError("Invalid is_defined() function in variable formula")
        kind, ident = words
        return lambda ev: ev.is_defined(kind, ident)
    if not arg_trees and (name in PURE_FUNCTIONS or name in CONTEXT_FUNCTIONS
                          or name == "ternary"):
        raise _syntax()   # LAMMPS evaluates the empty argument text
    if name == "ternary":
        if len(arg_trees) != 3:
            raise _math_error()
        # LAMMPS reads only the branch it takes: an error in the other never shows
        cond, yes, no = _build(arg_trees[0]), _lazy(arg_trees[1]), _lazy(arg_trees[2])
        return lambda ev: yes(ev) if cond(ev) != 0.0 else no(ev)
    args = [_build(t) for t in arg_trees]
    if name in PURE_FUNCTIONS:
        nargs, fn = PURE_FUNCTIONS[name]
        if len(args) != nargs:
            raise _math_error()
        if nargs == 1:
            (a,) = args
            return lambda ev: fn(a(ev))
        a, b = args
        return lambda ev: fn(a(ev), b(ev))
    if name in CONTEXT_FUNCTIONS:
        nargs, fn = CONTEXT_FUNCTIONS[name]
        if len(args) != nargs:
            raise _math_error()
        return lambda ev: fn(ev, *[a(ev) for a in args])
    if name in ("gmask", "rmask", "grmask"):
        raise FormulaError(f"{name.capitalize()} function in equal-style variable formula")
    if name in NOT_MODELLED_FUNCTIONS:
        raise FormulaError(f"Function {name}() exists in LAMMPS formulas but is not modelled "
                           "by pylmp")
    raise FormulaError(
        f"Invalid math/group/special/feature function '{name}()' in variable formula")


# -- the public entry point -------------------------------------------------------------------

_PARSER = None
_CACHE: dict[str, Node] = {}
_CACHE_LIMIT = 4096


def compile_formula(text: str) -> Node:
    """The evaluator of formula ``text`` (cached by text)."""
    node = _CACHE.get(text)
    if node is None:
        node = _compile(text)
        if len(_CACHE) >= _CACHE_LIMIT:
            _CACHE.clear()
        _CACHE[text] = node
    return node


_LITERAL = re.compile(r"[ \t\n\v\f\r]*[0-9.]+([eE][+-]?[0-9]*)?[ \t\n\v\f\r]*")


def _compile(text: str) -> Node:
    global _PARSER
    if _LITERAL.fullmatch(text):   # a lone number (often substituted in): no parse needed
        value = _atof(text.strip())
        return lambda ev: value
    if _PARSER is None:
        _PARSER = parser("expression.lark")
    import lark  # imported when a formula first needs parsing

    try:
        tree = _PARSER.parse(text)
    except lark.exceptions.LarkError:
        raise _syntax() from None
    return _build(tree)


def _id_arguments(arg_trees: list) -> list[str] | None:
    """The arguments of a call as plain words, for functions that take IDs (count(all))."""
    import lark

    names = []
    for arg in arg_trees:
        if isinstance(arg, lark.Tree) and arg.data in ("name", "number"):
            names.append(str(arg.children[0]))
        else:
            return None
    return names
