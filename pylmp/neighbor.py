"""The neighbor engine (LAMMPS's Neighbor with CommBrick's ghost atoms, on one rank).

``lmp.neighbor`` decides when to rebuild (Neighbor::decide + check_distance), builds ghost
atoms and the half neighbor list the pair style needs (pylmp.engine.neighbor), counts builds
and dangerous builds, and prints LAMMPS's "Neighbor list info ..." block at run init.
"""

from __future__ import annotations

import math

import numpy as np

from . import domain
from .comm import warn_zero_comm_cutoff
from .engine import neighbor as engine
from .errors import LammpsError

CUT2BIN_RATIO = 100
MAXSMALLINT = 0x7FFFFFFF


class NeighList:
    """One build: owned + ghost atoms (ghosts as LAMMPS's borders makes them) and the half
    list of pairs (i owned, j owned or ghost) within radi + radj + skin."""

    def __init__(self, lmp, cutghost: float, skin: float, cutneighmax: float, newton: bool,
                 exclusions, with_pairs: bool, size_hint: int = 0):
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
        self.boxlo = box.lo.copy()
        self.boxhi = box.hi.copy()
        self.binsize = system.neighbor.binsize
        self.nsq = system.neighbor.style == "nsq"
        self.one = system.neighbor.one
        self.exclusions = exclusions
        self.size_hint = size_hint
        maxneed = np.zeros(3, np.int64)
        prd = box.prd
        for d in range(system.dimension):
            if box.boundary[d][0] == "p":
                maxneed[d] = int(cutghost / prd[d]) + 1
        self.xall, self.src, self.swapdim, self.shift = engine.borders(
            atoms.x, n, box.lo, box.hi, prd, cutghost, maxneed)
        self.nghost = len(self.src)
        # the positions the bins were laid with: occasional lists built later search these
        # bins (LAMMPS bins atoms only at a rebuild) while measuring current distances
        self.xbuild = self.xall.copy()
        # a box that deforms during the run shifts its images by its current lengths
        # (forward_comm's pbc * prd), so each ghost keeps the direction of its shift
        self.box = box
        self.deforming = any(fix.box_change for fix in system.fixes)
        self.direction = np.sign(self.shift) if self.deforming else None
        self.vremap = self.deforming and box.deform_vremap
        owner = engine.owners(self.src, n)
        rows = np.concatenate([np.arange(n), owner])
        self.radius = atoms.radius[rows].copy()
        self.rmass = atoms.rmass[rows].copy()
        self.type = atoms.type[rows].copy()
        self.mask = atoms.mask[rows].copy()
        # IDs as int32, LAMMPS's tagint, where they fit
        self.tag = atoms.id[rows].astype(np.int32 if n == 0 or atoms.max_id() <= MAXSMALLINT
                                         else np.int64)
        nall = n + self.nghost
        self.vall = np.zeros((nall, 3))
        self.omegaall = np.zeros((nall, 3))
        self.dimension = system.dimension
        if with_pairs:
            self.first, self.jlist, self.touching = self.pairs(self.xall)
        else:
            self.first = np.zeros(n + 1, np.int32)
            self.jlist = np.empty(0, np.int32)
            self.touching = np.empty(0, np.bool_)

    def pairs(self, xall):
        """The half list for coordinates xall (rows as this list's atoms)."""
        ex_type, ex1, ex2 = self.exclusions
        if self.nsq:
            first, jlist, touching = engine.build_half_size_nsq(
                xall, self.radius, self.type, self.tag, self.mask, self.nlocal, self.skin,
                self.newton, ex_type, ex1, ex2, self.size_hint)
        else:
            first, jlist, touching = engine.build_half_size(
                xall, self.radius, self.type, self.mask, self.nlocal, self.skin, self.newton,
                self.dimension, ex_type, ex1, ex2, self.boxlo, self.boxhi, self.cutneighmax,
                self.cutghost, self.binsize, self.size_hint)
        if self.nlocal and int(np.diff(first).max()) > self.one:
            raise LammpsError("Neighbor list overflow, boost neigh_modify one")
        return first, jlist, touching

    @property
    def npairs(self) -> int:
        return len(self.jlist)

    def release_rows(self) -> None:
        """Drop the per-row copies (coordinates, velocities, radii, masses, types, masks) of a
        list being replaced, before its successor is built: only its pairs and tags are
        needed after that (to carry the shear history over), so the two lists' copies never
        coexist."""
        empty = np.empty((0, 3))
        self.xall = self.vall = self.omegaall = empty
        self.radius = self.rmass = np.empty(0)
        self.type = self.mask = np.empty(0, np.int32)

    def forward(self, atoms) -> None:
        """Ghost positions and velocities from their owners, as forward_comm each step."""
        if atoms.n != self.nlocal:
            raise LammpsError(
                f"Internal error: {atoms.n} atoms but the neighbor list was built for "
                f"{self.nlocal}; atoms may only be added or removed before a rebuild")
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
        pbc = np.zeros((len(self.src), 6))
        pbc[np.arange(len(self.src)), self.swapdim] = self.direction
        dv = np.empty((len(self.src), 3))
        dv[:, 0] = pbc[:, 0] * rate[0] + pbc[:, 5] * rate[5] + pbc[:, 4] * rate[4]
        dv[:, 1] = pbc[:, 1] * rate[1] + pbc[:, 3] * rate[3]
        dv[:, 2] = pbc[:, 2] * rate[2]
        moving = (self.mask[self.nlocal:] & box.deform_groupbit) != 0
        return dv, moving

    def refresh_owned(self, atoms) -> None:
        """Owned rows only; ghost rows keep what the last forward communicated (as a LAMMPS
        compute between steps sees ghost atoms)."""
        self.xall[: self.nlocal] = atoms.x
        self.vall[: self.nlocal] = atoms.v
        self.omegaall[: self.nlocal] = atoms.omega

    def reverse(self, fall, tall) -> None:
        engine.reverse(fall, tall, self.nlocal, self.src)


