"""Variables (src/variable.cpp): their styles, the text they give $name, the values they give
formulas, ``next``, and the references a formula can make (the evaluation context).

Two ways to read an equal-style variable, as in LAMMPS: ``$a`` and ``v_a`` inside a formula go
through its text (%.15g, so v_a carries 15 significant digits); ``evaluate(name)`` (used by
fixes with v_ arguments) returns the full double.

Atom-style variables (``atom``) and ``atomfile`` variables give one value per atom:
``compute_atom(name, groupbit)`` evaluates the formula (pylmp.script.atom_formula) for the
atoms of a group, 0 for the others, as Variable::compute_atom; the context methods
``atom_*`` answer the formula's per-atom references."""

from __future__ import annotations

import os
import re
import time
from dataclasses import dataclass, field

from ..arguments import missing
from ..errors import LammpsError, more_info
from ..formatting import equal_text, variable_format_text
from ..numeric import inumeric, numeric
from .expression import FormulaError, compile_formula

_NAME = re.compile(r"[A-Za-z0-9_]+")
_DOUBLE = re.compile(r"^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*$")
_FORMAT = re.compile(r"%[0-9 ]*\.[0-9]+[efgEFG]")   # the whole format of a format variable

# styles whose values ``next`` steps through
_STEPPED = ("index", "loop", "file", "atomfile")
# styles a later definition replaces (the others keep their first definition)
_REPLACEABLE = ("string", "getenv", "equal", "internal", "timer", "format", "atom")
_NOT_MODELLED = ("vector", "python", "universe", "uloop")
_PER_ATOM = ("atom", "atomfile")


@dataclass
class Variable:
    name: str
    style: str
    values: list[str] = field(default_factory=list)   # index/world/string/getenv/file/format
    which: int = 0
    count: int = 0
    pad: int = 0
    formula: str = ""          # equal
    value: float = 0.0         # internal, timer
    reader: object = None      # file, atomfile: the open file being read
    ids: object = None         # atomfile: the atom IDs read, sorted
    per_atom: object = None    # atomfile: their values


def _normalize(value: float) -> float:
    """LAMMPS reports -0 as 0."""
    return value + 0.0 if value == 0.0 else value


def _named(err: LammpsError, name: str) -> LammpsError:
    if isinstance(err, FormulaError) and not err.variable_named:
        err.message = f"Variable {name}: {err.message}"
        err.args = (err.message,)
        err.variable_named = True
    return err


def _tagged(message: str, name: str) -> FormulaError:
    err = FormulaError(f"Variable {name}: {message}")
    err.variable_named = True
    return err


