"""fix ID group property/atom name ... [ghost yes|no] [writedata yes|no]: per-atom properties
atom_style sphere lacks (src/fix_property_atom.cpp): ``mol`` (molecule IDs), ``q``,
``rmass``, ``temperature``, ``heatflow``, and custom ``i_name``/``d_name`` vectors and
``i2_name N``/``d2_name N`` arrays.

The values are optional columns of ``system.atoms`` (``atoms.molecule``, ``atoms.optional``,
``atoms.custom_column``), so they follow the atoms through sorting, insertion (zero for new
atoms), deletion and replication as LAMMPS's callbacks make them; ghosts take their owner's
value (pylmp's ghosts are images of owned rows), which LAMMPS does with ``ghost yes`` only.
The fix reads its read_data section (``read_data ... fix ID NULL Molecules``), writes it in
write_data, and keeps the values in restart files as LAMMPS's restart_peratom does.
"""

from __future__ import annotations

import numpy as np

from ...arguments import TerseWords, Words, options
from ...errors import LammpsError
from ...formatting import fmt
from ...registry import style
from ..base import Fix

ILLEGAL = "Illegal fix property/atom command"
# the per-atom attributes a keyword adds, and the flag LAMMPS's message names them by
_ATTRIBUTES = {"mol": ("molecule", "molecule"), "q": ("q", "charge"),
               "temperature": ("temperature", "temperature"),
               "heatflow": ("heatflow", "heatflow")}
# read_data's section names a custom property fix may not take as its ID
DATA_SECTIONS = frozenset("""
Atoms Velocities Masses Ellipsoids Lines Triangles Bodies Bonds Angles Dihedrals Impropers
""".split()) | {
    "Pair Coeffs", "PairIJ Coeffs", "Bond Coeffs", "Angle Coeffs", "Dihedral Coeffs",
    "Improper Coeffs", "BondBond Coeffs", "BondAngle Coeffs", "MiddleBondTorsion Coeffs",
    "EndBondTorsion Coeffs", "AngleTorsion Coeffs", "AngleAngleTorsion Coeffs",
    "BondBond13 Coeffs", "AngleAngle Coeffs"}


class Value:
    """One value of the fix: ``kind`` 'mol', 'q', 'temperature', 'heatflow', 'i' or 'd';
    ``name`` the custom name; ``cols`` 0 for a vector, N for an i2_/d2_ array."""

    def __init__(self, kind: str, name: str = "", cols: int = 0):
        self.kind = kind
        self.name = name
        self.cols = cols

    @property
    def width(self) -> int:
        return self.cols or 1

    @property
    def integer(self) -> bool:
        return self.kind in ("mol", "i")

    def column(self, atoms) -> np.ndarray:
        if self.kind in _ATTRIBUTES:
            return atoms.optional(_ATTRIBUTES[self.kind][0])
        return atoms.custom_column(self.name)

    def hint(self) -> str:
        return {"mol": "mol"}.get(self.kind, self.kind) if self.kind in _ATTRIBUTES \
            else f"{self.kind}_{self.name}"


