"""atom_style, atom_modify, mass: what per-atom data exist and how atoms are looked up."""

from __future__ import annotations

from ..errors import LammpsError
from ..formatting import fmt
from ..lammps_names import LAMMPS_STYLES
from ..numeric import inumeric, logical, numeric
from ..registry import command


@command("atom_style")
def atom_style(lmp, args: list[str]) -> None:
    if not args:
        raise LammpsError("Illegal atom_style command: missing argument(s)")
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
        raise LammpsError("Illegal atom_modify command: missing argument(s)")
    system = lmp.system
    i = 0
    while i < len(args):
        key = args[i]
        if key == "id":
            if i + 2 > len(args):
                raise LammpsError("Illegal atom_modify id command: missing argument(s)")
            if system.box.defined:
                raise LammpsError("Atom_modify id command after simulation box is defined")
            if not logical(args[i + 1]):
                raise LammpsError(
                    "Atom_modify id no exists in LAMMPS but is not modelled by pylmp "
                    "(atoms always carry IDs)")
            i += 2
        elif key == "map":
            if i + 2 > len(args):
                raise LammpsError("Illegal atom_modify map command: missing argument(s)")
            if system.box.defined:
                raise LammpsError("Atom_modify map command after simulation box is defined")
            if args[i + 1] not in ("array", "hash", "yes"):
                raise LammpsError(f"Illegal atom_modify map command argument {args[i + 1]}")
            i += 2
        elif key == "first":
            raise LammpsError(
                "Atom_modify first exists in LAMMPS but is not modelled by pylmp")
        elif key == "sort":
            if i + 3 > len(args):
                raise LammpsError("Illegal atom_modify sort command: missing argument(s)")
            freq = inumeric(args[i + 1])
            binsize = numeric(args[i + 2])
            if freq < 0:
                raise LammpsError(f"Illegal atom_modify sort frequency {freq}")
            if binsize < 0.0:
                raise LammpsError(f"Illegal atom_modify sort bin size {fmt(binsize)}")
            system.atoms.sortfreq = freq
            system.atoms.sort_binsize = binsize
            i += 3
        else:
            raise LammpsError(f"Illegal atom_modify command argument: {key}")


@command("mass")
def mass(lmp, args: list[str]) -> None:
    if len(args) != 2:
        raise LammpsError(f"Illegal mass command: expected 2 arguments but found {len(args)}")
    system = lmp.system
    if not system.box.defined:
        raise LammpsError("Mass command before simulation box is defined")
    # atom_style sphere keeps a mass per atom (rmass); LAMMPS refuses per-type masses for it
    raise LammpsError("Cannot set per-type atom mass for atom style sphere")