class Variables:
    def __init__(self, lmp):
        self.lmp = lmp
        self.table: dict[str, Variable] = {}
        self._in_progress: set[str] = set()
        self._random = None
        self._random_atom = None

    # -- what other code asks ----------------------------------------------------------------
    def exists(self, name: str) -> bool:
        return name in self.table

    def evaluate(self, name: str) -> float:
        """The value of equal-style (or internal) variable ``name`` at full precision."""
        var = self.table.get(name)
        if var is None:
            raise LammpsError(f"Variable name {name} does not exist")
        if var.style in ("internal", "timer"):
            return var.value
        if var.style != "equal":
            raise LammpsError(f"Variable {name} is not equal-style")
        return self._evaluate_equal(var)

    def is_equal_style(self, name: str) -> bool:
        var = self.table.get(name)
        return var is not None and var.style in ("equal", "internal", "timer")

    def compute_equal(self, formula: str) -> float:
        """An immediate variable $(formula)."""
        return _normalize(compile_formula(formula)(self))

    # -- the variable command --------------------------------------------------------------
    def command(self, args: list[str]) -> None:
        if len(args) < 2:
            raise missing("variable")
        name, style = args[0], args[1]
        if style == "delete":
            if len(args) != 2:
                raise LammpsError("Illegal variable delete command: expected 2 arguments but "
                                  f"found {len(args)}{more_info(3)}")
            self.table.pop(name, None)
            return
        existing = self.table.get(name)
        if existing is not None and style in _REPLACEABLE and existing.style != style:
            raise LammpsError(f"Cannot redefine variable {name} with a different style")
        define = getattr(self, "_define_" + style, None)
        if define is None:
            if style in _NOT_MODELLED:
                raise LammpsError(
                    f"Variable style {style} exists in LAMMPS but is not modelled by pylmp")
            raise LammpsError(f"Unknown variable style: {style}")
        var = define(name, args[2:], existing)
        if var is None:
            return
        if existing is None and not _NAME.fullmatch(name):
            raise LammpsError(
                f"Variable name '{name}' must have only letters, numbers, or underscores")
        self.table[name] = var

    def set_index(self, name: str, values: list[str]) -> None:
        """-var NAME V1 V2 ... on the command line: an index variable, which a later
        definition in the deck cannot replace."""
        self.command([name, "index", *values])

    @staticmethod
    def _expect(rest: list[str], n: int) -> None:
        if len(rest) != n:
            raise LammpsError(f"Illegal variable command: expected {n + 2} arguments but "
                              f"found {len(rest) + 2}{more_info(3)}")

    def _define_index(self, name, rest, existing):
        if not rest:
            raise missing("variable index")
        if existing is not None:
            return None
        return Variable(name, "index", values=list(rest), count=len(rest))

    def _define_loop(self, name, rest, existing):
        if not rest:
            raise missing("variable loop")
        if existing is not None:
            return None
        pad = rest[-1] == "pad"
        numbers = rest[:-1] if pad else rest
        if len(numbers) == 1:
            first, last = 1, inumeric(numbers[0])
            if last <= 0:
                raise LammpsError(f"Invalid variable loop argument: {last}")
        elif len(numbers) == 2:
            first, last = inumeric(numbers[0]), inumeric(numbers[1])
            if first > last:
                raise LammpsError(f"Illegal variable loop command: {first} > {last}")
            if last < 0:
                raise LammpsError(f"Invalid variable loop argument: {last}")
        else:
            raise LammpsError("Illegal variable loop command: too many arguments")
        return Variable(name, "loop", which=first - 1, count=last,
                        pad=len(str(last)) if pad else 0)

    def _define_world(self, name, rest, existing):
        if not rest:
            raise missing("variable world")
        if existing is not None:
            return None
        if len(rest) != 1:
            raise LammpsError(
                f"World variable count {len(rest)} doesn't match # of partitions 1")
        return Variable(name, "world", values=list(rest), count=1)

    def _define_string(self, name, rest, existing):
        self._expect(rest, 1)
        text = self.lmp.substitute(rest[0], echo=True)
        return Variable(name, "string", values=[text], count=1)

    def _define_getenv(self, name, rest, existing):
        self._expect(rest, 1)
        return Variable(name, "getenv", values=[rest[0]], count=1)

    def _define_file(self, name, rest, existing):
        self._expect(rest, 1)
        if existing is not None:
            return None
        reader = _open_variable_file("file", name, rest[0])
        value = _read_value(reader)
        if value is None:
            raise LammpsError(f"File variable {name} could not read value")
        return Variable(name, "file", values=[value], count=1, reader=reader)

    def _define_format(self, name, rest, existing):
        self._expect(rest, 2)
        target = self.table.get(rest[0])
        if target is None:
            raise LammpsError(f"Variable {name}: format variable {rest[0]} does not exist")
        if target.style not in ("equal", "internal", "timer"):
            raise LammpsError(
                f"Variable {name}: format variable {rest[0]} has incompatible style")
        if not _FORMAT.fullmatch(rest[1]):
            raise LammpsError("Incorrect conversion in format string")
        return Variable(name, "format", values=[rest[0], rest[1]], count=1)

    def _define_equal(self, name, rest, existing):
        if not rest:
            raise missing("variable equal")
        return Variable(name, "equal", formula=" ".join(rest), count=1)

    def _define_atom(self, name, rest, existing):
        if not rest:
            raise LammpsError("Illegal variable atom command: missing argument(s)")
        return Variable(name, "atom", formula=" ".join(rest), count=1)

    def _define_atomfile(self, name, rest, existing):
        self._expect(rest, 1)
        if existing is not None:
            return None
        reader = _open_variable_file("atomfile", name, rest[0])
        var = Variable(name, "atomfile", count=1, reader=reader)
        if not self._read_atomfile(var):
            raise LammpsError("Atomfile variable could not read values")
        return var

    def _read_atomfile(self, var: Variable) -> bool:
        """The next set of an atomfile variable (VarReader::read_peratom): a count, then that
        many 'ID value' lines; atoms not listed get 0. False at the end of the file."""
        import numpy as np

        count = _read_value(var.reader)
        if count is None:
            return False
        n = inumeric(count.split()[0])
        ids = np.zeros(n, dtype=np.int64)
        per_atom = np.zeros(n)
        for k in range(n):
            line = _read_value(var.reader)
            words = line.split() if line is not None else []
            if len(words) != 2:
                raise LammpsError(f"Invalid atomfile line '{line or ''}'")
            ids[k] = inumeric(words[0])
            per_atom[k] = numeric(words[1])
            if ids[k] <= 0 or ids[k] > self.lmp.system.atoms.max_id():
                raise LammpsError(f"Invalid atom ID {ids[k]} in variable file")
        order = np.argsort(ids, kind="stable")
        var.ids, var.per_atom = ids[order], per_atom[order]
        return True

    def _define_internal(self, name, rest, existing):
        self._expect(rest, 1)
        return Variable(name, "internal", value=numeric(rest[0]), count=1)

    def _define_timer(self, name, rest, existing):
        self._expect(rest, 0)
        return Variable(name, "timer", value=time.perf_counter() - self.lmp.start_time,
                        count=1)

    # -- next ---------------------------------------------------------------------------------
    def next(self, names: list[str]) -> bool:
        """Step every listed variable; True if one ran out (it is deleted, as in LAMMPS)."""
        if not names:
            raise missing("next")
        first = None
        for name in names:
            var = self.table.get(name)
            if var is None:
                raise LammpsError(f"Invalid variable '{name}' in next command")
            if first is None:
                first = var.style
            elif var.style != first:
                raise LammpsError("All variables in next command must have same style")
        if first not in _STEPPED:
            raise LammpsError(
                f"Variable {names[0]} has invalid style {first} for next command")
        exhausted = False
        for name in names:
            var = self.table[name]
            if var.style == "atomfile":
                if not self._read_atomfile(var):
                    var.reader.close()
                    exhausted = True
                    del self.table[name]
                continue
            if var.style == "file":
                value = _read_value(var.reader)
                if value is None:
                    var.reader.close()
                    exhausted = True
                    del self.table[name]
                else:
                    var.values[0] = value
                continue
            var.which += 1
            if var.which >= var.count:
                exhausted = True
                del self.table[name]
        return exhausted

    # -- text of a variable ($name) -----------------------------------------------------------
    def retrieve(self, name: str) -> str | None:
        var = self.table.get(name)
        if var is None or var.which >= var.count:
            return None
        style = var.style
        if style in ("index", "world", "string", "file"):
            return var.values[var.which if style == "index" else 0]
        if style == "loop":
            return str(var.which + 1).rjust(var.pad, "0")
        if style == "getenv":
            return os.environ.get(var.values[0], "")
        if style in ("internal", "timer"):
            return equal_text(var.value)
        if name in self._in_progress:
            raise _tagged("has a circular dependency", name)
        if style == "equal":
            return equal_text(_normalize(self._evaluate_equal(var)))
        if style == "format":
            return self._format(var)
        return None

    def _evaluate_equal(self, var: Variable) -> float:
        self._in_progress.add(var.name)
        try:
            return compile_formula(var.formula)(self)
        except LammpsError as err:
            raise _named(err, var.name) from None
        finally:
            self._in_progress.discard(var.name)

    def _format(self, var: Variable) -> str:
        ref, fmt = var.values
        target = self.table.get(ref)
        if target is None:
            raise LammpsError(f"Variable {var.name}: format variable {ref} does not exist")
        if target.style not in ("equal", "internal", "timer"):
            raise LammpsError(f"Variable {var.name}: format variable {ref} has incompatible style")
        self._in_progress.add(var.name)
        try:
            return variable_format_text(fmt, _normalize(self.evaluate(ref)))
        finally:
            self._in_progress.discard(var.name)

    # -- the evaluation context of formulas ---------------------------------------------------
    def variable_text(self, name: str) -> str:
        var = self.table.get(name)
        if var is None:
            raise FormulaError("Invalid variable name in variable formula")
        text = self.retrieve(name)
        if text is None:
            raise FormulaError("Invalid variable evaluation in variable formula")
        return text

    def variable_scalar(self, name: str) -> float:
        """v_name in a formula."""
        var = self.table.get(name)
        if var is None:
            raise FormulaError(f"Invalid variable reference v_{name} in variable formula")
        if name in self._in_progress:
            raise _tagged("has a circular dependency", name)
        if var.style in ("internal", "timer"):
            return var.value
        if var.style in _PER_ATOM:
            raise _tagged("Atom-style variable in equal-style variable formula", name)
        text = self.retrieve(name)
        if text is None:
            raise FormulaError("Invalid variable evaluation in variable formula")
        if not _DOUBLE.match(text):
            raise _tagged("Non-numeric variable value in variable formula", name)
        return float(text)

    def variable_element(self, name: str, index: int) -> float:
        """v_name[i] in a formula: only vector- and atom-style variables have elements."""
        var = self.table.get(name)
        if var is None:
            raise FormulaError(f"Invalid variable reference v_{name} in variable formula")
        if var.style in _PER_ATOM:
            import numpy as np

            atoms = self.lmp.system.atoms
            if index > atoms.max_id():
                raise FormulaError("Variable atom ID is too large")
            rows = np.flatnonzero(atoms.id[: atoms.n] == index)
            return float(self._all_atoms(name)[rows[0]]) if len(rows) else 0.0
        raise _tagged("Mismatched variable in variable formula", name)

    def _require_box(self) -> None:
        if not self.lmp.system.box.defined:
            raise FormulaError(
                f"Variable evaluation before simulation box is defined{more_info(30)}")

    def keyword(self, word: str) -> float:
        self._require_box()
        from ..registry import KEYWORDS

        fn = KEYWORDS.get(word)
        if fn is None:
            self.lmp.schedule   # building the output schedule registers the thermo keywords
            fn = KEYWORDS.get(word)
        if fn is None:
            raise FormulaError(f"Invalid thermo keyword '{word}' in variable formula")
        return float(fn(self.lmp))

    def _compute(self, cid: str):
        self._require_box()
        self.lmp.schedule   # the output schedule owns thermo_temp, thermo_press, thermo_pe
        compute = self.lmp.system.computes.get(cid)
        if compute is None:
            raise FormulaError(f"Invalid compute ID '{cid}' in variable formula")
        if not compute.initialized:
            raise FormulaError(
                "Variable formula compute cannot be invoked before initialization by a run")
        return compute

    def _current(self, compute, invoked: str, stored: str, compute_now):
        """LAMMPS's rule for a compute in a formula: a value already computed this step is
        used as stored (even between runs); otherwise it is computed now."""
        if getattr(compute, invoked, None) == self.lmp.system.ntimestep and \
                hasattr(compute, stored):
            return getattr(compute, stored)
        return compute_now()

    def compute_scalar(self, cid: str) -> float:
        compute = self._compute(cid)
        if not compute.scalar_flag:
            raise FormulaError("Mismatched compute in variable formula")
        return float(self._current(compute, "invoked_scalar", "scalar", compute.compute_scalar))

    def compute_element(self, cid: str, index: int) -> float:
        compute = self._compute(cid)
        if not compute.vector_flag:
            raise FormulaError("Mismatched compute in variable formula")
        variable_size = getattr(compute, "size_vector_variable", False)
        if index > compute.size_vector and not variable_size:
            raise FormulaError("Variable formula compute vector is accessed out-of-range")
        vector = self._current(compute, "invoked_vector", "vector", compute.compute_vector)
        if index > len(vector):
            raise FormulaError("Variable formula compute vector is accessed out-of-range")
        return float(vector[index - 1])

    def compute_array_element(self, cid: str, index1: int, index2: int) -> float:
        """c_ID[i][j]: an element of a compute's global array."""
        compute = self._compute(cid)
        if not getattr(compute, "array_flag", False):
            raise FormulaError("Mismatched compute in variable formula")
        rows_fixed = not getattr(compute, "size_array_rows_variable", False)
        if (rows_fixed and index1 > compute.size_array_rows) or \
                index2 > compute.size_array_cols:
            raise FormulaError("Variable formula compute array is accessed out-of-range")
        array = self._current(compute, "invoked_array", "array", compute.compute_array)
        if index1 > len(array):
            raise FormulaError("Variable formula compute array is accessed out-of-range")
        return float(array[index1 - 1][index2 - 1])

    def fix_array_element(self, fid: str, index1: int, index2: int) -> float:
        """f_ID[i][j]: an element of a fix's global array."""
        fix = self._fix(fid)
        if not getattr(fix, "array_flag", False):
            raise FormulaError("Mismatched fix in variable formula")
        rows_fixed = not getattr(fix, "size_array_rows_variable", False)
        if (rows_fixed and index1 > fix.size_array_rows) or index2 > fix.size_array_cols:
            raise FormulaError("Variable formula fix array is accessed out-of-range")
        return float(fix.compute_array(index1 - 1, index2 - 1))

    def _fix(self, fid: str):
        self._require_box()
        fix = self.lmp.system.find_fix(fid)
        if fix is None:
            raise FormulaError(f"Invalid fix ID '{fid}' in variable formula")
        return fix

    def fix_scalar(self, fid: str) -> float:
        fix = self._fix(fid)
        if not fix.scalar_flag:
            raise FormulaError("Mismatched fix in variable formula")
        return float(fix.compute_scalar())

    def fix_element(self, fid: str, index: int) -> float:
        fix = self._fix(fid)
        if not fix.vector_flag:
            raise FormulaError("Mismatched fix in variable formula")
        if index > fix.size_vector:
            raise FormulaError("Variable formula fix vector is accessed out-of-range")
        return float(fix.compute_vector(index - 1))

    def atom_value(self, word: str, atom_id: int) -> float:
        from . import group_functions

        return group_functions.atom_value(self.lmp.system, word, atom_id)

    def group_function(self, name: str, words: list[str]) -> float:
        from . import group_functions

        return group_functions.evaluate(self.lmp.system, name, words)

    def is_defined(self, kind: str, ident: str) -> float:
        system = self.lmp.system
        found = {
            "compute": lambda: ident in system.computes,
            "fix": lambda: system.find_fix(ident) is not None,
            "group": lambda: system.groups.find(ident) >= 0,
            "region": lambda: ident in system.regions,
            "variable": lambda: ident in self.table,
            "dump": lambda: any(getattr(d, "id", None) == ident for d in system.dumps),
        }.get(kind)
        if found is None:
            raise FormulaError(f"Unknown category for info is_defined(): {kind}")
        return 1.0 if found() else 0.0

    def random_equal(self, seed: int):
        """The one Marsaglia generator of equal-style formulas, seeded by its first use."""
        if self._random is None:
            if seed <= 0:
                raise FormulaError("Invalid math function in variable formula")
            from ..engine.random_mars import RanMars

            self._random = RanMars(seed)
        return self._random

    # -- atom-style variables (src/variable.cpp compute_atom) --------------------------------
    def is_atom_style(self, name: str) -> bool:
        var = self.table.get(name)
        return var is not None and var.style in _PER_ATOM

    def compute_atom(self, name: str, groupbit: int):
        """The per-atom values of atom-style or atomfile variable ``name`` for every atom:
        the formula's value for atoms in the group (mask & groupbit), 0 for the others."""
        import numpy as np

        var = self.table.get(name)
        if var is None:
            raise LammpsError(f"Variable name {name} does not exist")
        if var.style not in _PER_ATOM:
            raise LammpsError(f"Variable {name} is not atom-style")
        atoms = self.lmp.system.atoms
        rows = np.flatnonzero((atoms.mask[: atoms.n] & groupbit) != 0)
        result = np.zeros(atoms.n)
        if var.style == "atomfile":
            result[rows] = self._atomfile_values(var, atoms.id[rows])
            return result
        if name in self._in_progress:
            raise _tagged("has a circular dependency", name)
        self._in_progress.add(name)
        from . import atom_formula  # per-atom formulas: imported by the decks that have them

        try:
            result[rows] = atom_formula.evaluate(self, var.formula, rows)
        except LammpsError as err:
            raise _named(err, name) from None
        finally:
            self._in_progress.discard(name)
        return result

    @staticmethod
    def _atomfile_values(var: Variable, ids):
        import numpy as np

        where = np.searchsorted(var.ids, ids)
        where = np.minimum(where, max(len(var.ids) - 1, 0))
        found = (var.ids[where] == ids) if len(var.ids) else np.zeros(len(ids), dtype=bool)
        return np.where(found, var.per_atom[where] if len(var.ids) else 0.0, 0.0)

    def _all_atoms(self, name: str):
        return self.compute_atom(name, 1)   # group all is bit 0

    def atom_formula_variable(self, name: str, rows):
        """v_name in an atom-style formula: a per-atom variable's values, else a value."""
        var = self.table.get(name)
        if var is None:
            # raised with error->one in the atom-style path: no variable name in front
            raise LammpsError(f"Invalid variable reference v_{name} in variable formula")
        if var.style in _PER_ATOM:
            return self._all_atoms(name)[rows]
        if var.style == "vector":
            raise FormulaError("Vector-style variable in atom-style variable formula")
        return self.variable_scalar(name)

    def atom_vector(self, word: str):
        """A per-atom vector named bare in an atom-style formula (variable.cpp atom_vector)."""
        self._require_box()
        import numpy as np

        atoms = self.lmp.system.atoms
        n = atoms.n
        if word in ("mol", "q"):
            values = atoms.optional("molecule" if word == "mol" else "q")
            if values is None:
                raise LammpsError(f"Variable uses atom property '{word}' that isn't allocated")
            return values.astype(np.float64)
        if word == "id":
            return atoms.id[:n].astype(np.float64)
        if word == "type":
            return atoms.type[:n].astype(np.float64)
        if word == "mass":
            return atoms.rmass[:n]
        if word == "radius":
            return atoms.radius[:n]
        column, dim = {"x": ("x", 0), "y": ("x", 1), "z": ("x", 2), "vx": ("v", 0),
                       "vy": ("v", 1), "vz": ("v", 2), "fx": ("f", 0), "fy": ("f", 1),
                       "fz": ("f", 2)}[word]
        return getattr(atoms, column)[:n, dim]

    def atom_formula_compute(self, cid: str, index: int, rows):
        """c_ID / c_ID[i] in an atom-style formula: a per-atom vector or array column, or an
        element of a global vector."""
        import numpy as np

        compute = self._compute(cid)
        if index == 0:
            if compute.peratom_flag and compute.size_peratom_cols == 0:
                return np.asarray(compute.compute_peratom(), dtype=np.float64)[rows]
            raise FormulaError("Mismatched compute in variable formula")
        if compute.vector_flag:
            return self.compute_element(cid, index)
        if compute.peratom_flag and compute.size_peratom_cols > 0:
            if index > compute.size_peratom_cols:
                raise FormulaError("Variable formula compute array is accessed out-of-range")
            data = np.asarray(compute.compute_peratom(), dtype=np.float64)
            return data[rows, index - 1]
        raise FormulaError("Mismatched compute in variable formula")

    def atom_formula_fix(self, fid: str, index: int, rows):
        """f_ID / f_ID[i] in an atom-style formula."""
        import numpy as np

        fix = self._fix(fid)
        peratom = getattr(fix, "peratom_flag", False)
        cols = getattr(fix, "size_peratom_cols", 0)
        if index == 0 and not (peratom and cols == 0):
            raise FormulaError("Mismatched fix in variable formula")
        if index > 0:
            if fix.vector_flag:
                return self.fix_element(fid, index)
            if not (peratom and cols > 0):
                raise FormulaError("Mismatched fix in variable formula")
            if index > cols:
                raise FormulaError("Variable formula fix array is accessed out-of-range")
        if self.lmp.system.ntimestep % getattr(fix, "peratom_freq", 1):
            raise FormulaError("Fix in variable not computed at a compatible time")
        data = np.asarray(fix.compute_peratom(), dtype=np.float64)
        return data[rows] if index == 0 else data[rows, index - 1]

    def atom_mask(self, name: str, words: list[str], rows):
        """gmask(g), rmask(r), grmask(g,r): 1 for the atoms in the group/region, else 0."""
        import numpy as np

        system = self.lmp.system
        atoms = system.atoms
        chosen = np.ones(len(rows), dtype=bool)
        if name in ("gmask", "grmask"):
            bit = system.groups.find(words[0])
            if bit < 0:
                raise FormulaError("Group ID in variable formula does not exist")
            chosen &= (atoms.mask[rows] & (1 << bit)) != 0
        if name in ("rmask", "grmask"):
            region = system.regions.get(words[-1])
            if region is None:
                raise FormulaError(f"Region {words[-1]} in variable formula does not exist")
            chosen &= np.asarray(region.inside(atoms.x[rows]), dtype=bool)
        return chosen.astype(np.float64)

    def random_atom(self, seed: int):
        """The per-atom Marsaglia generator of atom-style formulas (seed + rank 0), seeded by
        its first use."""
        if self._random_atom is None:
            if seed <= 0:
                raise LammpsError("Invalid math function in variable formula")
            from ..engine.random_mars import RanMars

            self._random_atom = RanMars(seed)
        return self._random_atom

    def ntimestep(self) -> int:
        return self.lmp.system.ntimestep

    def dt(self) -> float:
        return self.lmp.system.dt

    def in_run(self) -> bool:
        return self.lmp.system.run_state is not None

    def run_window(self) -> tuple[int, int, int]:
        """(step, start, stop) of the current run, else of the last one (0, 0 before any),
        as LAMMPS's update->beginstep and endstep."""
        system = self.lmp.system
        run = system.run_state
        if run is None:
            run = self.lmp.schedule.last_run
        if run is None:
            return system.ntimestep, 0, 0
        return system.ntimestep, run.begin, run.end


def _open_variable_file(style: str, name: str, path: str):
    try:
        return open(path)
    except OSError as err:
        raise LammpsError(
            f"Cannot open {style} variable {name} file {path}: {err.strerror}") from None


def _read_value(reader) -> str | None:
    """The next value of a file-style variable: the next line that is not blank after its
    # comment is removed, trimmed."""
    for line in reader:
        text = line.split("#", 1)[0].strip()
        if text:
            return text
    return None
