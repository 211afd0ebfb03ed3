"""molecule ID file [keywords] [file [keywords] ...]: a set of molecule templates
(src/atom.cpp Atom::add_molecule, src/molecule.cpp Molecule::command); the templates are
pylmp.molecule.MoleculeTemplate objects in ``system.molecules[ID]``."""

from __future__ import annotations

import re

from ..arguments import missing
from ..errors import LammpsError
from ..formatting import fmt
from ..molecule import MoleculeTemplate
from ..numeric import inumeric, numeric
from ..registry import command

_ID = re.compile(r"^[A-Za-z0-9_]+$")


@command("molecule")
def molecule(lmp, args: list[str]) -> None:
    if not args:
        raise missing("molecule")
    system = lmp.system
    mol_id = args[0]
    if mol_id in system.molecules:
        raise LammpsError(f"Reuse of molecule template ID {mol_id}")
    templates: list[MoleculeTemplate] = []
    index = 1
    while True:
        if index >= len(args):
            raise missing("molecule")
        if not _ID.match(mol_id):
            raise LammpsError(f"Molecule template ID {mol_id} must have only alphanumeric or "
                              "underscore characters")
        path = args[index]
        index, toffset, offsets, scale = _keywords(args, index + 1)
        template = MoleculeTemplate(system, mol_id, path, toffset, offsets, scale)
        for text in template.warnings:
            lmp.out.warning(text)
        lmp.out.message(template.stats())
        templates.append(template)
        if index == len(args):
            break
    templates[0].nset = len(templates)
    system.molecules[mol_id] = templates


def _keywords(args: list[str], i: int):
    """The keywords after one file, up to the next file: (next index, toff, (boff, aoff,
    doff, ioff), scale)."""
    toffset = 0
    offsets = [0, 0, 0, 0]
    scale = 1.0
    kinds = ("bond", "angle", "dihedral", "improper")
    while i < len(args):
        key = args[i]
        if key == "offset":
            if i + 6 > len(args):
                raise missing("molecule offset")
            values = [inumeric(w) for w in args[i + 1: i + 6]]
            _check_offset("atom", values[0])
            for kind, value in zip(kinds, values[1:]):
                _check_offset(kind, value)
            toffset, offsets = values[0], values[1:]
            i += 6
        elif key in ("toff", "boff", "aoff", "doff", "ioff"):
            if i + 2 > len(args):
                raise missing(f"molecule {key}")
            value = inumeric(args[i + 1])
            if key == "toff":
                _check_offset("atom", value)
                toffset = value
            else:
                k = "badi".index(key[0])
                _check_offset(kinds[k], value)
                offsets[k] = value
            i += 2
        elif key == "scale":
            if i + 2 > len(args):
                raise missing("molecule scale")
            scale = numeric(args[i + 1])
            if scale <= 0.0:
                raise LammpsError(f"Illegal scale factor {fmt(scale)}")
            i += 2
        else:
            break
    return i, toffset, tuple(offsets), scale


def _check_offset(kind: str, value: int) -> None:
    if value < 0:
        raise LammpsError(f"Illegal {kind} type offset {value}")
