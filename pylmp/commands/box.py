"""units, dimension, boundary, create_box: the box and its frame, before atoms exist."""

from __future__ import annotations

import numpy as np

from .. import domain
from ..arguments import Words, missing, options
from ..errors import LammpsError
from ..formatting import fmt8
from ..numeric import inumeric
from ..registry import command
from .region import find_region

LAMMPS_UNITS = ("lj", "real", "metal", "si", "cgs", "electron", "micro", "nano")
BOUNDARY_KINDS = ("p", "f", "s", "m")


def box_message(prefix: str, system) -> str:
    """Domain::print_box: ``<prefix>orthogonal box = (lo) to (hi)``, or for a triclinic box
    ``<prefix>triclinic box = (lo) to (hi) with tilt (xy xz yz)``."""
    box = system.box
    lo = " ".join(fmt8(v) for v in box.lo)
    hi = " ".join(fmt8(v) for v in box.hi)
    if box.triclinic:
        tilt = " ".join(fmt8(v) for v in box.tilt)
        return f"{prefix}triclinic box = ({lo}) to ({hi}) with tilt ({tilt})"
    return f"{prefix}orthogonal box = ({lo}) to ({hi})"


PROCESSOR_GRID = "  1 by 1 by 1 MPI processor grid"


def require_sphere(system, command_name: str) -> None:
    """Atoms come into being only for atom_style sphere (LAMMPS's default is atomic)."""
    if system.atom_style != "sphere":
        raise LammpsError(
            f"{command_name} with atom style atomic: atom style atomic exists in LAMMPS but is "
            "not modelled by pylmp (use atom_style sphere)")


def check_2d_periodic_z(system) -> None:
    if system.dimension == 2 and system.box.boundary[2] != ["p", "p"]:
        raise LammpsError("Cannot run 2d simulation with nonperiodic Z dimension")


def define_box(lmp, lo, hi, ntypes: int, prefix: str, tilt=None) -> None:
    """Set the box bounds (and with ``tilt`` (xy, xz, yz) make it triclinic) and the number
    of atom types, print the box, then Domain::set_initial_box (which widens 's' sides by the
    shrink margin), as create_box and read_data do."""
    system = lmp.system
    system.box.set_bounds(lo, hi)
    if tilt is not None:
        system.box.triclinic = True
        system.box.tilt = np.array(tilt, dtype=np.float64)
    system.atoms.ntypes = ntypes
    lmp.out.message(box_message(prefix, system))
    if any(lo[d] >= hi[d] for d in range(3)):
        raise LammpsError("Box bounds are invalid or missing")
    check_tilt(lmp)
    domain.set_initial_box(system)


def check_tilt(lmp) -> None:
    """Domain::set_initial_box's tilt checks: no z tilt in 2d; a warning for a skew beyond
    half the box length of the tilt's second dimension (22 Jul 2025 has no error for it)."""
    system = lmp.system
    box = system.box
    if not box.triclinic:
        return
    xy, xz, yz = (float(t) for t in box.tilt)
    if system.dimension == 2 and (xz != 0.0 or yz != 0.0):
        raise LammpsError("Cannot skew triclinic box in z for 2d simulation")
    periodic = box.periodic
    prd = box.hi - box.lo
    if ((abs(xy / prd[1]) > 0.5 and periodic[1]) or (abs(xz / prd[2]) > 0.5 and periodic[2])
            or (abs(yz / prd[2]) > 0.5 and periodic[2])):
        lmp.out.warning("Triclinic box skew is large. LAMMPS will run inefficiently.")


@command("units")
def units(lmp, args: list[str]) -> None:
    if len(args) != 1:
        raise LammpsError(f"Illegal units command: expected 1 argument but found {len(args)}")
    if lmp.system.box.defined:
        raise LammpsError("Units command after simulation box is defined")
    if args[0] not in LAMMPS_UNITS:
        raise LammpsError(f"Unknown units style {args[0]}")
    system = lmp.system
    old_dt, user_dt = system.dt, system.dt_set
    system.set_units(args[0])
    # Update::set_units: the unit style's default timestep and neighbor skin replace any
    # set before, with a warning for a timestep the deck chose
    system.dt = system.units.dt
    system.dt_set = False
    system.neighbor.skin = None
    if user_dt:
        lmp.out.warning(f"Changing timestep from {old_dt:.6g} to {system.dt:.6g} due to "
                        f"changing units to {args[0]}")


