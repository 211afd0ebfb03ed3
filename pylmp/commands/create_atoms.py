"""create_atoms type style args keyword values ...: atoms on lattice sites (box, region), one
atom (single) or N random atoms (random), placed and numbered as LAMMPS does."""

from __future__ import annotations

import math
import time

import numpy as np

from .. import domain
from ..arguments import Words, missing, options, value
from ..engine import random_streams
from ..engine.random_park import RanPark
from ..errors import LammpsError
from ..formatting import fmt
from ..lattice import current_lattice
from ..registry import command
from .box import box_message
from .region import find_region

BIG = 1.0e30
EPSILON = 1.0e-6
DEFAULT_MAXTRY = 1000
# AtomVecSphere::create_atom_post: diameter 1, density 1
SPHERE_RADIUS = 0.5
SPHERE_MASS = 4.0 * math.pi / 3.0 * 0.5 * 0.5 * 0.5
UNMODELLED_KEYWORDS = ("mol", "var", "set", "rotate", "ratio", "subset", "meshmode", "radscale")


def append_atoms(system, types, x) -> slice:
    """Add atoms of the given types at x, in group all, with zero image flags and IDs that
    continue after the largest existing ID (Atom::tag_extend), in insertion order."""
    atoms = system.atoms
    n = len(types)
    first = atoms.max_id() + 1
    rows = atoms.add(n)
    atoms.id[rows] = np.arange(first, first + n)
    atoms.type[rows] = types
    atoms.mask[rows] = 1
    atoms.x[rows] = x
    return rows


def add_sphere_atoms(system, types, x) -> slice:
    rows = append_atoms(system, types, x)
    system.atoms.radius[rows] = SPHERE_RADIUS
    system.atoms.rmass[rows] = SPHERE_MASS
    return rows


def remap(box, x, image=(0, 0, 0)) -> tuple[list[float], list[int]]:
    """Domain::remap: wrap periodic coordinates into [lo, hi), counting the crossings in the
    image flags."""
    x = [float(v) for v in x]
    image = [int(v) for v in image]
    for d in range(3):
        if box.boundary[d][0] != "p":
            continue
        lo, hi = float(box.lo[d]), float(box.hi[d])
        prd = hi - lo
        while x[d] < lo:
            x[d] += prd
            image[d] -= 1
        while x[d] >= hi:
            x[d] -= prd
            image[d] += 1
        x[d] = max(x[d], lo)
    return x, image


