"""Atom-style formulas (src/variable.cpp: evaluate() with a parse tree, collapse_tree(),
eval_tree()): the formula is parsed once by grammar/expression.lark and compiled into closures
that evaluate it for many atoms at once with numpy.

A node is called as ``node(ev, rows)`` with ``rows`` the indices of the atoms it is evaluated
for, and returns a float (LAMMPS's VALUE node: the same for every atom, folded as
collapse_tree folds it) or an array with one value per row. Per-atom arithmetic is IEEE double
element by element, as eval_tree's; the libm functions (pow, exp, sin, ...) go through numba
ufuncs calling the C library, so they round as LAMMPS's calls do (numpy's SIMD versions need
not). Conditional nodes (ternary, &&, ||) evaluate an operand only for the atoms that reach
it, so a domain error in a branch not taken stays silent, as in eval_tree."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from ..errors import LammpsError
from . import expression as ex
from .expression import FormulaError

if TYPE_CHECKING:
    import lark

AtomNode = Callable[[object, np.ndarray], object]

# per-atom vectors an atom-style formula names bare (variable.cpp is_atom_vector)
ATOM_VECTORS = ("id", "mass", "type", "mol", "radius", "q", "x", "y", "z", "vx", "vy", "vz",
                "fx", "fy", "fz")

_UFUNCS: dict[str, Callable] = {}


def _libm(name: str) -> Callable:
    """A numba ufunc applying C's ``name`` element-wise (built on first use)."""
    fn = _UFUNCS.get(name)
    if fn is None:
        import numba

        scalar = {"pow": math.pow, "exp": math.exp, "log": math.log, "log10": math.log10,
                  "sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin,
                  "acos": math.acos, "atan": math.atan, "atan2": math.atan2}[name]
        if name in ("pow", "atan2"):
            def two(a, b):
                return scalar(a, b)
            fn = numba.vectorize(["float64(float64, float64)"], nopython=True)(two)
        else:
            def one(a):
                return scalar(a)
            fn = numba.vectorize(["float64(float64)"], nopython=True)(one)
        _UFUNCS[name] = fn
    return fn


def _is_value(v) -> bool:
    return not isinstance(v, np.ndarray)


def _one(message: str) -> LammpsError:
    """An error LAMMPS raises with error->one from eval_tree/collapse_tree (no variable name)."""
    return LammpsError(message)


# -- per-atom operations ----------------------------------------------------------------------

def _elementwise(op: str, a, b):
    """a op b for a VALUE and/or per-atom operands, with eval_tree's checks."""
    if op == "add":
        return a + b
    if op == "sub":
        return a - b
    if op == "mul":
        return a * b
    if op == "div":
        if np.any(np.asarray(b) == 0.0):
            raise _one("Divide by 0 in variable formula")
        return a / b if not (_is_value(a) and _is_value(b)) else float(a) / float(b)
    if op == "mod":
        if np.any(np.asarray(b) == 0.0):
            raise _one("Modulo 0 in variable formula")
        if _is_value(a) and _is_value(b):
            return ex.c_fmod(a, b)
        return np.fmod(a, b)
    if op == "pow":
        if np.any(np.asarray(b) == 0.0):
            raise _one("Power by 0 in variable formula")
        if _is_value(a) and _is_value(b):
            return ex.c_pow(a, b)
        return _libm("pow")(np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64))
    compare = {"eq": np.equal, "ne": np.not_equal, "lt": np.less, "le": np.less_equal,
               "gt": np.greater, "ge": np.greater_equal}[op]
    result = compare(a, b)
    return float(result) if _is_value(a) and _is_value(b) else result.astype(np.float64)


def _sized(v, n: int) -> np.ndarray:
    return np.full(n, v) if _is_value(v) else v


def _lammps_round(x):
    if _is_value(x):
        return ex.lammps_round(x)
    fl = np.floor(x)
    return np.where(x - fl >= 0.5, np.ceil(x), fl)


