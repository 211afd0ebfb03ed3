"""atom_style, atom_modify, mass: what per-atom data exist and how atoms are looked up."""

from __future__ import annotations

from ..arguments import Words, missing, options
from ..errors import LammpsError
from ..formatting import fmt
from ..lammps_names import LAMMPS_STYLES
from ..numeric import logical
from ..registry import command


@command("atom_style")
def atom_style(lmp, args: list[str]) -> None:
    if not args:
        raise missing("atom_style")
    system = lmp.system
    if system.box.defined:
        raise LammpsError("Atom_style command after simulation box is defined")
    name = args[0]
    if name != "sphere":
        if name in LAMMPS_STYLES["atom"]:
            raise LammpsError(
                f"Atom style {name} exists in LAMMPS but is not modelled by pylmp "
                "(pylmp models atom_style sphere)")
        raise LammpsError(f"Unrecognized atom style '{name}'")
    if len(args) > 2:
        raise LammpsError("Illegal atom_style sphere command")
    # the optional radvary flag only asks LAMMPS to communicate radii every step, which a
    # single-process engine always has at hand
    if len(args) == 2:
        logical(args[1])
    system.atom_style = "sphere"


@command("atom_modify")
def atom_modify(lmp, args: list[str]) -> None:
    """id yes (atoms always carry IDs here), map array|hash|yes (pylmp looks IDs up by
    dictionary, which behaves as any map), sort Nfreq binsize (atoms.sortfreq and
    atoms.sort_binsize: the run reorders atoms spatially every Nfreq steps, as LAMMPS)."""
    if not args:
        raise missing("atom_modify")
    system = lmp.system

    def read_id(words: Words) -> None:
        words.need(1, "atom_modify id")
        if system.box.defined:
            raise LammpsError("Atom_modify id command after simulation box is defined")
        if not words.logical():
            raise LammpsError(
                "Atom_modify id no exists in LAMMPS but is not modelled by pylmp "
                "(atoms always carry IDs)")

    def read_map(words: Words) -> None:
        words.need(1, "atom_modify map")
        if system.box.defined:
            raise LammpsError("Atom_modify map command after simulation box is defined")
        words.choice(("array", "hash", "yes"), "Illegal atom_modify map command argument {word}")

    def read_first(words: Words) -> None:
        """The group kept first among the atoms (Atom::first_reorder at each exchange);
        it turns sorting off."""
        name = words.word("atom_modify first")
        if name == "all":
            system.atoms.first_group = None
        else:
            system.atoms.first_group = name
            system.atoms.sortfreq = 0

    def read_sort(words: Words) -> None:
        words.need(2, "atom_modify sort")
        freq = words.int()
        binsize = words.float()
        if freq > 0 and system.atoms.first_group is not None:
            raise LammpsError("Atom_modify sort and first options cannot be used together")
        if freq < 0:
            raise LammpsError(f"Illegal atom_modify sort frequency {freq}")
        if binsize < 0.0:
            raise LammpsError(f"Illegal atom_modify sort bin size {fmt(binsize)}")
        system.atoms.sortfreq = freq
        system.atoms.sort_binsize = binsize

    options(Words(args, "atom_modify"),
            {"id": read_id, "map": read_map, "first": read_first, "sort": read_sort},
            "Illegal atom_modify command argument: {word}")


@command("mass")
def mass(lmp, args: list[str]) -> None:
    if len(args) != 2:
        raise LammpsError(f"Illegal mass command: expected 2 arguments but found {len(args)}")
    system = lmp.system
    system.require_box("Mass")
    # atom_style sphere keeps a mass per atom (rmass); LAMMPS refuses per-type masses for it
    raise LammpsError("Cannot set per-type atom mass for atom style sphere")
