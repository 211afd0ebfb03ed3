"""The neighbor engine (LAMMPS's Neighbor with CommBrick's ghost atoms, on one rank).

``lmp.neighbor`` decides when to rebuild (Neighbor::decide + check_distance), builds ghost
atoms and the half neighbor list the pair style needs (pylmp.engine.neighbor_kernels), counts builds
and dangerous builds, and prints LAMMPS's "Neighbor list info ..." block at run init.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import domain
from .comm import warn_zero_comm_cutoff
from .engine import neighbor_kernels as engine
from .engine import neighbor_multi
from .errors import LammpsError

CUT2BIN_RATIO = 100
MAXSMALLINT = 0x7FFFFFFF


def _distance(a, b) -> float:
    """|a - b| of two 3-vectors, summed in index order as numpy sums three values (Python
    floats: numpy's per-call cost is most of a step's neighbor check)."""
    d0 = float(a[0]) - float(b[0])
    d1 = float(a[1]) - float(b[1])
    d2 = float(a[2]) - float(b[2])
    return math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)


def molecule_rows(system, rows, nlocal: int) -> np.ndarray:
    """Each row's molecule ID (owned atoms, then ghosts): a ghost has its owner's when fix
    property/atom communicates it (ghost yes), else 0, the value LAMMPS's unfilled ghost
    slots start with."""
    molecule = system.atoms.molecule
    if molecule is None:
        raise LammpsError("Neigh_modify exclude molecule requires atom attribute molecule")
    values = molecule[rows].copy()
    in_atom_style = any(s in ("bond", "angle", "molecular", "full")
                        for s in system.atom_hybrid or ())
    if not in_atom_style and not any(
            getattr(fix, "border", False) and getattr(fix, "has_value", lambda k: False)("mol")
            for fix in system.fixes):
        values[nlocal:] = 0
    return values


class NeighList:
    """One build: owned + ghost atoms (ghosts as LAMMPS's borders makes them) and the half
    list of pairs (i owned, j owned or ghost) within radi + radj + skin."""

    def __init__(self, lmp, cutghost: float, skin: float, cutneighmax: float, newton: bool,
                 exclusions, with_pairs: bool, size_hint: int = 0,
                 keep_build_positions: bool = True):
        system = lmp.system
        atoms = system.atoms
        box = system.box
        n = atoms.n
        self.nlocal = n
        self.newton = newton
        self.skin = skin
        self.cutneighmax = cutneighmax
        self.cutghost = cutghost
        # the bins are laid over the box as it is at this build (NBinStandard::setup_bins)
        self.triclinic = box.triclinic
        self.boxlo = box.bound_lo
        self.boxhi = box.bound_hi
        self.binsize = system.neighbor.binsize
        self.nsq = system.neighbor.style == "nsq"
        self.one = system.neighbor.one
        self.exclusions = exclusions
        # neigh_modify exclude molecule/*: (group bits, intra flags) and every row's molecule
        self.exclude_molecule = lmp.neighbor.exclude_molecule
        self.size_hint = size_hint
        maxneed = np.zeros(3, np.int64)
        prd = box.prd
        if self.triclinic:
            # CommBrick::setup: the ghost cutoff in lamda units per dimension
            cutlamda = domain.cutghost_lamda(box, cutghost)
            for d in range(system.dimension):
                if box.boundary[d][0] == "p":
                    maxneed[d] = int(cutlamda[d]) + 1
            self.bsublo, self.bsubhi = domain.bbox(box, -cutlamda, 1.0 + cutlamda)
        else:
            for d in range(system.dimension):
                if box.boundary[d][0] == "p":
                    maxneed[d] = int(cutghost / prd[d]) + 1
            self.bsublo = box.lo - cutghost
            self.bsubhi = box.hi + cutghost
        # NPairBin's newton/tri variant (newton off lists are the same in either box)
        self.tri = self.triclinic and newton
        self.delta = 0.01 * system.units.angstrom
        self.multi = system.neighbor.style == "multi"
        self.multi_old = system.neighbor.style == "multi/old"
        self.cutneighmin = lmp.neighbor.cutneighmin
        self.cutneighsq = lmp.neighbor.cutneighsq
        collections = lmp.neighbor.collections
        if self.multi:
            own_collection = collections.of(atoms.type, atoms.radius)
        if self.multi and system.comm_mode == "multi":
            self.xall, self.src, self.swapdim, self.shift = engine.borders(
                atoms.x, n, box.lo, box.hi, prd, np.full(3, cutghost),
                collections.cutghost[own_collection], maxneed)
        elif self.triclinic:
            lamda = domain.lamda_of_owned(system)
            xlamda, self.src, self.swapdim, shift = engine.borders(
                lamda, n, np.zeros(3), np.ones(3), np.ones(3), cutlamda, engine.NO_ROW_CUTS,
                maxneed)
            # CommBrick::borders, then Domain::lamda2x of owned and ghost atoms
            self.xall = domain.lamda2x_box(xlamda, box)
            atoms.x[:] = self.xall[:n]
            self.shift = np.sign(shift)
        else:
            self.xall, self.src, self.swapdim, self.shift = engine.borders(
                atoms.x, n, box.lo, box.hi, prd, np.full(3, cutghost), engine.NO_ROW_CUTS,
                maxneed)
        self.nghost = len(self.src)
        # owned and ghost rows share the atoms' columns, as in LAMMPS's per-atom arrays: the
        # owned rows are the atoms' own (no copy to keep in step), ghosts follow them
        nall = n + self.nghost
        atoms.ghost_room(nall)
        xstore = atoms.with_ghosts("x", nall)
        xstore[n:] = self.xall[n:]
        if self.triclinic:
            xstore[:n] = self.xall[:n]
        self.xall = xstore
        # the positions the bins were laid with: occasional lists built later search these
        # bins (LAMMPS bins atoms only at a rebuild) while measuring current distances; kept
        # only when a compute asks for such a list
        self._xbuild = self.xall.copy() if keep_build_positions else None
        # a box that deforms during the run shifts its images by its current lengths
        # (forward_comm's pbc * prd), so each ghost keeps the direction of its shift
        self.box = box
        self.deforming = any(fix.box_change for fix in system.fixes)
        self.direction = np.sign(self.shift) if self.deforming or self.triclinic else None
        if self.triclinic:
            self.pbc_flags = self._pbc_flags()
            self.shift = self._triclinic_shifts()
            self.fresh = True   # the next forward keeps borders' ghost positions
        self.vremap = self.deforming and box.deform_vremap
        owner = engine.owners(self.src, n)
        if self.multi:
            self.collection = np.concatenate([own_collection, own_collection[owner]])
            self.cutcollsq = collections.cutsq
        self.radius, self.rmass, self.type, self.mask = (
            self._ghosted(atoms, name, owner) for name in ("radius", "rmass", "type", "mask"))
        if self.exclude_molecule is not None:
            self.molecule = molecule_rows(system, np.concatenate([np.arange(n), owner]), n)
        # IDs as int32, LAMMPS's tagint, where they fit
        ids = atoms.id
        self.tag = np.concatenate([ids, ids[owner]]).astype(
            np.int32 if n == 0 or atoms.max_id() <= MAXSMALLINT else np.int64, copy=False)
        self.vall = atoms.with_ghosts("v", nall)
        self.omegaall = atoms.with_ghosts("omega", nall)
        self.vall[n:] = 0.0
        self.omegaall[n:] = 0.0
        self._xstorage = atoms.storage("x")
        self.dimension = system.dimension
        if with_pairs:
            self.first, self.jlist, self.touching = self.pairs(self.xall)
        else:
            self.first = np.zeros(n + 1, np.int32)
            self.jlist = np.empty(0, np.int32)
            self.touching = np.empty(0, np.bool_)

    def _ghosted(self, atoms, name: str, owner: np.ndarray) -> np.ndarray:
        """Column ``name`` with each ghost row set from its owner's."""
        rows = atoms.with_ghosts(name, self.nlocal + len(owner))
        rows[self.nlocal:] = rows[owner]
        return rows

    def _follow_storage(self, atoms) -> None:
        """The atoms' columns grew since the build (new buffers, owned rows copied): put the
        ghost rows into the new buffers and view those."""
        n, nall = self.nlocal, self.nlocal + self.nghost
        old = (self.xall, self.vall, self.omegaall, self.radius, self.rmass, self.type,
               self.mask)
        atoms.ghost_room(nall)
        new = tuple(atoms.with_ghosts(name, nall) for name in
                    ("x", "v", "omega", "radius", "rmass", "type", "mask"))
        for a, b in zip(old, new):
            b[n:] = a[n:]
        (self.xall, self.vall, self.omegaall, self.radius, self.rmass, self.type,
         self.mask) = new
        self._xstorage = atoms.storage("x")

    def pairs(self, xall):
        """The half list for coordinates xall (rows as this list's atoms)."""
        ex_type, ex1, ex2 = self.exclusions
        if self.multi:
            first, jlist, touching = neighbor_multi.build_half_size_multi(
                xall, self.radius, self.type, self.mask, self.collection, self.nlocal,
                self.skin, self.newton, self.dimension, ex_type, ex1, ex2, self.boxlo,
                self.boxhi, self.bsublo, self.bsubhi, self.cutcollsq, self.binsize,
                self.size_hint)
        elif self.multi_old:
            first, jlist, touching = neighbor_multi.build_half_size_multi_old(
                xall, self.radius, self.type, self.mask, self.nlocal, self.skin, self.newton,
                self.dimension, ex_type, ex1, ex2, self.boxlo, self.boxhi, self.bsublo,
                self.bsubhi, self.cutneighmax, self.cutneighmin, self.cutneighsq,
                self.binsize, self.size_hint)
        elif self.nsq:
            first, jlist, touching = engine.build_half_size_nsq(
                xall, self.radius, self.type, self.tag, self.mask, self.nlocal, self.skin,
                self.newton, ex_type, ex1, ex2, self.size_hint)
        else:
            first, jlist, touching = self.binned_pairs(xall, self.skin, self.size_hint)
        if self.exclude_molecule is not None:
            first, jlist, touching = self.drop_molecule_pairs(first, jlist, touching)
        if self.nlocal and int(np.diff(first).max()) > self.one:
            raise LammpsError("Neighbor list overflow, boost neigh_modify one")
        return first, jlist, touching

    def drop_molecule_pairs(self, first, jlist, touching=None):
        """A list built for these rows without the molecule-excluded pairs."""
        bits, intra = self.exclude_molecule
        empty = np.empty(0, np.bool_)
        first, jlist, kept_touching = engine.drop_molecule_pairs(
            first, jlist, empty if touching is None else touching, self.mask, self.molecule,
            bits, intra)
        return first, jlist, kept_touching

    def binned_pairs(self, xall, skin: float, size_hint: int = 0):
        """The binned half list for coordinates xall within radi + radj + skin."""
        ex_type, ex1, ex2 = self.exclusions
        return engine.build_half_size(
            xall, self.radius, self.type, self.mask, self.nlocal, skin, self.newton,
            self.dimension, ex_type, ex1, ex2, self.boxlo, self.boxhi, self.bsublo,
            self.bsubhi, self.cutneighmax, self.binsize, size_hint, self.tri, self.tag,
            self.delta)

    def _pbc_flags(self) -> np.ndarray:
        """CommBrick::setup's pbc flags of each ghost's swap (x y z yz xz xy): a triclinic
        swap in y also flags xy, one in z flags yz and xz."""
        flags = np.zeros((len(self.src), 6))
        rows = np.arange(len(self.src))
        flags[rows, self.swapdim] = self.direction
        if self.triclinic:
            flags[:, 5] += np.where(self.swapdim == 1, self.direction, 0.0)
            flags[:, 3] += np.where(self.swapdim == 2, self.direction, 0.0)
            flags[:, 4] += np.where(self.swapdim == 2, self.direction, 0.0)
        return flags

    def _triclinic_shifts(self) -> np.ndarray:
        """Each ghost's shift from its source in the current box (AtomVec::pack_comm:
        pbc0 xprd + pbc5 xy + pbc4 xz, pbc1 yprd + pbc3 yz, pbc2 zprd)."""
        h = self.box.h
        p = self.pbc_flags
        shift = np.empty((len(self.src), 3))
        shift[:, 0] = p[:, 0] * h[0] + p[:, 5] * h[5] + p[:, 4] * h[4]
        shift[:, 1] = p[:, 1] * h[1] + p[:, 3] * h[3]
        shift[:, 2] = p[:, 2] * h[2]
        return shift

    @property
    def xbuild(self) -> np.ndarray:
        """The positions at the build; a list built before any compute asked for them
        (a compute defined after the run's setup) has only the current ones."""
        return self.xall if self._xbuild is None else self._xbuild

    @property
    def npairs(self) -> int:
        return len(self.jlist)

    def release_rows(self) -> None:
        """Drop the rows (coordinates, velocities, radii, masses, types, masks) of a list
        being replaced, before its successor is built: only its pairs and tags are needed
        after that (to carry the shear history over), so the two lists' rows never
        coexist."""
        empty = np.empty((0, 3))
        self.xall = self.vall = self.omegaall = empty
        self._xbuild = None
        self.radius = self.rmass = np.empty(0)
        self.type = self.mask = np.empty(0, np.int32)
        self._xstorage = None

    def forward(self, atoms) -> None:
        """Ghost positions and velocities from their owners, as forward_comm each step."""
        if atoms.n != self.nlocal:
            raise LammpsError(
                f"Internal error: {atoms.n} atoms but the neighbor list was built for "
                f"{self.nlocal}; atoms may only be added or removed before a rebuild")
        if atoms.storage("x") is not self._xstorage:
            self._follow_storage(atoms)
        if not self.nghost and not self.triclinic:
            return   # no ghosts: the list's owned rows are the atoms' own, nothing to forward
        if self.triclinic:
            if self.fresh:
                # LAMMPS forwards nothing on a step that rebuilt: the ghosts are borders'
                self.fresh = False
                engine.forward_tri_velocities(self.xall, self.vall, self.omegaall, atoms.x,
                                              atoms.v, atoms.omega, self.nlocal, self.src)
                if self.vremap:
                    dv, moving = self._deform_velocity_shift()
                    engine.deform_ghost_velocities(self.vall, self.nlocal, self.src, dv,
                                                    moving)
                return
            if self.deforming:
                self.shift = self._triclinic_shifts()
            if self.vremap:
                dv, moving = self._deform_velocity_shift()
                engine.forward_tri_deforming(self.xall, self.vall, self.omegaall, atoms.x,
                                             atoms.v, atoms.omega, self.nlocal, self.src,
                                             self.shift, dv, moving)
                return
            engine.forward_tri(self.xall, self.vall, self.omegaall, atoms.x, atoms.v,
                               atoms.omega, self.nlocal, self.src, self.shift)
            return
        if self.deforming:
            self.shift = self.direction * self.box.prd[self.swapdim]
        if self.vremap:
            dv, moving = self._deform_velocity_shift()
            engine.forward_deforming(self.xall, self.vall, self.omegaall, atoms.x, atoms.v,
                                     atoms.omega, self.nlocal, self.src, self.swapdim,
                                     self.shift, dv, moving)
            return
        engine.forward(self.xall, self.vall, self.omegaall, atoms.x, atoms.v, atoms.omega,
                       self.nlocal, self.src, self.swapdim, self.shift)

    def _deform_velocity_shift(self):
        """Per ghost: the velocity the deforming box adds across its boundary, from the pbc
        flags of its swap as LAMMPS sums them (x: pbc0 h0 + pbc5 h5 + pbc4 h4, y: pbc1 h1 +
        pbc3 h3, z: pbc2 h2; an orthogonal swap sets one flag), and whether its atom is in
        the deforming group."""
        box = self.box
        rate = box.h_rate
        pbc = self.pbc_flags if self.triclinic else self._pbc_flags()
        dv = np.empty((len(self.src), 3))
        dv[:, 0] = pbc[:, 0] * rate[0] + pbc[:, 5] * rate[5] + pbc[:, 4] * rate[4]
        dv[:, 1] = pbc[:, 1] * rate[1] + pbc[:, 3] * rate[3]
        dv[:, 2] = pbc[:, 2] * rate[2]
        moving = (self.mask[self.nlocal:] & box.deform_groupbit) != 0
        return dv, moving

    def refresh_owned(self, atoms) -> None:
        """The owned rows are the atoms' own; ghost rows keep what the last forward
        communicated (as a LAMMPS compute between steps sees ghost atoms). Only columns that
        grew since the build need following."""
        if atoms.n == self.nlocal and atoms.storage("x") is not self._xstorage:
            self._follow_storage(atoms)

    def reverse(self, fall, tall) -> None:
        engine.reverse(fall, tall, self.nlocal, self.src)


@dataclass(eq=False)
class ListRequest:
    """A neighbor list some style asks for (NeighRequest): what the info block reports.
    ``skip``: a skip list (a hybrid sub-style's), built from request ``skip_from``;
    ``cut``: a custom cutoff as the info block shows it."""

    requestor: object
    kind: str
    name: str
    occasional: bool
    history: bool
    size: bool
    full: bool = False
    skip: bool = False
    cut: str | None = None
    skip_from: int | None = field(default=None, init=False)

    def same_as(self, other: "ListRequest") -> bool:
        return (self.requestor is other.requestor and self.occasional == other.occasional
                and self.history == other.history and self.size == other.size
                and self.full == other.full and self.skip == other.skip
                and self.cut == other.cut and self.skip_from == other.skip_from)


def collection_count(system) -> int:
    """How many collections neighbor multi has now (comm_modify cutoff/multi counts them)."""
    s = system.neighbor
    if s.collection_types is not None:
        return len(s.collection_types)
    if s.collection_cuts is not None:
        return len(s.collection_cuts)
    return system.atoms.ntypes


class Collections:
    """neighbor multi's collections (Neighbor::init, build_collection, CommBrick::setup):
    by type (one per type unless neigh_modify collection/type groups them) or, with
    collection/interval, by diameter (a grain belongs to the first interval whose cutoff is
    at least its diameter, the gran styles' atom2cut). ``cutsq[a, b]``: the squared list
    cutoff between collections a and b; ``cutghost[a]``: collection a's ghost cutoff in
    comm mode multi."""

    def __init__(self, system, cutneighsq: np.ndarray, skin: float):
        s = system.neighbor
        ntypes = system.atoms.ntypes
        self.cuts = None
        self.type2collection = np.arange(-1, ntypes, dtype=np.int64)
        if s.collection_types is not None:
            for c, types in enumerate(s.collection_types):
                for t in types:
                    if t <= ntypes:
                        self.type2collection[t] = c
        if s.collection_cuts is not None:
            # a finite-size pair style: cutoffs from the intervals' radii (radii2cut)
            self.cuts = np.array(s.collection_cuts)
            n = len(self.cuts)
            radii = 0.5 * self.cuts
            self.cutsq = np.zeros((n, n))
            for a in range(n):
                for b in range(n):
                    cut = radii[a] + radii[b] + skin
                    self.cutsq[a, b] = cut * cut
        else:
            n = collection_count(system)
            self.cutsq = np.zeros((n, n))
            for i in range(1, ntypes + 1):
                a = self.type2collection[i]
                for j in range(1, ntypes + 1):
                    b = self.type2collection[j]
                    if cutneighsq[i, j] > self.cutsq[a, b]:
                        self.cutsq[a, b] = self.cutsq[b, a] = cutneighsq[i, j]
        self.n = n
        # CommBrick::setup (mode multi): the largest cutoff to any collection (reduce/multi:
        # to collections no larger), or comm_modify cutoff/multi if larger
        self.cutghost = np.zeros(n)
        for a in range(n):
            cut = system.comm_cutoff_multi.get(a, 0.0)
            for b in range(n):
                if system.comm_reduce_multi and self.cutsq[b, b] > self.cutsq[a, a]:
                    continue
                cut = max(cut, math.sqrt(self.cutsq[a, b]))
            self.cutghost[a] = cut

    def of(self, types: np.ndarray, radius: np.ndarray) -> np.ndarray:
        """Neighbor::build_collection: the collection of each atom."""
        if self.cuts is None:
            return self.type2collection[types]
        collection = np.searchsorted(self.cuts, 2.0 * radius, side="left")
        if len(collection) and int(collection.max()) >= self.n:
            raise LammpsError("Atom cutoff exceeds interval cutoffs for multi")
        return collection.astype(np.int64)


class Neighbor:
    """lmp.neighbor: settings come from lmp.system.neighbor (neighbor, neigh_modify)."""

    def __init__(self, lmp):
        self.lmp = lmp
        self.ncalls = 0
        self.ndanger = 0
        self.ago = -1
        self.lastcall = -1
        self.list: NeighList | None = None
        self.cutneighmax = 0.0
        self.cutghost = 0.0
        self.skin = 0.0
        self.triggersq = 0.0
        self.boxcheck = False
        self.reneighbor_fixes: list = []
        self.exclusions = (np.zeros((0, 0), np.bool_), np.zeros(0, np.int32),
                           np.zeros(0, np.int32))
        self.exclude_molecule = None
        self.requests: list[ListRequest] = []
        self.collections: Collections | None = None
        self.cutneighmin = 0.0
        self.cutneighsq = np.zeros((1, 1))
        self._reported: tuple | None = None   # what the last printed info block described
        self.xhold = np.zeros((0, 3))
        self.boxlo_hold = np.zeros(3)
        self.boxhi_hold = np.zeros(3)

    @property
    def settings(self):
        return self.lmp.system.neighbor

    # -- run init ---------------------------------------------------------------------------
    def init(self) -> None:
        """Neighbor::init: cutoffs, trigger distance, exclusions, list requests; prints the
        info block when the lists differ from the last run's."""
        system = self.lmp.system
        s = self.settings
        self.ncalls = self.ndanger = 0
        if s.delay > 0 and s.delay % s.every != 0:
            raise LammpsError("Neighbor delay must be 0 or multiple of every setting")
        if s.page < 10 * s.one:
            raise LammpsError("Neighbor page size must be >= 10x the one atom setting")
        self.skin = system.skin
        self.triggersq = 0.25 * self.skin * self.skin
        periodic = system.box.periodic
        self.boxcheck = domain.box_changes(system) and bool(
            periodic[0] or periodic[1] or (system.dimension == 3 and periodic[2]))

        ntypes = system.atoms.ntypes
        pair = system.pair
        self.cutneighmax = 0.0
        self.cutneighmin = math.inf
        cutneighsq = np.zeros((ntypes + 1, ntypes + 1))
        for i in range(1, ntypes + 1):
            for j in range(1, ntypes + 1):
                cutoff = math.sqrt(pair.cutsq[i, j]) if pair is not None else 0.0
                cut = cutoff + (self.skin if cutoff > 0.0 else 0.0)
                cutneighsq[i, j] = cut * cut
                self.cutneighmax = max(self.cutneighmax, cut)
                self.cutneighmin = min(self.cutneighmin, cut)
        self.cutneighsq = cutneighsq
        self.cutghost = max(self.cutneighmax, system.comm_cutoff or 0.0)
        self.collections = None
        if s.style == "multi":
            self.collections = Collections(system, cutneighsq, self.skin)
            # Comm::get_comm_cutoff: comm_modify cutoff/multi values count, the cutoffs
            # derived from the collections do not
            if system.comm_mode == "multi" and system.comm_cutoff_multi:
                self.cutghost = max(self.cutghost, max(system.comm_cutoff_multi.values()))

        if system.box.triclinic and s.style != "bin":
            raise LammpsError(f"Neighbor style {s.style} in a triclinic box exists in LAMMPS "
                              "but is not modelled by pylmp (neighbor bin is)")
        self.reneighbor_fixes = [f for f in system.fixes if f.force_reneighbor]
        self.exclusions = self._exclusions(ntypes)
        self.exclude_molecule = self._molecule_exclusions()
        self.requests = self._requests()
        report = (s.style, s.page, s.one, tuple(self.requests))
        if self.requests and not self._same_report(report):
            self.lmp.out.message(self.info_block())
        self._reported = report
        if system.comm_mode == "multi" and s.style != "multi":
            raise LammpsError(
                "Cannot use comm mode multi without multi-style neighbor lists")

    def _exclusions(self, ntypes: int):
        s = self.settings
        ex_type = np.zeros((ntypes + 1, ntypes + 1) if s.exclude_types else (0, 0), np.bool_)
        for a, b in s.exclude_types:
            if a <= 0 or a > ntypes or b <= 0 or b > ntypes:
                raise LammpsError("Invalid atom type in neighbor exclusion list")
            ex_type[a, b] = ex_type[b, a] = True
        ex1 = np.array([a for a, _ in s.exclude_groups], np.int32)
        ex2 = np.array([b for _, b in s.exclude_groups], np.int32)
        return ex_type, ex1, ex2

    def _molecule_exclusions(self):
        """(group bits, intra flags) of the molecule exclusions, None without any: the build
        then filters its pairs (nothing else changes when a deck has none)."""
        s = self.settings
        if not s.exclude_molecules:
            return None
        bits = np.array([1 << index for index, _ in s.exclude_molecules], np.int32)
        intra = np.array([flag for _, flag in s.exclude_molecules], np.bool_)
        return bits, intra

    def _requests(self) -> list[ListRequest]:
        """The lists asked for, in LAMMPS's order: the pair's, then the computes'."""
        system = self.lmp.system
        pair = system.pair
        requests = []
        if pair is not None and hasattr(pair, "list_requests"):
            for sub, name, history, skip, cut in pair.list_requests():
                requests.append(ListRequest(sub, "pair", name, False, history,
                                            getattr(sub, "size_list", True), skip=skip,
                                            cut=cut))
        elif pair is not None:
            # a size list, unless the style asks LAMMPS for one by type cutoff (size_list)
            requests.append(ListRequest(pair, "pair", pair.name_given, False, pair.history,
                                        getattr(pair, "size_list", True)))
        for compute in system.computes.values():
            if getattr(compute, "neighbor_request", False):
                full = getattr(compute, "neighbor_full", False)
                if hasattr(pair, "list_requests") and not full:
                    raise LammpsError(f"Compute {compute.style_name} with pair_style hybrid "
                                      "exists in LAMMPS but is not modelled by pylmp")
                # a full list (compute coord/atom) is by type cutoff, never with sizes
                requests.append(ListRequest(compute, "compute", compute.style_name, True,
                                            False, pair is not None and not full, full))
        # Neighbor::morph_skip: each skip list is built from a parent list of the same kind,
        # added as "neighbor class addition"; the parents come in the order the skip lists
        # are met from the last request back
        parents: dict[bool, int] = {}
        for req in reversed(requests[:]):
            if not req.skip:
                continue
            if req.history not in parents:
                parents[req.history] = len(requests)
                requests.append(ListRequest(self, "neighbor", "class addition", False,
                                            req.history, req.size))
            req.skip_from = parents[req.history]
        return requests

    def _same_report(self, report) -> bool:
        old = self._reported
        if old is None or old[:3] != report[:3] or len(old[3]) != len(report[3]):
            return False
        return all(a.same_as(b) for a, b in zip(old[3], report[3]))

    def info_block(self) -> str:
        """Neighbor::print_pairwise_info."""
        system = self.lmp.system
        s = self.settings
        newton = system.newton_pair
        omp = system.pair is not None and system.pair.name_given.endswith("/omp")
        bbox = system.box.bound_hi - system.box.bound_lo
        binsize = self.binsize()
        tri = "/tri" if system.box.triclinic and newton else ""
        copies = self._copy_sources()
        nperpetual = sum(1 for r in self.requests if not r.occasional)
        lines = [
            "Neighbor list info ...",
            f"  update: every = {s.every} steps, delay = {s.delay} steps, "
            f"check = {'yes' if s.check else 'no'}",
            f"  max neighbors/atom: {s.one}, page size: {s.page}",
            f"  master list distance cutoff = {self.cutneighmax:.8g}",
            f"  ghost atom cutoff = {self.cutghost:.8g}",
        ]
        if s.style != "nsq":
            counts = " ".join(f"{math.ceil(b / binsize):g}" for b in bbox)
            lines.append(f"  binsize = {binsize:.8g}, bins = {counts}")
        lines.append(f"  {len(self.requests)} neighbor lists, perpetual/occasional/extra = "
                     f"{nperpetual} {len(self.requests) - nperpetual} 0")
        newton_word = "newton" if newton else "newtoff"
        for k, req in enumerate(self.requests):
            head = f"  ({k + 1}) {req.kind} {req.name}, "
            head += "occasional" if req.occasional else "perpetual"
            if req.skip_from is not None:
                head += f", skip from ({req.skip_from + 1})"
            elif copies[k] is not None:
                head += f", copy from ({copies[k] + 1})"
            lines.append(head)
            attrs = ["full" if req.full else "half", "newton on" if newton else "newton off"]
            if req.size:
                attrs.append("size")
            if req.history:
                attrs.append("history")
            if omp:
                attrs.append("omp")
            if req.cut is not None:
                attrs.append(f"cut {req.cut}")
            lines.append("      attributes: " + ", ".join(attrs))
            if req.skip_from is not None:
                build = f"skip/half{'/size' if req.size else ''}"
                stencil, binning = "none", "none"
            elif copies[k] is not None:
                build, stencil, binning = "copy", "none", "none"
            elif req.full:
                if s.style == "nsq":
                    build, stencil, binning = "full/nsq", "none", "none"
                elif s.style.startswith("multi"):
                    # multi/old prints "multi/old" in place of multi
                    build = f"full/{s.style}{'' if s.style == 'multi/old' else '/atomonly'}"
                    stencil = f"full/{s.style}/{system.dimension}d"
                    binning = "multi" if s.style == "multi" else "standard"
                else:
                    build, stencil = "full/bin/atomonly", f"full/bin/{system.dimension}d"
                    binning = "standard"
            elif s.style == "nsq":
                build = f"half/{'size/' if req.size else ''}nsq/{newton_word}"
                stencil, binning = "none", "none"
            elif s.style == "multi/old":
                build = f"half/{'size/' if req.size else ''}multi/old/{newton_word}"
                stencil = f"{'half' if newton else 'full'}/multi/old/{system.dimension}d"
                binning = "standard"
            elif s.style == "multi":
                build = f"half/{'size/' if req.size else ''}multi/atomonly/{newton_word}"
                stencil = f"{'half' if newton else 'full'}/multi/{system.dimension}d"
                binning = "multi"
            else:
                build = f"half/{'size/' if req.size else ''}bin/atomonly/{newton_word}{tri}"
                stencil = f"{'half' if newton else 'full'}/bin/{system.dimension}d{tri}"
                binning = "standard"
            if omp and build != "copy":
                build += "/omp"
            lines += [f"      pair build: {build}", f"      stencil: {stencil}",
                      f"      bin: {binning}"]
        return "\n".join(lines)

    def _copy_sources(self) -> list:
        """Neighbor::morph_copy_trim: an occasional list identical to a perpetual list
        without history is a copy of it; of two identical perpetual lists (hybrid
        sub-styles') the first is a copy of the second. Skip lists and their parents are
        never copies."""
        sources = []
        for k, req in enumerate(self.requests):
            source = None
            if req.skip or req.kind == "neighbor":
                pass
            elif req.occasional:
                if not req.history:
                    source = next((j for j, other in enumerate(self.requests)
                                   if j != k and not other.occasional and not other.history
                                   and not other.skip and other.kind != "neighbor"
                                   and other.size == req.size
                                   and other.full == req.full), None)
            else:
                source = next((j for j in range(k + 1, len(self.requests))
                               if self._identical(req, self.requests[j])), None)
            sources.append(source)
        return sources

    @staticmethod
    def _identical(a: ListRequest, b: ListRequest) -> bool:
        return (not b.occasional and not b.skip and b.kind == a.kind
                and b.history == a.history and b.size == a.size and b.cut == a.cut)

    def binsize(self) -> float:
        """NBinStandard's target bin size: neigh_modify binsize, else half the cutoff (the box
        length without a cutoff)."""
        if self.settings.binsize > 0.0:
            return self.settings.binsize
        # Neighbor::print_pairwise_info: multi reports the bins of the smallest cutoff
        multi = self.settings.style.startswith("multi") and math.isfinite(self.cutneighmin)
        binsize = 0.5 * (self.cutneighmin if multi else self.cutneighmax)
        if binsize == 0.0:
            box = self.lmp.system.box
            binsize = float(box.hi[0] - box.lo[0])
        return binsize

    # -- per run and per step -----------------------------------------------------------------
    def setup_bins(self) -> None:
        """CommBrick::setup's zero-cutoff warning, then Neighbor::setup_bins (NBinStandard):
        the checks LAMMPS makes when the box is set up or changes size."""
        warn_zero_comm_cutoff(self.lmp)
        s = self.settings
        if s.style == "nsq":
            return
        system = self.lmp.system
        bbox = system.box.bound_hi - system.box.bound_lo
        for binsize in self._bin_sizes():
            binsizeinv = 1.0 / binsize
            if any(b * binsizeinv > MAXSMALLINT for b in bbox):
                raise LammpsError("Domain too large for neighbor bins")
            for d in range(3):
                nbin = max(int(bbox[d] * binsizeinv), 1) if d < system.dimension else 1
                if binsize * nbin / bbox[d] > CUT2BIN_RATIO:
                    raise LammpsError("Cannot use neighbor bins - box size << cutoff")

    def _bin_sizes(self) -> list[float]:
        """The target bin size of each grid: one (NBinStandard), or one per collection
        (NBinMulti: neigh_modify binsize sizes the smallest collection's)."""
        collections = self.collections
        if self.settings.style != "multi" or collections is None or collections.n == 0:
            return [self.binsize()]
        box = self.lmp.system.box
        diagonal = np.diag(collections.cutsq)
        smallest = int(np.argmin(diagonal))
        sizes = []
        for c, cutsq in enumerate(diagonal):
            size = (self.settings.binsize if c == smallest and self.settings.binsize > 0.0
                    else 0.5 * math.sqrt(cutsq))
            sizes.append(size if size > 0.0 else float(box.hi[0] - box.lo[0]))
        return sizes

    def decide(self) -> bool:
        """Neighbor::decide: rebuild now?"""
        system = self.lmp.system
        step = system.ntimestep
        for fix in self.reneighbor_fixes:
            if fix.next_reneighbor == step:
                return True
        # restart files are written on rebuild steps (an output stand-in may have none)
        restart = getattr(self.lmp.schedule, "restart", None)
        if restart is not None and restart.active and restart.next == step:
            return True
        s = self.settings
        self.ago += 1
        if self.ago >= s.delay and self.ago % s.every == 0:
            if s.once:
                return False
            if not s.check:
                return True
            return self.check_distance()
        return False

    def check_distance(self) -> bool:
        """Neighbor::check_distance: some atom moved more than half the skin (less what the
        box corners moved) since the last build; counts dangerous builds."""
        s = self.settings
        if self.boxcheck:
            box = self.lmp.system.box
            if box.triclinic:
                delta1, delta2 = self._corner_motion(box)
            else:
                delta1 = _distance(box.lo, self.boxlo_hold)
                delta2 = _distance(box.hi, self.boxhi_hold)
            delta = 0.5 * (self.skin - (delta1 + delta2))
            if delta < 0.0:
                delta = 0.0
            deltasq = delta * delta
        else:
            deltasq = self.triggersq
        atoms = self.lmp.system.atoms
        flag = engine.max_displacement_exceeded(atoms.x, self.xhold, atoms.n, deltasq)
        if flag and self.ago == max(s.every, s.delay):
            self.ndanger += 1
        return bool(flag)

    def _corner_motion(self, box) -> tuple[float, float]:
        """Neighbor::check_distance for a triclinic box: the largest and (as LAMMPS's
        if/else-if finds it) second largest motion of the box corners since the build."""
        corners = domain.box_corners(box)
        delta1 = delta2 = 0.0
        for k in range(8):
            d = corners[k] - self.corners_hold[k]
            delta = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
            if delta > delta1:
                delta1 = delta
            elif delta > delta2:
                delta2 = delta
        return delta1, delta2

    def build(self) -> None:
        """Neighbor::build (with CommBrick::borders before it): ghosts and the half list."""
        system = self.lmp.system
        self.ago = 0
        self.ncalls += 1
        self.lastcall = system.ntimestep
        atoms = system.atoms
        if self.settings.check:
            if self.xhold.shape == atoms.x.shape:
                self.xhold[:] = atoms.x
            else:
                self.xhold = atoms.x.copy()
            self.boxlo_hold = system.box.lo.copy()
            self.boxhi_hold = system.box.hi.copy()
            if system.box.triclinic:
                self.corners_hold = domain.box_corners(system.box)
        pair = system.pair
        # buffers sized a little above the last list's pair count: one pass of the search
        hint = int(1.25 * self.list.npairs) if self.list is not None else 0
        if self.list is not None:
            self.list.release_rows()
        self.list = NeighList(self.lmp, self.cutghost, self.skin, self.cutneighmax,
                              system.newton_pair, self.exclusions, with_pairs=pair is not None,
                              size_hint=hint, keep_build_positions=any(
                                  getattr(c, "neighbor_request", False)
                                  for c in system.computes.values()))

    def reset_timestep(self, step: int) -> None:
        """Neighbor::reset_timestep: forget when the last build was."""
        self.lastcall = -1

    # -- end-of-run statistics ------------------------------------------------------------
    def total_neighbors(self) -> int:
        """Neighbor::get_nneigh_half: pairs in the first requested list that is no skip
        list (0 without one)."""
        pair = self.lmp.system.pair
        if self.list is None or pair is None:
            return 0
        # the first list asked for that is not a skip list (hybrid: a sub-style's list
        # holding all pairs; none when every sub-style has a skip list)
        if all(req.skip for req in self.requests if req.kind == "pair"):
            return 0
        return self.list.npairs

    def total_full_neighbors(self) -> int | None:
        """Neighbor::get_nneigh_full: pairs in the first full list (a compute's occasional
        list, 0 if not built yet); None when no style asked for a full list."""
        for req in self.requests:
            if req.full:
                return req.requestor.full_list_size()
        return None

    @property
    def nghost(self) -> int:
        return 0 if self.list is None else self.list.nghost
