"""create_atoms type style args keyword values ...: atoms on lattice sites (box, region), one
atom (single) or N random atoms (random), placed and numbered as LAMMPS does."""

from __future__ import annotations

import math
import time

import numpy as np

from .. import domain
from ..arguments import Words, missing, options, value
from ..engine import random_streams
from ..engine.random_mars import RanMars
from ..engine.random_park import RanPark
from ..errors import LammpsError
from ..formatting import fmt
from ..lattice import current_lattice
from ..math_eigen import axisangle_to_quat, matvec, norm3, quat_to_mat
from ..molecule import find_molecule
from ..registry import command
from .box import box_message
from .region import find_region

BIG = 1.0e30
EPSILON = 1.0e-6
DEFAULT_MAXTRY = 1000
# AtomVecSphere::create_atom_post: diameter 1, density 1
SPHERE_RADIUS = 0.5
SPHERE_MASS = 4.0 * math.pi / 3.0 * 0.5 * 0.5 * 0.5
UNMODELLED_KEYWORDS = ("var", "set", "ratio", "subset", "meshmode", "radscale")
MY_2PI = 6.28318530717958647692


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

    settings = {"scale": True, "remap": False, "overlap": None, "maxtry": DEFAULT_MAXTRY,
                "mol": None, "quat": None}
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

    def read_mol(words: Words) -> None:
        words.need(2, "create_atoms mol")
        name = words.word()
        templates = find_molecule(system, name)
        if templates is None:
            raise LammpsError(f"Molecule template ID {name} for create_atoms does not exist")
        if templates[0].nset > 1:
            lmp.out.warning("Molecule template for create_atoms has multiple molecules")
        settings["mol"] = (templates[0], words.int())

    def read_rotate(words: Words) -> None:
        words.need(4, "create_atoms rotate")
        theta = words.float() / 180.0 * math.pi
        axis = [words.float() for _ in range(3)]
        if axis == [0.0, 0.0, 0.0]:
            raise LammpsError("Illegal create_atoms rotate arguments")
        if system.dimension == 2 and (axis[0] != 0.0 or axis[1] != 0.0):
            raise LammpsError("Invalid create_atoms rotation vector for 2d model")
        settings["quat"] = axisangle_to_quat(norm3(axis), theta)

    def unknown(key: str) -> LammpsError:
        if key in UNMODELLED_KEYWORDS:
            return LammpsError(
                f"Create_atoms keyword {key} exists in LAMMPS but is not modelled by pylmp")
        return LammpsError(f"Illegal create_atoms command option {key}")

    options(words, {"basis": read_basis, "units": read_units, "mol": read_mol,
                    "rotate": read_rotate,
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

    inserter = None
    if settings["mol"] is None:
        if ntype <= 0 or ntype > system.atoms.ntypes:
            raise LammpsError("Invalid atom type in create_atoms command")
    else:
        template, molseed = settings["mol"]
        if not template.xflag:
            raise LammpsError("Create_atoms molecule must have coordinates")
        if not template.typeflag:
            raise LammpsError("Create_atoms molecule must have atom types")
        if ntype + template.ntypes <= 0 or ntype + template.ntypes > system.atoms.ntypes:
            raise LammpsError("Invalid atom type in create_atoms mol command")
        template.check_attributes(lmp)
        template.compute_center()
        inserter = MoleculeInserter(system, template, ntype, RanMars(molseed),
                                    settings["quat"])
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
        add_single(system, ntype, xone, remapflag, inserter)
    elif style == "random":
        add_random(lmp, ntype, nrandom, seed, region, overlap, maxtry, inserter)
    else:
        add_lattice(system, lattice, basistype, region, inserter)
    if inserter is not None:
        inserter.finish()
    lmp.out.message(f"Created {system.atoms.n - natoms_before} atoms")
    units = "lattice" if scaleflag else "box"
    lmp.out.message(box_message(f"  using {units} units in ", system))
    lmp.out.message(f"  create_atoms CPU = {time.perf_counter() - start:.3f} seconds")


class MoleculeInserter:
    """create_atoms ... mol ID seed: whole molecules centred on the chosen points
    (CreateAtoms::add_molecule), each turned by a random rotation from its RanMars stream
    (3d: a random axis from three draws, then an angle; 2d: about z, one draw) or by the
    rotate keyword's; their molecule IDs follow the largest existing one, as LAMMPS sets them
    after creating all."""

    def __init__(self, system, template, ntype: int, ranmol: RanMars, quat):
        self.system = system
        self.template = template
        self.ntype = ntype
        self.ranmol = ranmol
        self.quat = quat
        self.first = system.atoms.n
        self.centers: list = []
        self.positions: list[np.ndarray] = []
        self.dx = template.dx.tolist()

    def add(self, center) -> None:
        """One molecule at center."""
        self.keep(self.turned(center))

    def keep(self, xnew: np.ndarray) -> None:
        self.positions.append(xnew)

    def turned(self, center) -> np.ndarray:
        """The coordinates of a molecule at center in its next orientation."""
        quat = self.quat
        if quat is None:
            if self.system.dimension == 3:
                r = norm3([self.ranmol.uniform() - 0.5, self.ranmol.uniform() - 0.5,
                           self.ranmol.uniform() - 0.5])
            else:
                r = [0.0, 0.0, 1.0]
            quat = axisangle_to_quat(r, self.ranmol.uniform() * MY_2PI)
        rot = quat_to_mat(quat)
        c = [float(v) for v in center]
        return np.array([[a + b for a, b in zip(matvec(rot, d), c)] for d in self.dx])

    def finish(self) -> None:
        """The atoms of the molecules added, IDs, attributes and molecule IDs; then every
        atom remapped into periodic dimensions and the box shrink-wrapped."""
        system = self.system
        atoms = system.atoms
        template = self.template
        if self.positions:
            n = template.natoms
            count = len(self.positions)
            types = np.tile(template.type + self.ntype, count)
            rows = add_sphere_atoms(system, types, np.concatenate(self.positions))
            # Atom::add_molecule_atom
            if template.qflag and atoms.has("q"):
                atoms.optional("q")[rows] = np.tile(template.q, count)
            if template.radiusflag:
                atoms.radius[rows] = np.tile(template.radius, count)
            if template.rmassflag:
                atoms.rmass[rows] = np.tile(template.rmass, count)
            else:
                r = atoms.radius[rows]
                atoms.rmass[rows] = 4.0 * math.pi / 3.0 * r * r * r
            molecule = atoms.molecule
            if molecule is not None:
                previous = molecule[: self.first]
                moloffset = int(previous.max()) if len(previous) else 0
                step = template.nmolecules if template.moleculeflag else 1
                base = moloffset + step * np.repeat(np.arange(count, dtype=np.int64), n)
                per_atom = template.molecule if template.moleculeflag else \
                    np.ones(n, dtype=np.int64)
                molecule[rows] = base + np.tile(per_atom, count)
        domain.remap_coords(atoms.x, atoms.image, system.box)
        domain.reset_box(system)


def add_single(system, ntype: int, xone, remapflag: bool, inserter=None) -> None:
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
        if inserter is not None:
            inserter.add(xone)
        else:
            add_sphere_atoms(system, [ntype], np.array([xone]))


def add_random(lmp, ntype, nrandom, seed, region, overlap, maxtry, inserter=None) -> None:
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
    if inserter is not None:
        _add_random_molecules(lmp, inserter, nrandom, state, lo, hi, zmid, region, overlap,
                              maxtry)
        return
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


def _add_random_molecules(lmp, inserter, nrandom, state, lo, hi, zmid, region, overlap,
                          maxtry) -> None:
    """CreateAtoms::add_random with mol: each candidate centre the region accepts gets its
    random orientation at once, and with overlap every atom of the turned molecule is tested
    against every atom so far (those of the molecules just placed included) at the overlap
    distance; a rejected candidate has used its orientation's draws. So the molecules are
    placed one at a time."""
    system = lmp.system
    box = system.box
    periodic = np.array([b[0] == "p" for b in box.boundary])
    prd = np.asarray(box.hi - box.lo, dtype=np.float64)
    half = 0.5 * prd
    placed = [system.atoms.x.copy()]
    odistsq = None if overlap is None else overlap * overlap
    lo_arr, hi_arr = np.array(lo), np.array(hi)
    candidates = np.empty((0, 3))
    matched = np.empty(0, dtype=bool)
    used = 0
    ninsert = 0
    for _ in range(nrandom):
        for _ntry in range(maxtry):
            if used == len(candidates):
                candidates = random_streams.uniform_points(state, 4096, lo_arr, hi_arr)
                if system.dimension == 2:
                    candidates[:, 2] = zmid
                matched = region.match_points(candidates) if region is not None else \
                    np.ones(len(candidates), dtype=bool)
                used = 0
            xone = candidates[used]
            ok = bool(matched[used])
            used += 1
            if not ok:
                continue
            xmol = inserter.turned(xone)
            if odistsq is not None:
                x = np.concatenate(placed)
                for xi in xmol:
                    delta = xi - x
                    wrap = periodic & (np.abs(delta) > half)
                    delta = np.where(wrap & (delta < 0.0), delta + prd,
                                     np.where(wrap, delta - prd, delta))
                    dsq = delta[:, 0] * delta[:, 0] + delta[:, 1] * delta[:, 1] + \
                        delta[:, 2] * delta[:, 2]
                    if (dsq < odistsq).any():
                        ok = False
                        break
            if ok:
                ninsert += 1
                if all(box.lo[d] <= xone[d] < box.hi[d] for d in range(3)):
                    inserter.keep(xmol)
                    placed.append(xmol)
                break
    if ninsert < nrandom:
        lmp.out.warning(f"Only inserted {ninsert} particles out of {nrandom}")


def add_lattice(system, lattice, basistype, region, inserter=None) -> None:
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
    if chunks_x and inserter is not None:
        for point in np.concatenate(chunks_x):
            inserter.add(point)
    elif chunks_x:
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
