"""atom_style, atom_modify, mass: what per-atom data exist and how atoms are looked up."""

from __future__ import annotations

import numpy as np

from ..arguments import Words, missing, options
from ..errors import LammpsError
from ..formatting import fmt
from ..lammps_names import LAMMPS_STYLES
from ..numeric import bounds, logical, numeric
from ..registry import command


@command("atom_style")
def atom_style(lmp, args: list[str]) -> None:
    if not args:
        raise missing("atom_style")
    system = lmp.system
    if system.box.defined:
        raise LammpsError("Atom_style command after simulation box is defined")
    name = args[0]
    if name == "hybrid":
        _hybrid(lmp, args[1:])
        return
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
    # ... but fix adapt's diameter needs it set, as AtomVecSphere::init checks
    system.radvary = len(args) == 2 and logical(args[1])
    system.atom_style = "sphere"
    system.atom_hybrid = None


# the sub-styles a granular hybrid may add to sphere, and the per-atom values they bring, in
# their data-file columns after id, type and x (AtomVec*::fields_data_atom)
HYBRID_SUBSTYLES = {"bond": ("molecule",), "angle": ("molecule",),
                    "molecular": ("molecule",), "full": ("molecule", "q"), "charge": ("q",)}


def _hybrid(lmp, words: list[str]) -> None:
    """atom_style hybrid sphere [0|1] sub ... (src/atom_vec_hybrid.cpp): sphere with the
    molecule IDs (bond, angle, molecular, full) and charges (charge, full) of the sub-styles
    a granular deck uses; the atoms stay spheres for every other purpose. Topology (bonds
    and the rest) exists in LAMMPS but is not modelled."""
    system = lmp.system
    styles: list[str] = []
    i = 0
    while i < len(words):
        word = words[i]
        i += 1
        if word == "hybrid":
            raise LammpsError("Atom style hybrid cannot have hybrid as an argument")
        if word in styles:
            raise LammpsError("Atom style hybrid cannot use same atom style twice")
        if word not in LAMMPS_STYLES["atom"]:
            raise LammpsError(f"Unrecognized atom style '{word}'")
        styles.append(word)
        if word == "sphere":
            # the words up to the next style name are sphere's (its radvary flag)
            own = []
            while i < len(words) and words[i] not in LAMMPS_STYLES["atom"]:
                own.append(words[i])
                i += 1
            if len(own) > 1:
                raise LammpsError("Illegal atom_style sphere command")
            system.radvary = bool(own) and logical(own[0])
    if "sphere" not in styles or any(s != "sphere" and s not in HYBRID_SUBSTYLES
                                     for s in styles):
        raise LammpsError(f"Atom style hybrid {' '.join(styles)} exists in LAMMPS but is not "
                          "modelled by pylmp (pylmp models hybrid sphere with bond, angle, "
                          "molecular, full or charge)")
    if len(styles) > 1:
        lmp.out.warning("Atom style hybrid defines both, per-type and per-atom masses; both "
                        "must be set, but only per-atom masses will be used")
    system.atom_style = "sphere"
    system.atom_hybrid = styles
    for style_name in styles:
        for column in HYBRID_SUBSTYLES.get(style_name, ()):
            if not system.atoms.has(column):
                system.atoms.add_optional(column)


def hybrid_columns(system) -> list[tuple[str, str]]:
    """The Atoms-section values after id, type, x, y, z of a hybrid style, in order:
    (name, kind) with name diameter, density, molecule or q."""
    columns = []
    for style_name in system.atom_hybrid:
        if style_name == "sphere":
            columns += [("diameter", "float"), ("density", "float")]
        for column in HYBRID_SUBSTYLES.get(style_name, ()):
            if all(c[0] != column for c in columns):
                columns.append((column, "int" if column == "molecule" else "float"))
    return columns


@command("atom_modify")
def atom_modify(lmp, args: list[str]) -> None:
    """id yes (atoms always carry IDs here), map array|hash|yes (pylmp looks IDs up by
    dictionary, which behaves as any map), sort Nfreq binsize (atoms.sortfreq and
    atoms.sort_binsize: the run reorders atoms spatially every Nfreq steps, as LAMMPS),
    first group (atoms.first_group: every exchange moves the group's atoms to the front,
    Atom::first_reorder; it turns sorting off)."""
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
    if system.atoms.first_group is not None and system.atoms.sortfreq > 0:
        raise LammpsError("Atom_modify sort and first options cannot be used together")


@command("mass")
def mass(lmp, args: list[str]) -> None:
    if len(args) != 2:
        raise LammpsError(f"Illegal mass command: expected 2 arguments but found {len(args)}")
    system = lmp.system
    system.require_box("Mass")
    if not getattr(system, "atom_hybrid", None) or len(system.atom_hybrid) < 2:
        # atom_style sphere keeps a mass per atom (rmass); LAMMPS refuses per-type masses
        style = "hybrid" if getattr(system, "atom_hybrid", None) else system.atom_style
        raise LammpsError(f"Cannot set per-type atom mass for atom style {style}")
    lo, hi = bounds(args[0], 1, system.atoms.ntypes)
    mass_one = numeric(args[1])
    if mass_one <= 0.0:
        raise LammpsError(f"Invalid atom mass value {fmt(mass_one)} for type {lo}")
    set_type_masses(system, lo, hi, mass_one)


def set_type_masses(system, lo: int, hi: int, mass_one: float) -> None:
    """Atom::set_mass: a hybrid with a sub-style of per-type masses stores them (LAMMPS uses
    only the per-atom ones, rmass, for dynamics)."""
    ntypes = system.atoms.ntypes
    if system.mass_by_type is None or len(system.mass_by_type) != ntypes + 1:
        system.mass_by_type = np.zeros(ntypes + 1)
        system.mass_set = np.zeros(ntypes + 1, dtype=bool)
    system.mass_by_type[lo: hi + 1] = mass_one
    system.mass_set[lo: hi + 1] = True
