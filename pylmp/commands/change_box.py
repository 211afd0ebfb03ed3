"""change_box group x|y|z final|delta|scale|volume ... boundary ... ortho set remap
[units lattice|box] (src/change_box.cpp, 22 Jul 2025).

The operations apply one after another to the box, each followed by Domain::set_initial_box
(which widens shrink-wrapped sides again) and, for x/y/z, the box line. ``remap`` maps the
group's atoms affinely from the box saved last (at the start or by ``set``) to the current one,
through LAMMPS's lamda coordinates. After all operations: shrink-wrapping, every atom remapped
into the periodic box, and atoms outside a fixed side dropped as LAMMPS's migration drops them
(the next thermo reports them lost). Like LAMMPS, x/y/z values are in lattice units unless
``units box`` (and a box without a lattice command has spacing 1). Tilt factors xy, xz, yz
(final or delta; xy and xz scaled by the x spacing, yz by y) need a triclinic box; ``triclinic``
and ``ortho`` switch the box kind (ortho only with zero tilts). A triclinic box is wrapped and
remapped in lamda coordinates, as LAMMPS converts around each step.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import domain
from ..arguments import Words
from ..errors import LammpsError
from ..lattice import current_lattice
from ..registry import command
from .box import boundary_kinds, box_message


@dataclass
class Operation:
    style: str                    # xyz, tilt, boundary, ortho, triclinic, set, remap
    dim: int = -1
    flavor: str = ""              # final, delta, scale
    values: tuple = ()
    volume_dims: tuple = ()       # the dims a following 'volume' keeps the volume with


@command("change_box")
def change_box(lmp, args: list[str]) -> None:
    system = lmp.system
    system.require_box("Change_box")
    words = Words(args, "change_box")
    words.need(2)
    lmp.out.message("Changing box ...")
    group = words.word()
    if system.groups.find(group) < 0:
        raise LammpsError(f"Group ID {group} requested by change_box does not exist")
    groupbit = system.groups.bit(group)
    ops = _operations(system, words)
    lattice_units = True
    while words:
        key = words.word()
        if key != "units":
            raise LammpsError(f"Unknown change_box keyword: {key}")
        value = words.word("change_box units")
        if value not in ("box", "lattice"):
            raise LammpsError(f"Invalid change_box units argument: {value}")
        lattice_units = value == "lattice"
    # LAMMPS tests the operations' style against its flavor constants here, so any x/y/z or
    # tilt operation turns the lattice scaling on (scale keeps its factor either way)
    scale = np.ones(3)
    if lattice_units and any(op.style in ("xyz", "tilt") for op in ops):
        scale = np.array(current_lattice(system).spacings, dtype=np.float64)

    box = system.box
    with domain.lamda_frame(system):
        domain.pbc(system)
        domain.reset_box(system)
    saved = _box_state(box)
    for op in ops:
        if op.style == "xyz":
            _resize(lmp, op, scale)
        elif op.style == "tilt":
            if not box.triclinic:
                raise LammpsError("Cannot change box tilt factors for orthogonal box")
            k = op.dim   # xy, xz, yz: box.tilt's order
            factor = scale[1] if k == 2 else scale[0]
            if op.flavor == "final":
                box.tilt[k] = factor * op.values[0]
            else:
                box.tilt[k] += factor * op.values[0]
            _initial_box(system)
            lmp.out.message(box_message("  ", system))
        elif op.style == "boundary":
            _boundary(lmp, op.values)
        elif op.style in ("ortho", "triclinic"):
            if op.style == "ortho" and box.triclinic and np.any(box.tilt != 0.0):
                raise LammpsError("Cannot change box to orthogonal when tilt is non-zero")
            if system.dumps:
                raise LammpsError("Cannot change box ortho/triclinic with dumps defined")
            box.triclinic = op.style == "triclinic"
            _initial_box(system)
            lmp.out.message(box_message("  ", system))
        elif op.style == "set":
            saved = _box_state(box)
        else:
            _remap_group(system, groupbit, saved)
            saved = _box_state(box)
    if domain.shrink_wrapped(system):
        with domain.lamda_frame(system):
            domain.reset_box(system)
    if all(op.style in ("ortho", "triclinic") for op in ops):
        return
    domain.remap_all(system)
    with domain.lamda_frame(system):
        domain.reset_box(system)
        domain.exchange(system)


def _operations(system, words: Words) -> list[Operation]:
    """The operations up to the first word that is none (the options follow)."""
    ops: list[Operation] = []
    while words:
        key = words.peek()
        if key in ("x", "y", "z"):
            words.word()
            dim = "xyz".index(key)
            flavor = words.word(f"change_box {key}")
            if system.dimension == 2 and dim == 2:
                raise LammpsError("Cannot change_box in z dimension for 2d simulation")
            if flavor in ("final", "delta"):
                ops.append(Operation("xyz", dim, flavor,
                                     tuple(words.floats(2, f"change_box {key} {flavor}"))))
            elif flavor == "scale":
                ops.append(Operation("xyz", dim, flavor,
                                     (words.float(f"change_box {key} scale"),)))
            elif flavor == "volume":
                last = ops[-1] if ops else None
                if last is None or last.style != "xyz" or last.dim == dim \
                        or len(last.volume_dims) == 2:
                    raise LammpsError("Change_box volume used incorrectly")
                last.volume_dims += (dim,)
            else:
                raise LammpsError(f"Unknown change_box {key} argument: {flavor}")
        elif key in ("xy", "xz", "yz"):
            words.word()
            flavor = words.word(f"change_box {key}")
            if system.dimension == 2 and key in ("xz", "yz"):
                raise LammpsError("Cannot change_box in xz or yz for 2d simulation")
            if flavor not in ("final", "delta"):
                raise LammpsError(f"Unknown change_box {key} argument: {flavor}")
            ops.append(Operation("tilt", ("xy", "xz", "yz").index(key), flavor,
                                 (words.float(f"change_box {key} {flavor}"),)))
        elif key == "boundary":
            words.word()
            ops.append(Operation("boundary", values=tuple(words.take(3, "change_box boundary"))))
        elif key in ("ortho", "triclinic", "set", "remap"):
            words.word()
            ops.append(Operation(key))
        else:
            break
    if not ops:
        raise LammpsError(f"Unknown change_box keyword: {words.peek()}")
    return ops


def _initial_box(system) -> None:
    """Domain::set_initial_box, with its check of the bounds (and for a triclinic box, of
    the tilts)."""
    box = system.box
    if np.any(box.lo >= box.hi):
        raise LammpsError("Box bounds are invalid or missing")
    if box.triclinic and system.dimension == 2 and (box.tilt[1] != 0.0 or box.tilt[2] != 0.0):
        raise LammpsError("Cannot skew triclinic box in z for 2d simulation")
    domain.set_initial_box(system)


def _box_state(box):
    """ChangeBox::save_box_state: the box's origin and inverse (an orthogonal box by its
    lengths, with LAMMPS's signed zero tilts)."""
    return box.lo.copy(), box.prd.copy(), box.h_inv if box.triclinic else None