def _checked(name: str, x):
    arr = np.asarray(x)
    if name == "sqrt" and np.any(arr < 0.0):
        raise _one("Sqrt of negative value in variable formula")
    if name in ("ln", "log") and np.any(arr <= 0.0):
        raise _one("Log of zero/negative value in variable formula")
    if name == "asin" and np.any((arr < -1.0) | (arr > 1.0)):
        raise _one("Arcsin of invalid value in variable formula")
    if name == "acos" and np.any((arr < -1.0) | (arr > 1.0)):
        raise _one("Arccos of invalid value in variable formula")


_LIBM_OF = {"exp": "exp", "ln": "log", "log": "log10", "sin": "sin", "cos": "cos",
            "tan": "tan", "asin": "asin", "acos": "acos", "atan": "atan"}


def _unary(name: str, x):
    _checked(name, x)
    if _is_value(x):
        return ex.PURE_FUNCTIONS[name][1](x)
    if name == "sqrt":
        return np.sqrt(x)
    if name == "abs":
        return np.fabs(x)
    if name == "ceil":
        return np.ceil(x)
    if name == "floor":
        return np.floor(x)
    if name == "round":
        return _lammps_round(x)
    if name == "sign":
        return np.where(x >= 0.0, 1.0, -1.0)
    return _libm(_LIBM_OF[name])(x)


# -- compilation ------------------------------------------------------------------------------

def _build(tree: lark.Tree, counter: dict) -> AtomNode:
    kind = tree.data
    children = tree.children
    if kind in ("add", "sub", "mul", "div", "mod", "pow", "eq", "ne", "lt", "le", "gt",
                "ge"):
        a, b = _build(children[0], counter), _build(children[1], counter)
        return lambda ev, rows: _elementwise(kind, a(ev, rows), b(ev, rows))
    if kind in ("and_", "or_"):
        a, b = _build(children[0], counter), _build(children[1], counter)
        return _short_circuit(kind, a, b)
    if kind == "xor":
        a, b = _build(children[0], counter), _build(children[1], counter)

        def xor(ev, rows):
            x, y = a(ev, rows), b(ev, rows)
            r = np.not_equal(np.equal(x, 0.0), np.equal(y, 0.0))
            return float(r) if _is_value(x) and _is_value(y) else r.astype(np.float64)
        return xor
    if kind == "neg":
        a = _build(children[0], counter)
        return lambda ev, rows: -a(ev, rows)
    if kind == "not_":
        a = _build(children[0], counter)

        def not_(ev, rows):
            x = a(ev, rows)
            return (1.0 if x == 0.0 else 0.0) if _is_value(x) else \
                np.equal(x, 0.0).astype(np.float64)
        return not_
    if kind == "number":
        value = ex._atof(str(children[0]))
        return lambda ev, rows: value
    if kind == "name":
        return _reference(str(children[0]))
    if kind == "indexed":
        word, inside, second = ex.split_indexed(str(children[0]))
        if second is not None:
            element = ex._element_reference(word, inside, second)
            return lambda ev, rows: element(ev)
        return _indexed(word, inside)
    if kind == "call":
        args = children[1].children if children[1] is not None else []
        return _call(str(children[0])[:-1], args, counter)
    raise ex._syntax()


def _short_circuit(kind: str, a: AtomNode, b: AtomNode) -> AtomNode:
    """&& and ||: the right operand is evaluated only for the atoms C's operator reaches."""
    def node(ev, rows):
        x = a(ev, rows)
        if _is_value(x):
            if (x != 0.0) == (kind == "or_"):
                return 1.0 if kind == "or_" else 0.0
            y = b(ev, rows)
            return np.not_equal(y, 0.0).astype(np.float64) if not _is_value(y) else \
                (1.0 if y != 0.0 else 0.0)
        decided = (x != 0.0) if kind == "or_" else (x == 0.0)
        out = np.where(decided, 1.0 if kind == "or_" else 0.0, 0.0)
        rest = ~decided
        if rest.any():
            y = _sized(b(ev, rows[rest]), int(rest.sum()))
            out[rest] = (y != 0.0).astype(np.float64)
        return out
    return node