@command("dimension")
def dimension(lmp, args: list[str]) -> None:
    if len(args) != 1:
        raise LammpsError("Dimension command expects exactly 1 argument")
    if lmp.system.box.defined:
        raise LammpsError("Dimension command after simulation box is defined")
    if args[0] not in ("2", "3"):
        raise LammpsError(f"Invalid dimension argument: {args[0]}")
    system = lmp.system
    system.dimension = int(args[0])
    # computes made earlier (the thermo ones) take the new dimension's extra degrees of
    # freedom, as Compute::reset_extra_dof does
    for compute in system.computes.values():
        if hasattr(compute, "extra_dof"):
            compute.extra_dof = float(system.dimension)


@command("boundary")
def boundary(lmp, args: list[str]) -> None:
    if len(args) != 3:
        raise LammpsError(
            f"Illegal boundary command: expected 3 arguments but found {len(args)}")
    box = lmp.system.box
    if box.defined:
        raise LammpsError("Boundary command after simulation box is defined")
    box.boundary = boundary_kinds(args, "boundary")


def boundary_kinds(words, command: str) -> list[list[str]]:
    """Domain::set_boundary: per dimension one letter for both sides or two (lo, hi), as the
    boundary and change_box commands give them."""
    kinds = []
    for word in words:
        pair = [word[0], word[0] if len(word) == 1 else word[1]]
        for c in pair:
            if c not in BOUNDARY_KINDS:
                raise LammpsError(f"Unknown {command} keyword: {c}")
        if (pair[0] == "p") != (pair[1] == "p"):
            raise LammpsError("Both sides of boundary must be periodic")
        kinds.append(pair)
    return kinds


# create_box keywords that reserve topology: what LAMMPS says for atom style sphere
TOPOLOGY_KEYWORDS = {
    "bond/types": "bonds", "angle/types": "angles", "dihedral/types": "dihedrals",
    "improper/types": "impropers", "extra/bond/per/atom": "bonds",
    "extra/angle/per/atom": "angles", "extra/dihedral/per/atom": "dihedrals",
    "extra/improper/per/atom": "impropers",
}


@command("create_box")
def create_box(lmp, args: list[str]) -> None:
    system = lmp.system
    if system.box.defined:
        raise LammpsError("Cannot create_box after simulation box is defined")
    if len(args) < 2:
        raise missing("create_box")
    check_2d_periodic_z(system)
    region = find_region(lmp, args[1], f"Create_box region {args[1]} does not exist")
    if not getattr(region, "bboxflag", False):
        raise LammpsError("Create_box region does not support a bounding box")
    lo, hi = region.extent()
    tilt = None
    if region.style_name == "prism":
        # a triclinic box from the prism's own bounds and tilts
        lo, hi, tilt = region.box_parameters()
    if system.dimension == 2 and (lo[2] >= 0.0 or hi[2] <= 0.0):
        raise LammpsError("Create_box region zlo/zhi for 2d simulation must straddle 0.0")
    ntypes = inumeric(args[0])

    def topology(key: str):
        def read(words: Words) -> None:
            words.int("create_box bond/type" if key == "bond/types" else f"create_box {key}")
            if key in TOPOLOGY_KEYWORDS:
                raise LammpsError(f"No {TOPOLOGY_KEYWORDS[key]} allowed with atom style sphere")
            # extra/special/per/atom only reserves memory for special-bond lists
        return read

    options(Words(args, "create_box", pos=2),
            {key: topology(key) for key in (*TOPOLOGY_KEYWORDS, "extra/special/per/atom")},
            "Unknown create_box keyword: {word}")
    require_sphere(system, "Create_box")
    define_box(lmp, lo, hi, ntypes, "Created ", tilt)
    lmp.out.message(PROCESSOR_GRID)


@command("box")
def box(lmp, args: list[str]) -> None:
    """LAMMPS's Deprecated command: box (tilt large|small) was removed, tilts are always
    allowed (large ones with a warning)."""
    lmp.out.message("\nThe 'box' command has been removed and will be ignored\n")