def _resize(lmp, op: Operation, scale: np.ndarray) -> None:
    system = lmp.system
    box = system.box
    prd = box.prd
    volume = prd[0] * prd[1] if system.dimension == 2 else prd[0] * prd[1] * prd[2]
    d = op.dim
    if op.flavor == "final":
        box.lo[d] = scale[d] * op.values[0]
        box.hi[d] = scale[d] * op.values[1]
    elif op.flavor == "delta":
        box.lo[d] += scale[d] * op.values[0]
        box.hi[d] += scale[d] * op.values[1]
    else:
        _scale_about_middle(box, d, op.values[0])
    if op.volume_dims:
        _initial_box(system)
        new = (box.hi[0] - box.lo[0]) * (box.hi[1] - box.lo[1])
        if system.dimension == 3:
            new *= box.hi[2] - box.lo[2]
        factor = volume / new
        if len(op.volume_dims) == 1:
            _scale_about_middle(box, op.volume_dims[0], factor)
        else:
            for dim in op.volume_dims:
                _scale_about_middle(box, dim, np.sqrt(factor))
    _initial_box(system)
    lmp.out.message(box_message("  ", system))


def _scale_about_middle(box, d: int, factor: float) -> None:
    mid = 0.5 * (box.lo[d] + box.hi[d])
    box.lo[d] = mid + factor * (box.lo[d] - mid)
    box.hi[d] = mid + factor * (box.hi[d] - mid)


def _boundary(lmp, words: tuple) -> None:
    """Domain::set_boundary as change_box calls it: image flags of dimensions that stop being
    periodic are reset, with LAMMPS's warning when any was set."""
    system = lmp.system
    system.box.boundary = boundary_kinds(words, "change_box")
    atoms = system.atoms
    nonperiodic = ~system.box.periodic
    if atoms.n and np.any(atoms.image[:, nonperiodic] != 0):
        atoms.image[:, nonperiodic] = 0
        lmp.out.warning("Resetting image flags for non-periodic dimensions")
    if system.dimension == 2 and system.box.boundary[2][0] != "p":
        raise LammpsError("Cannot change box z boundary to non-periodic for a 2d simulation")
    _initial_box(system)


def _remap_group(system, groupbit: int, saved) -> None:
    """The group's atoms from lamda coordinates of the saved box to the current box."""
    atoms = system.atoms
    rows = (atoms.mask & groupbit) != 0
    box = system.box
    saved_lo, saved_prd, saved_h_inv = saved
    if saved_h_inv is None:
        lamda = domain.x2lamda(atoms.x[rows], saved_lo, saved_prd)
    else:
        delta = atoms.x[rows] - saved_lo
        h_inv = saved_h_inv
        lamda = np.empty_like(delta)
        lamda[:, 0] = h_inv[0] * delta[:, 0] + h_inv[5] * delta[:, 1] + h_inv[4] * delta[:, 2]
        lamda[:, 1] = h_inv[1] * delta[:, 1] + h_inv[3] * delta[:, 2]
        lamda[:, 2] = h_inv[2] * delta[:, 2]
    atoms.x[rows] = domain.box_rows(lamda, box)