@command("create_atoms")
def create_atoms(lmp, args: list[str]) -> None:
    system = lmp.system
    system.require_box("Create_atoms")
    lattice = current_lattice(system)
    if system.dimension == 2 and lattice.style in ("sc", "bcc", "fcc", "hcp", "diamond") or \
            system.dimension == 3 and lattice.style in ("sq", "sq2", "hex"):
        raise LammpsError("Lattice style incompatible with simulation dimension")
    if len(args) < 2:
        raise missing("create_atoms")
    words = Words(args, "create_atoms")
    ntype = words.int()
    style = words.word()
    region = None
    xone = None
    if style == "region":
        name = words.word("create_atoms region")
        region = find_region(lmp, name, f"Create_atoms region {name} does not exist")
    elif style == "single":
        xone = words.floats(3, "create_atoms single")
        if system.dimension == 2 and xone[2] != 0.0:
            raise LammpsError("Create_atoms single for 2d simulation requires z coord = 0.0")
    elif style == "random":
        words.need(3, "create_atoms random")
        nrandom = words.int()
        if nrandom < 0:
            raise LammpsError(f"Illegal create_atoms number of random atoms {nrandom}")
        seed = words.int()
        if seed <= 0:
            raise LammpsError(f"Illegal create_atoms random seed {seed}")
        name = words.word()
        if name != "NULL":
            region = find_region(lmp, name, f"Create_atoms region {name} does not exist")
    elif style == "mesh":
        raise LammpsError("Create_atoms style mesh exists in LAMMPS but is not modelled by pylmp")
    elif style != "box":
        raise LammpsError(f"Unknown create_atoms command option {style}")

    settings = {"scale": True, "remap": False, "overlap": None, "maxtry": DEFAULT_MAXTRY}
    basistype = [ntype] * lattice.nbasis

    def read_basis(words: Words) -> None:
        words.need(2, "create_atoms basis")
        ibasis, itype = words.int(), words.int()
        if ibasis <= 0 or ibasis > lattice.nbasis or itype <= 0 or itype > system.atoms.ntypes:
            raise LammpsError(
                f"Out of range basis setting '{ibasis} {itype}' in create_atoms command")
        basistype[ibasis - 1] = itype

    def read_units(words: Words) -> None:
        units = words.choice(("box", "lattice"), "Unknown create_atoms units option {word}",
                             "create_atoms units")
        settings["scale"] = units == "lattice"

    def random_only(key: str, read, invalid):
        """overlap and maxtry: a positive value, for style random only (``invalid(value)`` is
        the message for any other)."""
        def handler(words: Words) -> None:
            if style != "random":
                raise LammpsError(f"Create_atoms {key} can only be used with random style")
            if not words:
                raise LammpsError("Illegal create_atoms command")
            number = read(words)
            if number <= 0:
                raise LammpsError(invalid(number))
            settings[key] = number
        return handler

    def unknown(key: str) -> LammpsError:
        if key in UNMODELLED_KEYWORDS:
            return LammpsError(
                f"Create_atoms keyword {key} exists in LAMMPS but is not modelled by pylmp")
        return LammpsError(f"Illegal create_atoms command option {key}")

    options(words, {"basis": read_basis, "units": read_units,
                    "remap": value(settings, "remap", Words.logical, "create_atoms remap"),
                    "overlap": random_only(
                        "overlap", Words.float,
                        lambda overlap: f"Illegal create_atoms overlap value: {fmt(overlap)}"),
                    "maxtry": random_only(
                        "maxtry", Words.int,
                        lambda maxtry: f"Illegal create_atoms maxtry value {maxtry}")},
            unknown)
    scaleflag, remapflag = settings["scale"], settings["remap"]
    overlap, maxtry = settings["overlap"], settings["maxtry"]

    if ntype <= 0 or ntype > system.atoms.ntypes:
        raise LammpsError("Invalid atom type in create_atoms command")
    if style in ("box", "region"):
        if lattice.nbasis == 0:
            raise LammpsError("Cannot create atoms with undefined lattice")
    elif scaleflag:
        if xone is not None:
            xone = [xone[0] * lattice.xlattice, xone[1] * lattice.ylattice,
                    xone[2] * lattice.zlattice]
        if overlap is not None:
            overlap *= lattice.xlattice

    start = time.perf_counter()
    natoms_before = system.atoms.n
    if style == "single":
        add_single(system, ntype, xone, remapflag)
    elif style == "random":
        add_random(lmp, ntype, nrandom, seed, region, overlap, maxtry)
    else:
        add_lattice(system, lattice, basistype, region)
    lmp.out.message(f"Created {system.atoms.n - natoms_before} atoms")
    units = "lattice" if scaleflag else "box"
    lmp.out.message(box_message(f"  using {units} units in ", system))
    lmp.out.message(f"  create_atoms CPU = {time.perf_counter() - start:.3f} seconds")


def add_single(system, ntype: int, xone, remapflag: bool) -> None:
    box = system.box
    if box.triclinic:
        # in lamda coordinates (remap wraps them there and converts back)
        x = np.array([xone], dtype=np.float64)
        if remapflag:
            domain.remap_coords(x, np.zeros((1, 3), np.int32), box)
        lamda = domain.x2lamda_box(x, box)[0]
        if all(0.0 <= lamda[d] < 1.0 for d in range(3)):
            add_sphere_atoms(system, [ntype], x)
        return
    if remapflag:
        xone = remap(box, xone)[0]
    if all(box.lo[d] <= xone[d] < box.hi[d] for d in range(3)):
        add_sphere_atoms(system, [ntype], np.array([xone]))