def _reference(word: str) -> AtomNode:
    if word.startswith("v_"):
        name = word[2:]
        return lambda ev, rows: ev.atom_formula_variable(name, rows)
    if word.startswith("c_"):
        cid = word[2:]
        return lambda ev, rows: ev.atom_formula_compute(cid, 0, rows)
    if word.startswith("f_"):
        fid = word[2:]
        return lambda ev, rows: ev.atom_formula_fix(fid, 0, rows)
    if word in ATOM_VECTORS:
        return lambda ev, rows: ev.atom_vector(word)[rows]
    if word in ex.CONSTANTS:
        value = ex.CONSTANTS[word]
        return lambda ev, rows: value
    return lambda ev, rows: ev.keyword(word)


def _indexed(word: str, inside: str) -> AtomNode:
    index = ex._index(inside)
    if word.startswith("v_"):
        name = word[2:]
        return lambda ev, rows: ev.variable_element(name, index(ev))
    if word.startswith("c_"):
        cid = word[2:]
        return lambda ev, rows: ev.atom_formula_compute(cid, index(ev), rows)
    if word.startswith("f_"):
        fid = word[2:]
        return lambda ev, rows: ev.atom_formula_fix(fid, index(ev), rows)
    if word in ex.ATOM_VALUES:
        return lambda ev, rows: ev.atom_value(word, index(ev))
    raise FormulaError(f"Invalid thermo keyword '{word}' in variable formula")


def _mask_function(name: str, words: list[str]) -> AtomNode:
    def node(ev, rows):
        return ev.atom_mask(name, words, rows)
    return node


# functions whose arguments may be per-atom and whose equal-style implementation works on
# arrays unchanged (plain arithmetic on the step counters)
_ARRAY_SAFE = frozenset(("ramp", "vdisplace", "swiggle", "cwiggle"))


def _call(name: str, arg_trees: list, counter: dict) -> AtomNode:
    if name in ex.GROUP_FUNCTIONS:
        words = ex._id_arguments(arg_trees)
        if words is None or len(words) not in ex.GROUP_FUNCTIONS[name]:
            raise FormulaError("Invalid group function in variable formula")
        return lambda ev, rows: ev.group_function(name, words)
    if name in ("gmask", "rmask", "grmask"):
        words = ex._id_arguments(arg_trees)
        if words is None or len(words) != (2 if name == "grmask" else 1):
            raise FormulaError("Invalid special function in variable formula")
        return _mask_function(name, words)
    if name == "is_defined":
        words = ex._id_arguments(arg_trees)
        if words is None or len(words) != 2:
            raise FormulaError("Invalid is_defined() function in variable formula")
        kind, ident = words
        return lambda ev, rows: ev.is_defined(kind, ident)
    if not arg_trees and (name in ex.PURE_FUNCTIONS or name in ex.CONTEXT_FUNCTIONS
                          or name == "ternary"):
        raise ex._syntax()
    if name == "ternary":
        if len(arg_trees) != 3:
            raise ex._math_error()
        cond, yes, no = (_build(t, counter) for t in arg_trees)
        return _ternary(cond, yes, no)
    args = [_build(t, counter) for t in arg_trees]
    if name in ex.PURE_FUNCTIONS:
        nargs, fn = ex.PURE_FUNCTIONS[name]
        if len(args) != nargs:
            raise ex._math_error()
        if nargs == 1:
            (a,) = args
            return lambda ev, rows: _unary(name, a(ev, rows))
        a, b = args

        def atan2(ev, rows):
            y, x = a(ev, rows), b(ev, rows)
            if _is_value(y) and _is_value(x):
                return math.atan2(y, x)
            n = len(rows)
            return _libm("atan2")(_sized(y, n).astype(np.float64),
                                  _sized(x, n).astype(np.float64))
        return atan2
    if name in ("random", "normal"):
        if len(args) != 3:
            raise ex._math_error()
        counter["random"] = counter.get("random", 0) + 1
        return _random_node(name, args)
    if name in ex.CONTEXT_FUNCTIONS:
        nargs, fn = ex.CONTEXT_FUNCTIONS[name]
        if len(args) != nargs:
            raise ex._math_error()

        def context(ev, rows):
            values = [a(ev, rows) for a in args]
            if name not in _ARRAY_SAFE and not all(_is_value(v) for v in values):
                raise FormulaError(f"Function {name}() with per-atom arguments exists in "
                                   "LAMMPS formulas but is not modelled by pylmp")
            return fn(ev, *values)
        return context
    if name in ("sum", "min", "max", "ave", "trap", "slope", "sort", "rsort"):
        raise LammpsError("Invalid special function in variable formula")
    if name in ex.NOT_MODELLED_FUNCTIONS:
        raise FormulaError(f"Function {name}() exists in LAMMPS formulas but is not modelled "
                           "by pylmp")
    raise FormulaError(
        f"Invalid math/group/special/feature function '{name}()' in variable formula")


