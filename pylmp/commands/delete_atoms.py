"""delete_atoms group|region ID [compress yes|no] [mol yes|no]: remove atoms (with mol yes,
their whole molecules), filling each hole with the last atom as LAMMPS does, then (compress
yes) renumber IDs 1..N in storage order."""

from __future__ import annotations

import numpy as np

from ..arguments import Words, options
from ..errors import LammpsError
from ..registry import command
from .region import find_region

UNMODELLED = ("overlap", "random", "variable", "partial", "porosity")


@command("delete_atoms")
def delete_atoms(lmp, args: list[str]) -> None:
    system = lmp.system
    system.require_box("Delete_atoms")
    words = Words(args, "delete_atoms")
    doomed = _selection(lmp, words)
    atoms = system.atoms
    settings = {"compress": True}

    def flag(key: str):
        def read(words: Words) -> None:
            value = words.logical(f"delete_atoms {key}")
            if key == "compress":
                settings["compress"] = value
            elif key in ("bond", "condense") and value:
                raise LammpsError(f"Cannot use delete_atoms {key} yes for non-molecular systems")
            elif key == "mol" and value:
                if atoms.molecule is None:
                    raise LammpsError("Delete_atoms mol yes requires atom attribute molecule")
                settings["mol"] = True
        return read

    options(words,
            {key: flag(key) for key in ("compress", "bond", "mol", "condense")},
            "Unknown delete_atoms option: {word}")
    compress = settings["compress"]
    natoms_before = atoms.n
    flags = doomed()
    if settings.get("mol"):
        # DeleteAtoms::delete_molecule: the whole molecule of any atom deleted (ID 0: none)
        molecule = atoms.molecule
        hit = np.unique(molecule[flags & (molecule != 0)])
        flags = flags | ((molecule != 0) & np.isin(molecule, hit))
    remove_atoms(atoms, flags)
    if compress:
        atoms.id[:] = np.arange(1, atoms.n + 1)
    lmp.out.message(f"Deleted {natoms_before - atoms.n} atoms, new total = {atoms.n}")


def _selection(lmp, words: Words):
    """The style and its ID: a function flagging the atoms to delete when it is called."""
    system = lmp.system
    atoms = system.atoms
    style = words.word()
    if style in UNMODELLED:
        raise LammpsError(f"Delete_atoms style {style} exists in LAMMPS but is not modelled "
                          "by pylmp")
    if style not in ("group", "region"):
        raise LammpsError(f"Unknown delete_atoms sub-command: {style}")
    name = words.word(f"delete_atoms {style}")
    if style == "region":
        region = find_region(lmp, name, f"Could not find delete_atoms region ID {name}")
        return lambda: region.inside(atoms.x)
    if system.groups.find(name) < 0:
        raise LammpsError(f"Group ID {name} requested by delete_atoms does not exist")
    bit = system.groups.bit(name)
    return lambda: (atoms.mask & bit) != 0


def remove_atoms(atoms, doomed: np.ndarray) -> None:
    """DeleteAtoms: walk the atoms; a flagged one is overwritten by the current last atom."""
    order = np.arange(atoms.n)
    flags = doomed.copy()
    n = atoms.n
    i = 0
    while i < n:
        if flags[i]:
            order[i] = order[n - 1]
            flags[i] = flags[n - 1]
            n -= 1
        else:
            i += 1
    removed = np.setdiff1d(np.arange(atoms.n), order[:n], assume_unique=True)
    atoms.permute(np.concatenate([order[:n], removed]))
    atoms.n = n