class ListRequest:
    """A neighbor list some style asks for (NeighRequest): what the info block reports."""

    def __init__(self, requestor, kind: str, name: str, occasional: bool, history: bool,
                 size: bool, full: bool = False):
        self.requestor = requestor
        self.kind = kind
        self.name = name
        self.occasional = occasional
        self.history = history
        self.size = size
        self.full = full

    def same_as(self, other: "ListRequest") -> bool:
        return (self.requestor is other.requestor and self.occasional == other.occasional
                and self.history == other.history and self.size == other.size
                and self.full == other.full)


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
        self.requests: list[ListRequest] = []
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
        for i in range(1, ntypes + 1):
            for j in range(1, ntypes + 1):
                cutoff = math.sqrt(pair.cutsq[i, j]) if pair is not None else 0.0
                cut = cutoff + (self.skin if cutoff > 0.0 else 0.0)
                self.cutneighmax = max(self.cutneighmax, cut)
        self.cutghost = max(self.cutneighmax, system.comm_cutoff or 0.0)

        self.reneighbor_fixes = [f for f in system.fixes if f.force_reneighbor]
        self.exclusions = self._exclusions(ntypes)
        self.requests = self._requests()
        report = (s.style, s.page, s.one, tuple(self.requests))
        if self.requests and not self._same_report(report):
            self.lmp.out.message(self.info_block())
        self._reported = report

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

    def _requests(self) -> list[ListRequest]:
        """The lists asked for, in LAMMPS's order: the pair's, then the computes'."""
        system = self.lmp.system
        pair = system.pair
        requests = []
        if pair is not None:
            requests.append(ListRequest(pair, "pair", pair.name_given, False, pair.history,
                                        True))
        for compute in system.computes.values():
            if getattr(compute, "neighbor_request", False):
                # a full list (compute coord/atom) is by type cutoff, never with sizes
                full = getattr(compute, "neighbor_full", False)
                requests.append(ListRequest(compute, "compute", compute.style_name, True,
                                            False, pair is not None and not full, full))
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
        bbox = system.box.hi - system.box.lo
        binsize = self.binsize()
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
            if copies[k] is not None:
                head += f", copy from ({copies[k] + 1})"
            lines.append(head)
            attrs = ["full" if req.full else "half", "newton on" if newton else "newton off"]
            if req.size:
                attrs.append("size")
            if req.history:
                attrs.append("history")
            if omp:
                attrs.append("omp")
            lines.append("      attributes: " + ", ".join(attrs))
            if copies[k] is not None:
                build, stencil, binning = "copy", "none", "none"
            elif req.full:
                if s.style == "nsq":
                    build, stencil, binning = "full/nsq", "none", "none"
                else:
                    build, stencil = "full/bin/atomonly", f"full/bin/{system.dimension}d"
                    binning = "standard"
            elif s.style == "nsq":
                build = f"half/{'size/' if req.size else ''}nsq/{newton_word}"
                stencil, binning = "none", "none"
            else:
                build = f"half/{'size/' if req.size else ''}bin/atomonly/{newton_word}"
                stencil = f"{'half' if newton else 'full'}/bin/{system.dimension}d"
                binning = "standard"
            if omp and build != "copy":
                build += "/omp"
            lines += [f"      pair build: {build}", f"      stencil: {stencil}",
                      f"      bin: {binning}"]
        return "\n".join(lines)

    def _copy_sources(self) -> list:
        """Neighbor::morph_copy_trim: a list identical to an earlier perpetual list without
        history (or any perpetual one, for an occasional list) is a copy of it."""
        sources = []
        for k, req in enumerate(self.requests):
            source = None
            if not req.history:
                for j, other in enumerate(self.requests):
                    if (j == k or other.occasional or other.history or other.size != req.size
                            or other.full != req.full):
                        continue
                    if req.occasional or j < k:
                        source = j
                        break
            sources.append(source)
        return sources

    def binsize(self) -> float:
        """NBinStandard's target bin size: neigh_modify binsize, else half the cutoff (the box
        length without a cutoff)."""
        if self.settings.binsize > 0.0:
            return self.settings.binsize
        binsize = 0.5 * self.cutneighmax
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
        bbox = system.box.hi - system.box.lo
        binsize = self.binsize()
        binsizeinv = 1.0 / binsize
        if any(b * binsizeinv > MAXSMALLINT for b in bbox):
            raise LammpsError("Domain too large for neighbor bins")
        for d in range(3):
            nbin = max(int(bbox[d] * binsizeinv), 1) if d < system.dimension else 1
            if binsize * nbin / bbox[d] > CUT2BIN_RATIO:
                raise LammpsError("Cannot use neighbor bins - box size << cutoff")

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
            delta1 = float(np.sqrt(np.sum((box.lo - self.boxlo_hold) ** 2)))
            delta2 = float(np.sqrt(np.sum((box.hi - self.boxhi_hold) ** 2)))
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
        pair = system.pair
        # buffers sized a little above the last list's pair count: one pass of the search
        hint = int(1.25 * self.list.npairs) if self.list is not None else 0
        if self.list is not None:
            self.list.release_rows()
        self.list = NeighList(self.lmp, self.cutghost, self.skin, self.cutneighmax,
                              system.newton_pair, self.exclusions, with_pairs=pair is not None,
                              size_hint=hint)

    def reset_timestep(self, step: int) -> None:
        """Neighbor::reset_timestep: forget when the last build was."""
        self.lastcall = -1

    # -- end-of-run statistics ------------------------------------------------------------
    def total_neighbors(self) -> int:
        """Neighbor::get_nneigh_half: pairs in the pair style's list (0 without one)."""
        if self.list is None or self.lmp.system.pair is None:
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
