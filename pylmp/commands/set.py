"""set style ID keyword value ...: per-atom properties of atoms chosen by atom ID, type, group
or region, for the attributes atom_style sphere has (LAMMPS's Set command)."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..arguments import Words, missing, options_or
from ..engine import random_streams
from ..errors import LammpsError
from ..formatting import fmt
from ..numeric import bounds, inumeric, numeric
from ..registry import command
from .region import find_region

MAXTAGINT = 2**31 - 1
FOUR_THIRDS_PI = 4.0 * math.pi / 3.0

# keywords LAMMPS's set knows that need per-atom data atom_style sphere does not have
NOT_IN_SPHERE = frozenset("""
angmom bond angle dihedral improper cc dipole dipole/random dpd/theta edpd/cv edpd/temp
epsilon length quat quat/random radius/electron shape smd/contact/radius smd/mass/density
sph/cv sph/e sph/rho spin/atom spin spin/atom/random spin/random spin/electron theta
theta/random tri volume
""".split())


@dataclass
class Action:
    keyword: str
    apply: Callable[[np.ndarray], int | None]   # selected rows -> count if it tallies its own


@command("set")
def set_command(lmp, args: list[str]) -> None:
    system = lmp.system
    system.require_box("Set")
    if system.atoms.n == 0:
        raise LammpsError("Set command on system without atoms")
    if len(args) < 4:
        raise missing("set")
    select = _selector(lmp, args[0], args[1])
    actions: list[Action] = []

    def keyword(key: str, read: Reader):
        return lambda words: actions.append(Action(key, read(lmp, words, key)))

    def other(words: Words) -> None:
        key = words.word()
        if not re.match(r"^[id]2?_", key):
            raise _unknown_keyword(key, system.atom_style_label())
        keyword(key, _custom)(words)

    options_or(Words(args, "set", pos=2),
               {key: keyword(key, read) for key, read in _READERS.items()}, other)
    lmp.out.message("Setting atom values ...")
    rows = np.flatnonzero(select())      # chosen once, before any action changes atoms
    counts = [action.apply(rows) for action in actions]
    for action, count in zip(actions, counts):
        lmp.out.message(f"  {len(rows) if count is None else count} settings made for "
                        f"{action.keyword}")


def _selector(lmp, style: str, ident: str) -> Callable[[], np.ndarray]:
    system = lmp.system
    atoms = system.atoms
    if style == "atom":
        lo, hi = bounds(ident, 1, MAXTAGINT)
        return lambda: (atoms.id >= lo) & (atoms.id <= hi)
    if style == "mol":
        if atoms.molecule is None:
            raise LammpsError("Cannot use set mol with no molecule IDs defined")
        lo, hi = bounds(ident, 1, MAXTAGINT)
        return lambda: (atoms.molecule >= lo) & (atoms.molecule <= hi)
    if style == "type":
        lo, hi = bounds(ident, 1, atoms.ntypes)
        return lambda: (atoms.type >= lo) & (atoms.type <= hi)
    if style == "group":
        if system.groups.find(ident) < 0:
            raise LammpsError(f"Could not find set group ID {ident}")
        bit = system.groups.bit(ident)
        return lambda: (atoms.mask & bit) != 0
    if style == "region":
        region = find_region(lmp, ident, f"Set region {ident} does not exist")
        return lambda: region.inside(atoms.x)
    raise LammpsError(f"Unknown set or fix set command style: {style}")


class _AtomVariable:
    """v_name as a set value: an atom-style variable, evaluated for each atom when its
    keyword is applied (after the keywords before it)."""

    def __init__(self, lmp, name: str):
        self.lmp = lmp
        self.name = name

    def at(self, rows: np.ndarray) -> np.ndarray:
        return self.lmp.variables.compute_atom(self.name, 1)[rows]


def _value(lmp, word: str):
    """A number, or an atom-style variable (v_name) evaluated per atom at apply time."""
    if word.startswith("v_"):
        variables = getattr(lmp, "variables", None)
        if variables is None or not variables.exists(word[2:]):
            raise LammpsError(f"Variable name {word} for set command does not exist")
        if not variables.is_atom_style(word[2:]):
            raise LammpsError(f"Variable {word} for set command is invalid style")
        return _AtomVariable(lmp, word[2:])
    return numeric(word)


def _at(value, rows: np.ndarray):
    return value.at(rows) if isinstance(value, _AtomVariable) else value


def _check(value, rows: np.ndarray, bad, message):
    """The value for these rows, with LAMMPS's per-value check (message(v) for the first
    value that fails)."""
    v = _at(value, rows)
    arr = np.atleast_1d(v)
    failing = bad(arr)
    if np.any(failing):
        raise LammpsError(message(arr[np.argmax(failing)]))
    return v


def _constant(value) -> bool:
    return not isinstance(value, _AtomVariable)


# A keyword's reader takes its values from the words and returns what it does to the chosen
# rows (with the count it made, where it tallies its own).
Apply = Callable[[np.ndarray], "int | None"]
Reader = Callable[[object, Words, str], Apply]


def _type(lmp, words: Words, key: str) -> Apply:
    atoms = lmp.system.atoms
    words.need(1, f"set {key}")
    if words.peek().startswith("v_"):
        _value(lmp, words.peek())
        raise LammpsError("Set type with an atom-style variable exists in LAMMPS but is not "
                          "modelled by pylmp")
    itype = words.int()
    if itype <= 0 or itype > atoms.ntypes:
        raise LammpsError("Invalid atom type in set command")

    def apply_type(rows):
        atoms.type[rows] = itype
    return apply_type


def _type_fraction(lmp, words: Words, key: str) -> Apply:
    atoms = lmp.system.atoms
    words.need(3, f"set {key}")
    itype = words.int()
    if itype <= 0 or itype > atoms.ntypes:
        raise LammpsError("Invalid atom type in set command")
    fraction = words.float()
    if fraction < 0.0 or fraction > 1.0:
        raise LammpsError("Invalid fraction in set command")
    seed = words.int()
    if seed <= 0:
        raise LammpsError("Invalid random number seed in set command")

    def apply_fraction(rows):
        # each atom's draw comes from a generator seeded by its coordinates
        bits = np.ascontiguousarray(atoms.x[rows]).view(np.uint64)
        chosen = rows[random_streams.geom_uniforms(seed, bits) <= fraction]
        atoms.type[chosen] = itype
        return len(chosen)
    return apply_fraction


def _mass(lmp, words: Words, key: str) -> Apply:
    atoms = lmp.system.atoms
    mass = _value(lmp, words.word(f"set {key}"))

    def message(m):
        return f"Invalid mass {fmt(float(m))} in set command"
    if _constant(mass) and mass <= 0.0:
        raise LammpsError(message(mass))

    def apply_mass(rows):
        atoms.rmass[rows] = _check(mass, rows, lambda m: m <= 0.0, message)
    return apply_mass


def _density(lmp, words: Words, key: str) -> Apply:
    system = lmp.system
    atoms = system.atoms
    density = _value(lmp, words.word(f"set {key}"))
    if _constant(density) and density <= 0.0:
        raise LammpsError("Invalid density in set command")
    disc = key == "density/disc"
    if disc and system.dimension != 2:
        raise LammpsError("Set density/disc requires 2d simulation")

    def apply_density(rows):
        # a sphere (or a disc) of the atom's radius; a point particle gets the value
        value = _check(density, rows, lambda d: d <= 0.0,
                       lambda d: "Invalid density in set command")
        r = atoms.radius[rows]
        if disc:
            solid = math.pi * r * r * value
        else:
            solid = FOUR_THIRDS_PI * r * r * r * value
        atoms.rmass[rows] = np.where(r > 0.0, solid, value)
    return apply_density


def _diameter(lmp, words: Words, key: str) -> Apply:
    atoms = lmp.system.atoms
    diameter = _value(lmp, words.word(f"set {key}"))

    def message(d):
        return "Invalid diameter value diameter in set command"
    if _constant(diameter) and diameter < 0.0:
        raise LammpsError(message(diameter))

    def apply_diameter(rows):
        atoms.radius[rows] = 0.5 * _check(diameter, rows, lambda d: d < 0.0, message)
    return apply_diameter


def _omega(lmp, words: Words, key: str) -> Apply:
    atoms = lmp.system.atoms
    w = [_value(lmp, word) for word in words.take(3, f"set {key}")]

    def apply_omega(rows):
        for d, value in enumerate(w):
            atoms.omega[rows, d] = _at(value, rows)
    return apply_omega


def _component(lmp, words: Words, key: str) -> Apply:
    atoms = lmp.system.atoms
    value = _value(lmp, words.word(f"set {key}"))
    column = atoms.v if key.startswith("v") else atoms.x
    dim = "xyz".index(key[-1])

    def apply_component(rows):
        column[rows, dim] = _at(value, rows)
    return apply_component


def _image(lmp, words: Words, key: str) -> Apply:
    system = lmp.system
    atoms = system.atoms
    flags = []
    for d, word in enumerate(words.take(3, f"set {key}")):
        if word == "NULL":
            flags.append(None)
            continue
        periodic = system.box.boundary[d][0] == "p"
        if word.startswith("v_"):
            if not periodic:
                raise LammpsError("Cannot set variable image flag for non-periodic dimension")
            _value(lmp, word)
            raise LammpsError("Set image with an atom-style variable exists in LAMMPS but is "
                              "not modelled by pylmp")
        flag = inumeric(word)
        if flag and not periodic:
            raise LammpsError("Cannot set non-zero image flag for non-periodic dimension")
        flags.append(flag)

    def apply_image(rows):
        for d, flag in enumerate(flags):
            if flag is not None:
                atoms.image[rows, d] = flag
    return apply_image


def _optional(column: str, check=None):
    """A keyword setting an optional column (set mol, charge, temperature), which exists
    only once fix property/atom adds it."""
    def read(lmp, words: Words, key: str) -> Apply:
        atoms = lmp.system.atoms
        if not atoms.has(column):
            if key == "temperature":
                raise LammpsError("Cannot set this attribute for this atom style")
            raise LammpsError(f"Cannot set attribute {key} for atom style "
                              f"{lmp.system.atom_style_label()}")
        word = words.word(f"set {key}")
        value = _value(lmp, word) if word.startswith("v_") else (
            inumeric(word) if column == "molecule" else numeric(word))
        if check is not None and _constant(value) and check[0](np.atleast_1d(value)).any():
            raise LammpsError(check[1](value))

        def apply(rows):
            v = _at(value, rows) if check is None else _check(value, rows, *check)
            target = atoms.optional(column)
            target[rows] = v.astype(np.int64) if column == "molecule" and \
                isinstance(v, np.ndarray) else v
        return apply
    return read


def _custom(lmp, words: Words, key: str) -> Apply:
    """i_name, d_name, i2_name[k], d2_name[k] (Set::process_custom)."""
    atoms = lmp.system.atoms
    integer = key[0] == "i"
    array = key[1] == "2"
    rest = key[3:] if array else key[2:]
    index = 0
    name = rest
    if rest.endswith("]") and "[" in rest:
        name, _, inner = rest[:-1].partition("[")
        index = inumeric(inner)
    words.need(1, "set")
    if name not in atoms.custom:
        raise LammpsError(f"Set keyword or custom property {name} does not exist")
    is_double, cols = atoms.custom[name]
    kind = "integer" if integer else "double"
    if integer and is_double:
        raise LammpsError(f"Set command custom property {name} is not integer")
    if not integer and not is_double:
        raise LammpsError(f"Custom property {name} is not floating-point")
    word = words.word()
    value = _value(lmp, word) if word.startswith("v_") else (
        inumeric(word) if integer else numeric(word))
    if index == 0:
        if cols > 0:
            raise LammpsError(f"Set command custom {kind} property {name} is not a vector")
    else:
        if cols == 0:
            raise LammpsError(f"Set command custom {kind} property {name} is not an array")
        if index < 1 or index > cols:
            raise LammpsError(f"Set command per-atom custom {kind} array {name} is accessed "
                              "out-of-range")

    def apply_custom(rows):
        v = _at(value, rows)
        if integer and isinstance(v, np.ndarray):
            v = v.astype(np.int32)     # static_cast<int> of the variable's value
        column = atoms.custom_column(name)
        if index:
            column[rows, index - 1] = v
        else:
            column[rows] = v
    return apply_custom


_READERS: dict[str, Reader] = {
    "type": _type, "type/fraction": _type_fraction, "mass": _mass,
    "density": _density, "density/disc": _density, "diameter": _diameter, "omega": _omega,
    **{key: _component for key in ("vx", "vy", "vz", "x", "y", "z")},
    "image": _image,
    "mol": _optional("molecule", (lambda m: m < 0,
                                  lambda m: f"Invalid molecule ID {int(m)} in set command")),
    "charge": _optional("q"),
    "temperature": _optional(
        "temperature", (lambda t: t < 0.0, lambda t: "Invalid temperature in set command")),
}


def _unknown_keyword(key: str, style: str = "sphere") -> LammpsError:
    if key in ("type/ratio", "type/subset"):
        return LammpsError(f"Set keyword {key} exists in LAMMPS but is not modelled by pylmp")
    if key in NOT_IN_SPHERE:
        return LammpsError(f"Cannot set attribute {key} for atom style {style}")
    return LammpsError(f"Unrecognized set or fix set command keyword {key}")