def _ternary(cond: AtomNode, yes: AtomNode, no: AtomNode) -> AtomNode:
    def node(ev, rows):
        c = cond(ev, rows)
        if _is_value(c):
            return yes(ev, rows) if c != 0.0 else no(ev, rows)
        take = c != 0.0
        out = np.empty(len(rows))
        if take.any():
            out[take] = yes(ev, rows[take])
        if (~take).any():
            out[~take] = no(ev, rows[~take])
        return out
    return node


def _random_node(name: str, args: list[AtomNode]) -> AtomNode:
    """random(lo,hi,seed) / normal(mu,sigma,seed): one draw per atom in atom order from the
    one per-atom Marsaglia generator, seeded (seed + rank 0) by its first use."""
    a, b, s = args

    def node(ev, rows):
        x, y = a(ev, rows), b(ev, rows)
        if name == "normal" and np.any(np.asarray(y) < 0.0):
            raise _one("Invalid math function in variable formula")
        seed = s(ev, rows)
        first = seed if _is_value(seed) else (seed[0] if len(seed) else 1.0)
        generator = ev.random_atom(ex._int(first))
        draws = generator.uniform_many(len(rows)) if name == "random" else \
            generator.gaussian_many(len(rows))
        if name == "random":
            return draws * (y - x) + x
        return x + y * draws
    return node


# -- the public entry point -------------------------------------------------------------------

_PARSER = None
_CACHE: dict[str, AtomNode] = {}


def compile_atom_formula(text: str) -> AtomNode:
    """The per-atom evaluator of formula ``text`` (cached by text)."""
    global _PARSER
    node = _CACHE.get(text)
    if node is not None:
        return node
    if _PARSER is None:
        from .grammars import parser

        _PARSER = parser("expression.lark")
    import lark

    try:
        tree = _PARSER.parse(text)
    except lark.exceptions.LarkError:
        raise ex._syntax() from None
    counter: dict = {}
    node = _build(tree, counter)
    if counter.get("random", 0) > 1:
        raise FormulaError("More than one random()/normal() in an atom-style formula exists "
                           "in LAMMPS but is not modelled by pylmp")
    _CACHE[text] = node
    return node


def evaluate(ev, text: str, rows: np.ndarray) -> np.ndarray:
    """The formula's value for each atom of ``rows``."""
    value = compile_atom_formula(text)(ev, rows)
    return _sized(float(value), len(rows)) if _is_value(value) else \
        np.asarray(value, dtype=np.float64)