def add_random(lmp, ntype, nrandom, seed, region, overlap, maxtry) -> None:
    """CreateAtoms::add_random: up to ``maxtry`` candidate points per atom, each three draws
    of one RanPark stream, accepted if the region holds it and no atom lies within the
    overlap distance. Candidates are drawn and region-tested in chunks (numpy), the
    acceptance walk is compiled (pylmp.engine.random_streams)."""
    system = lmp.system
    box = system.box
    RanPark(seed)   # LAMMPS's seed check
    state = np.array([float(seed), 0.0, 0.0])
    random_streams.stream_triples(state, 0, False, 30)   # warm-up against consecutive seeds
    # a triclinic box draws in its bounding box and keeps what lies inside the box
    lo = [float(v) for v in box.bound_lo]
    hi = [float(v) for v in box.bound_hi]
    zmid = lo[2] + 0.5 * (hi[2] - lo[2])
    if region is not None:
        region.prematch()   # this command's values of the region's variables
    if region is not None and getattr(region, "bboxflag", False):
        rlo, rhi = region.extent()
        lo = [max(lo[d], float(rlo[d])) for d in range(3)]
        hi = [min(hi[d], float(rhi[d])) for d in range(3)]
    if any(lo[d] > hi[d] for d in range(3)):
        raise LammpsError("No overlap of box and region for create_atoms")
    odistsq = overlap * overlap if overlap is not None else -1.0
    # overlap is checked against the atoms that existed and those placed so far
    first_new = system.atoms.n
    placed = np.concatenate([system.atoms.x, np.empty((nrandom, 3))])
    nplaced = first_new
    progress = np.zeros(3, dtype=np.int64)
    periodic = np.array([b[0] == "p" for b in box.boundary])
    prd = np.asarray(box.hi - box.lo, dtype=np.float64)
    sublo = np.asarray(box.lo, dtype=np.float64)
    subhi = np.asarray(box.hi, dtype=np.float64)
    lo_arr, hi_arr = np.array(lo), np.array(hi)
    while progress[0] < nrandom:
        # enough candidates for the atoms left if every first try succeeds, at least 4096
        chunk = int(min(max(nrandom - progress[0], 4096), 1 << 20))
        candidates = random_streams.uniform_points(state, chunk, lo_arr, hi_arr)
        if system.dimension == 2:
            candidates[:, 2] = zmid
        matched = region.match_points(candidates) if region is not None else \
            np.ones(chunk, dtype=bool)
        if box.triclinic:
            lamda = domain.x2lamda_box(candidates, box)
            matched &= ((lamda >= 0.0) & (lamda < 1.0)).all(axis=1)
        nplaced = random_streams.place_random(
            candidates, matched, progress, placed, nplaced, sublo, subhi, periodic, prd,
            odistsq, maxtry, nrandom, box.triclinic, box.h)
    ninsert = int(progress[2])
    if ninsert < nrandom:
        lmp.out.warning(f"Only inserted {ninsert} particles out of {nrandom}")
    if nplaced > first_new:
        new = placed[first_new:nplaced]
        add_sphere_atoms(system, np.full(len(new), ntype), new)