@style("fix", "property/atom")
class FixPropertyAtom(Fix):
    stores_per_atom = True

    def settings(self, args):
        words = TerseWords(args, ILLEGAL)
        words.need(1)
        self.released = False
        old = self.system.find_fix(self.id)
        if isinstance(old, FixPropertyAtom):
            # Modify::add_fix deletes the fix an ID names before building its replacement
            old.unfix()
        atoms = self.system.atoms
        self.values: list[Value] = []
        while words:
            word = words.peek()
            if word in _ATTRIBUTES:
                column, label = _ATTRIBUTES[word]
                # the first mention already gave the atoms the attribute
                if atoms.has(column) or any(v.kind == word for v in self.values):
                    raise LammpsError(f"Fix property/atom {word} when atom_style already has "
                                      f"{label} attribute")
                self.values.append(Value(word))
                words.word()
            elif word == "rmass":
                # atom_style sphere always has a per-atom mass
                raise LammpsError(
                    "Fix property/atom rmass when atom_style already has rmass attribute")
            elif word.startswith(("i_", "d_")):
                name = word[2:]
                if name in atoms.custom or any(v.name == name for v in self.values):
                    raise LammpsError("Fix property/atom vector name already exists")
                self._check_id()
                self.values.append(Value(word[0], name))
                words.word()
            elif word.startswith(("i2_", "d2_")):
                words.need(2)
                name = word[3:]
                if name in atoms.custom or any(v.name == name for v in self.values):
                    raise LammpsError(f"Fix property/atom array name {name} already exists")
                self._check_id()
                words.word()
                cols = words.int()
                if cols < 1:
                    raise LammpsError(
                        f"Invalid array columns number {cols} in fix property/atom")
                self.values.append(Value(word[0], name, cols))
            else:
                break
        self.border = False
        self.write_data = True
        options(words, {"ghost": self._read_ghost, "writedata": self._read_writedata}, ILLEGAL)
        if not self.border and any(v.kind in _ATTRIBUTES for v in self.values):
            self.lmp.out.warning("Fix property/atom mol, charge, rmass, temperature, or heatflow "
                            "w/out ghost communication")
        self.atom_style = self.system.atom_style
        for v in self.values:
            if v.kind in _ATTRIBUTES:
                atoms.add_optional(_ATTRIBUTES[v.kind][0])
            else:
                atoms.add_custom(v.name, v.kind == "d", v.cols)

    def _read_ghost(self, words: Words) -> None:
        self.border = words.logical()

    def _read_writedata(self, words: Words) -> None:
        self.write_data = words.logical()

    def has_value(self, kind: str) -> bool:
        """Whether this fix holds the attribute ``kind`` ('mol', 'q', ...)."""
        return any(v.kind == kind for v in self.values)

    def _check_id(self) -> None:
        if self.id in DATA_SECTIONS:
            raise LammpsError(
                "Fix property/atom fix ID must not be a data file section name")

    @property
    def values_peratom(self) -> int:
        return sum(v.width for v in self.values)

    def init(self) -> None:
        if self.system.atom_style != self.atom_style:
            raise LammpsError("Atom style was redefined after using fix property/atom")

    def unfix(self) -> None:
        if self.released:
            return
        self.released = True
        atoms = self.system.atoms
        for v in self.values:
            if v.kind in _ATTRIBUTES:
                atoms.remove_optional(_ATTRIBUTES[v.kind][0])
            else:
                atoms.remove_custom(v.name)

    # -- data files -----------------------------------------------------------------------

    def data_section_keyword(self) -> str:
        """FixPropertyAtom::write_data_section_keyword: Molecules or Charges for a fix of that
        one value, else the fix ID with the column names as a comment."""
        if len(self.values) == 1 and self.values[0].kind == "mol":
            return "Molecules"
        if len(self.values) == 1 and self.values[0].kind == "q":
            return "Charges"
        return f"{self.id} #" + "".join(" " + v.hint() for v in self.values)

    def data_section_text(self) -> str:
        """The lines write_data writes: ID, then each value ({fmt} ``{}`` formatting)."""
        atoms = self.system.atoms
        columns = [atoms.id.tolist()]
        for v in self.values:
            data = v.column(atoms)
            data = data.reshape(atoms.n, v.width)
            for k in range(v.width):
                columns.append(data[:, k].tolist() if v.integer
                               else [fmt(x) for x in data[:, k].tolist()])
        return "\n".join(" ".join(str(w) for w in row) for row in zip(*columns))

    def read_data_section(self, keyword: str, lines: list[str], id_offset: int) -> None:
        """FixPropertyAtom::read_data_section: one line per atom, ID then the values."""
        atoms = self.system.atoms
        expected = self.values_peratom + 1
        where = {int(t): i for i, t in reversed(list(enumerate(atoms.id)))}
        max_id = atoms.max_id()
        for line in lines:
            words = line.split()
            if len(words) != expected:
                raise LammpsError(
                    f"Incorrect format in {keyword} section of data file: {line}\nexpected "
                    f"{expected} parameters and got {len(words)}")
            try:
                atom_id = _tagint(words[0]) + id_offset
            except ValueError as err:
                raise LammpsError(f"Invalid format in {keyword} section of data file "
                                  f"'{line}': {err}") from None
            if atom_id <= 0 or atom_id > max_id:
                raise LammpsError(f"Invalid atom ID {atom_id} in {keyword} section of data "
                                  "file")
            row = where.get(atom_id)
            if row is None:
                continue
            k = 1
            for v in self.values:
                data = v.column(atoms)
                try:
                    parsed = [_tagint(w) if v.integer else _double(w)
                              for w in words[k: k + v.width]]
                except ValueError as err:
                    raise LammpsError(f"Invalid format in {keyword} section of data file "
                                      f"'{line}': {err}") from None
                data[row] = parsed if v.cols else parsed[0]
                k += v.width

    # -- restart files ---------------------------------------------------------------------

    def restart_peratom_values(self) -> np.ndarray:
        """FixPropertyAtom::pack_restart: integers as their bits in a double (ubuf)."""
        atoms = self.system.atoms
        blocks = []
        for v in self.values:
            data = v.column(atoms).reshape(atoms.n, v.width)
            if v.integer:
                data = data.astype(np.int64).view(np.float64)
            blocks.append(data)
        return np.hstack(blocks) if blocks else np.zeros((atoms.n, 0))

    def restart_peratom_restore(self, values: np.ndarray) -> None:
        atoms = self.system.atoms
        k = 0
        for v in self.values:
            block = np.ascontiguousarray(values[:, k: k + v.width])
            if v.integer:
                block = block.view(np.int64)
            column = v.column(atoms)
            column[:] = block if v.cols else block[:, 0]
            k += v.width


def _tagint(word: str) -> int:
    """ValueTokenizer::next_tagint: an integer word."""
    text = word.strip()
    if not text.lstrip("+-").isdigit():
        raise ValueError(f"Not a valid integer number: '{word}'")
    return int(text)


def _double(word: str) -> float:
    try:
        return float(word)
    except ValueError:
        raise ValueError(f"Not a valid floating-point number: '{word}'") from None
