"""displace_atoms group move dx dy dz | random dx dy dz seed [units box|lattice]: shift atoms,
then wrap them into periodic dimensions (Domain::remap)."""

from __future__ import annotations

import numpy as np

from ..arguments import Words, options
from ..domain import lamda_frame, remap_all, reset_box
from ..engine import random_streams
from ..engine.random_park import RanPark
from ..errors import LammpsError
from ..lattice import current_lattice
from ..numeric import inumeric, numeric
from ..registry import command


@command("displace_atoms")
def displace_atoms(lmp, args: list[str]) -> None:
    system = lmp.system
    system.require_box("Displace_atoms")
    words = Words(args, "displace_atoms")
    if len(words) < 2:
        raise LammpsError("Illegal displace_atoms command")
    lmp.out.message("Displacing atoms ...")
    group, style = words.take(2)
    if system.groups.find(group) < 0:
        raise LammpsError(f"Could not find display_atoms group {group}")
    nargs = {"move": 3, "random": 4}
    if style in ("ramp", "rotate"):
        raise LammpsError(
            f"Displace_atoms style {style} exists in LAMMPS but is not modelled by pylmp")
    if style not in nargs:
        raise LammpsError(f"Unknown displace_atoms keyword {style}")
    values = words.take(nargs[style])
    scale = True

    def read_units(words: Words) -> None:
        nonlocal scale
        units = words.choice(("box", "lattice"), "Unknown displace_atoms units argument {word}",
                             "displace_atoms units")
        scale = units == "lattice"

    options(words, {"units": read_units}, "Unknown displace_atoms keyword {word}")
    spacing = current_lattice(system).spacings if scale else (1.0, 1.0, 1.0)
    atoms = system.atoms
    rows = np.flatnonzero((atoms.mask & system.groups.bit(group)) != 0)
    delta = [spacing[d] * numeric(values[d]) for d in range(3)]
    if style == "move":
        for d in range(3):
            atoms.x[rows, d] += delta[d]
    else:
        seed = inumeric(values[3])
        if seed <= 0:
            raise LammpsError(f"Illegal displace_atoms random seed {seed}")
        RanPark(seed)   # LAMMPS's seed check
        # each atom's displacement comes from a generator seeded by its coordinates
        bits = np.ascontiguousarray(atoms.x[rows]).view(np.uint64)
        draws = random_streams.geom_triples(seed, bits, False)
        for d in range(3):
            atoms.x[rows, d] += delta[d] * 2.0 * draws[:, d]
    remap_all(system)
    # the migration after it (a triclinic box's atoms to lamda coordinates and back)
    with lamda_frame(system):
        reset_box(system)