def add_lattice(system, lattice, basistype, region) -> None:
    box = system.box
    if box.triclinic:
        lo, hi = domain.bbox(box, np.zeros(3), np.ones(3))
        bboxlo = [float(v) for v in lo]
        bboxhi = [float(v) for v in hi]
    else:
        bboxlo = [float(v) for v in box.lo]
        bboxhi = [float(v) for v in box.hi]
    if region is not None and getattr(region, "bboxflag", False):
        rlo, rhi = region.extent()
        for d in range(3):
            if rlo[d] > bboxlo[d]:
                bboxlo[d] = bboxhi[d] if rlo[d] > bboxhi[d] else float(rlo[d])
            if rhi[d] < bboxhi[d]:
                bboxhi[d] = bboxlo[d] if rhi[d] < bboxlo[d] else float(rhi[d])
    lmin, lmax = [BIG] * 3, [-BIG] * 3
    for corner in ((bboxlo[0], bboxlo[1], bboxlo[2]), (bboxhi[0], bboxlo[1], bboxlo[2]),
                   (bboxlo[0], bboxhi[1], bboxlo[2]), (bboxhi[0], bboxhi[1], bboxlo[2]),
                   (bboxlo[0], bboxlo[1], bboxhi[2]), (bboxhi[0], bboxlo[1], bboxhi[2]),
                   (bboxlo[0], bboxhi[1], bboxhi[2]), (bboxhi[0], bboxhi[1], bboxhi[2])):
        lattice.bbox(True, corner, lmin, lmax)
    # loop bounds pad by one cell against round-off; int() truncates toward zero as C does
    ilo, jlo, klo = (int(v) - 1 - (1 if v < 0.0 else 0) for v in lmin)
    ihi, jhi, khi = (int(v) + 1 for v in lmax)

    # insertion box: in periodic dims shifted inward by EPSILON so that of two images "on"
    # the boundary exactly one is created
    # (a triclinic box tests lamda coordinates, EPSILON itself the margin)
    sublo = [0.0] * 3 if box.triclinic else [float(v) for v in box.lo]
    subhi = [1.0] * 3 if box.triclinic else [float(v) for v in box.hi]
    for d in range(3):
        if box.boundary[d][0] == "p":
            eps = EPSILON if box.triclinic else float(box.hi[d] - box.lo[d]) * EPSILON
            sublo[d] -= eps
            subhi[d] -= 2.0 * eps

    basis = np.array(lattice.basis, dtype=np.float64)
    # one plane k at a time, its sites in LAMMPS's loop order: j, then i, then basis atom
    jj, ii, mm = (a.ravel() for a in np.meshgrid(np.arange(jlo, jhi + 1),
                                                  np.arange(ilo, ihi + 1),
                                                  np.arange(len(basis)), indexing="ij"))
    lx = ii + basis[mm, 0]
    ly = jj + basis[mm, 1]
    types = np.array(basistype, dtype=np.int32)[mm]
    chunks_x, chunks_t = [], []
    for k in range(klo, khi + 1):
        x = _lattice2box(lattice, lx, ly, k + basis[mm, 2])
        keep = np.ones(len(x), dtype=bool)
        if region is not None:
            keep &= region.inside(x)
        coord = domain.x2lamda_box(x, box) if box.triclinic else x
        for d in range(3):
            keep &= (coord[:, d] >= sublo[d]) & (coord[:, d] < subhi[d])
        if keep.any():
            chunks_x.append(x[keep])
            chunks_t.append(types[keep])
    if chunks_x:
        add_sphere_atoms(system, np.concatenate(chunks_t), np.concatenate(chunks_x))


def _lattice2box(lattice, x, y, z) -> np.ndarray:
    """Lattice::lattice2box for arrays, in its order of operations."""
    p, r, s, o = lattice.primitive, lattice.rotaterow, lattice.scale, lattice.origin
    x1 = (p[0][0] * x + p[0][1] * y + p[0][2] * z) * s
    y1 = (p[1][0] * x + p[1][1] * y + p[1][2] * z) * s
    z1 = (p[2][0] * x + p[2][1] * y + p[2][2] * z) * s
    out = np.empty((len(x), 3))
    out[:, 0] = r[0][0] * x1 + r[0][1] * y1 + r[0][2] * z1 + lattice.xlattice * o[0]
    out[:, 1] = r[1][0] * x1 + r[1][1] * y1 + r[1][2] * z1 + lattice.ylattice * o[1]
    out[:, 2] = r[2][0] * x1 + r[2][1] * y1 + r[2][2] * z1 + lattice.zlattice * o[2]
    return out
