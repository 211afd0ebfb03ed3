"""compute ID group chunk/atom style args keyword value ... (src/compute_chunk_atom.cpp):
a chunk ID from 1 to Nchunk for each atom, 0 for an atom in no chunk.

Styles bin/1d, bin/2d, bin/3d, bin/sphere, bin/cylinder, type, molecule (with fix property/atom
mol or a hybrid style), c_ID, c_ID[i], f_ID, f_ID[i], v_name; keywords region, nchunk, limit, ids,
compress, discard, bound, units, pbc. Bin bounds, bin indices and bin volumes follow LAMMPS's
arithmetic (bin index = static_cast<int>((x - offset) * invdelta), one less below the offset),
vectorised over the atoms. Fix ave/chunk drives it through setup_chunks() and compute_ichunk()
and may lock the chunk count for the span of its averaging."""

from __future__ import annotations

import math
import re

import numpy as np

from ...domain import box_changes, box_rows, lamda_rows
from ...errors import LammpsError
from ...numeric import inumeric, logical, numeric
from ...registry import style
from ..peratom_source import check_peratom_columns
from .common import LammpsCompute

LOWER, CENTER, UPPER, COORD = "lower", "center", "upper", "coord"
BIN_STYLES = ("bin/1d", "bin/2d", "bin/3d", "bin/sphere", "bin/cylinder")
_DIMS = {"x": 0, "y": 1, "z": 2}
# keyword -> words it takes (limit may take one more: max|exact)
_KEYWORDS = {"region": 2, "nchunk": 2, "limit": 2, "ids": 2, "compress": 2, "discard": 2,
             "bound": 4, "units": 2, "pbc": 2}
_CHOICES = {"nchunk": ("once", "every"), "ids": ("once", "nfreq", "every"),
            "discard": ("mixed", "no", "yes"), "units": ("box", "lattice", "reduced")}


def _trunc_int(values: np.ndarray) -> np.ndarray:
    """static_cast<int> of doubles: truncation toward zero."""
    return np.trunc(values).astype(np.int64)


def _bad_radial_bins(rmin: float, rmax: float, nbins: int) -> bool:
    """bin/sphere's and bin/cylinder's radii and bin count, as LAMMPS rejects them."""
    return rmin < 0.0 or rmin >= rmax or nbins < 1


@style("compute", "chunk/atom")
class ComputeChunkAtom(LammpsCompute):
    peratom_flag = True
    scalar_flag = True
    size_peratom_cols = 0

    def settings(self, args):
        if len(args) < 1:
            raise LammpsError("Illegal compute chunk/atom command: missing argument(s)")
        system = self.system
        self.which = args[0]
        self.binflag = self.which in BIN_STYLES
        self.dim = [0, 0, 0]
        self.originflag = [LOWER] * 3
        self.origin = [0.0] * 3
        self.delta = [0.0] * 3
        self.ndim = 0
        self.cfvid = None
        self.argindex = 0
        i = 1
        if self.which == "bin/1d":
            self._readdim(args, i, 0)
            i += 3
        elif self.which == "bin/2d":
            self._readdim(args, i, 0)
            self._readdim(args, i + 3, 1)
            i += 6
        elif self.which == "bin/3d":
            for m in range(3):
                self._readdim(args, i + 3 * m, m)
            i += 9
        elif self.which == "bin/sphere":
            if i + 6 > len(args):
                raise LammpsError("Illegal compute chunk/atom bin/sphere command: missing "
                                  "argument(s)")
            self.sorigin_user = [numeric(w) for w in args[i:i + 3]]
            self.sradmin_user = numeric(args[i + 3])
            self.sradmax_user = numeric(args[i + 4])
            self.nsbin = inumeric(args[i + 5])
            i += 6
        elif self.which == "bin/cylinder":
            self._readdim(args, i, 0)
            i += 3
            self.cdim1, self.cdim2 = [d for d in range(3) if d != self.dim[0]]
            if i + 5 > len(args):
                raise LammpsError("Illegal compute chunk/atom bin/cylinder command: missing "
                                  "argument(s)")
            self.corigin_user = [0.0] * 3
            self.corigin_user[self.cdim1] = numeric(args[i])
            self.corigin_user[self.cdim2] = numeric(args[i + 1])
            self.cradmin_user = numeric(args[i + 2])
            self.cradmax_user = numeric(args[i + 3])
            self.ncbin = inumeric(args[i + 4])
            i += 5
        elif self.which in ("type", "molecule"):
            pass
        else:
            m = re.fullmatch(r"([cfv])_([^\[\]]+)(?:\[(\d+)\])?", self.which)
            if m is None:
                raise LammpsError(f"Invalid compute chunk/atom argument {self.which}")
            self.which, self.cfvid = m.group(1), m.group(2)
            self.argindex = int(m.group(3) or 0)

        self.region_id = None
        nchunk_set = False
        self.nchunkflag = "every"
        self.limit = 0
        self.limitstyle = "max"
        self.limitfirst = False
        self.idsflag = "every"
        self.compress = False
        discard_set = False
        self.discard = "mixed"
        self.minflag = [LOWER] * 3
        self.maxflag = [UPPER] * 3
        self.minvalue = [0.0] * 3
        self.maxvalue = [0.0] * 3
        self.scaleflag = "lattice"
        self.pbcflag = False
        while i < len(args):
            key = args[i]
            if key not in _KEYWORDS:
                raise LammpsError(f"Unknown compute chunk/atom keyword {key}")
            if i + _KEYWORDS[key] > len(args):
                raise LammpsError(f"Illegal compute chunk/atom {key} command: missing "
                                  "argument(s)")
            value = args[i + 1]
            if key == "limit":
                self.limit = inumeric(value)
                if self.limit < 0:
                    raise LammpsError(f"Illegal compute chunk/atom limit value {self.limit}")
                if self.limit and not self.compress:
                    self.limitfirst = True
                i += 2
                if self.limit and i < len(args):
                    if args[i] not in ("max", "exact"):
                        raise LammpsError(
                            f"Unknown compute chunk/atom limit keyword {args[i]}")
                    self.limitstyle = args[i]
                    i += 1
                continue
            if key == "bound":
                if value not in _DIMS:
                    raise LammpsError(f"Unknown compute chunk/atom bound argument {value}")
                d = _DIMS[value]
                self.minflag[d] = LOWER if args[i + 2] == "lower" else COORD
                if self.minflag[d] == COORD:
                    self.minvalue[d] = numeric(args[i + 2])
                self.maxflag[d] = UPPER if args[i + 3] == "upper" else COORD
                if self.maxflag[d] == COORD:
                    self.maxvalue[d] = numeric(args[i + 3])
                i += 4
                continue
            if key == "region":
                if value not in system.regions:
                    raise LammpsError(f"Region {value} for compute chunk/atom does not exist")
                self.region_id = value
            elif key in _CHOICES:
                if value not in _CHOICES[key]:
                    raise LammpsError(f"Unknown compute chunk/atom {key} argument {value}")
                setattr(self, {"nchunk": "nchunkflag", "ids": "idsflag", "discard": "discard",
                               "units": "scaleflag"}[key], value)
                nchunk_set = nchunk_set or key == "nchunk"
                discard_set = discard_set or key == "discard"
            elif key == "compress":
                self.compress = logical(value)
            else:
                self.pbcflag = logical(value)
            i += 2

        self.nchunk_set = nchunk_set
        if not nchunk_set:
            if self.binflag:
                self.nchunkflag = "once" if self.scaleflag == "reduced" else "every"
            if self.which == "type":
                self.nchunkflag = "once"
            if self.which == "molecule":
                self.nchunkflag = "every" if self.region_id is not None else "once"
            if self.compress:
                self.nchunkflag = "every"
        if not discard_set:
            self.discard = "mixed" if self.binflag else "yes"

        if self.which == "molecule" and self.system.atoms.molecule is None:
            raise LammpsError("Compute chunk/atom molecule for non-molecular system")
        if not self.binflag and self.discard == "mixed":
            raise LammpsError("Compute chunk/atom without bins cannot use discard mixed")
        if self.binflag and system.box.triclinic and self.scaleflag != "reduced":
            raise LammpsError("Compute chunk/atom for triclinic boxes requires units reduced")
        w = self.which
        bad = LammpsError(f"Illegal compute chunk/atom {w} command")
        if w in ("bin/1d", "bin/cylinder") and self.delta[0] <= 0.0:
            raise bad
        if w == "bin/2d" and (self.delta[0] <= 0.0 or self.delta[1] <= 0.0
                              or self.dim[0] == self.dim[1]):
            raise bad
        if w == "bin/3d" and (min(self.delta) <= 0.0 or len(set(self.dim)) < 3):
            raise bad
        if w == "bin/sphere":
            if system.dimension == 2 and self.sorigin_user[2] != 0.0:
                raise LammpsError("Compute chunk/atom sphere z origin must be 0.0 for 2d")
            if _bad_radial_bins(self.sradmin_user, self.sradmax_user, self.nsbin):
                raise bad
        if w == "bin/cylinder":
            if system.dimension == 2 and self.dim[0] != 2:
                raise LammpsError("Compute chunk/atom cylinder axis must be z for 2d")
            if _bad_radial_bins(self.cradmin_user, self.cradmax_user, self.ncbin):
                raise bad
        self._check_source()
        self._scale()

        self.nchunk = 0
        self.invoked_setup = -1
        self.invoked_ichunk = -1
        self.ichunk = np.zeros(0, dtype=np.int64)
        self.exclude = np.zeros(0, dtype=bool)
        self.chunk_volume_scalar = 1.0
        self.chunk_volume_vec = None
        self.coord = None
        self.chunkID = None
        self.lockfix = None
        self.lockstart = self.lockstop = 0
        self.lockcount = 0
        self.stored = False   # ids once/nfreq: chunk IDs kept in a per-atom column
        self._store_name = self.system.atoms.extra_name(f"compute chunk/atom {self.id}")

    # -- construction helpers ---------------------------------------------------------------
    def _readdim(self, args, i, m):
        if len(args) < i + 3:
            raise LammpsError("Illegal compute chunk/atom command: missing argument(s)")
        if args[i] not in _DIMS:
            raise LammpsError(f"Illegal compute chunk/atom dimension {args[i]}")
        self.dim[m] = _DIMS[args[i]]
        if self.dim[m] == 2 and self.system.dimension == 2:
            raise LammpsError("Cannot use compute chunk/atom bin z for 2d model")
        word = args[i + 1]
        self.originflag[m] = word if word in (LOWER, CENTER, UPPER) else COORD
        if self.originflag[m] == COORD:
            self.origin[m] = numeric(word)
        self.delta[m] = numeric(args[i + 2])
        self.ndim = max(self.ndim, m + 1)

    def _check_source(self):
        system = self.system
        kind, name, index = self.which, self.cfvid, self.argindex
        if kind in ("c", "f"):
            what = "compute" if kind == "c" else "fix"
            source = system.computes.get(name) if kind == "c" else system.find_fix(name)
            if source is None:
                # LAMMPS 22 Jul 2025 spells the compute message "chunk /atom"
                raise LammpsError(f"Compute ID {name} for compute chunk /atom does not exist"
                                  if kind == "c" else
                                  f"Fix ID {name} for compute chunk/atom does not exist")
            check_peratom_columns(source, "Compute chunk/atom", what, name, index)
        elif kind == "v":
            variables = self.lmp.variables
            if not variables.exists(name):
                raise LammpsError(f"Variable name {name} for compute chunk/atom does not exist")
            if not variables.is_atom_style(name):
                raise LammpsError(f"Compute chunk/atom variable {name} is not atom-style "
                                  "variable")

    def _scale(self):
        if self.scaleflag == "lattice":
            lattice = self.system.lattice
            if lattice is None:
                scales = [1.0, 1.0, 1.0]
            else:
                scales = [lattice.xlattice, lattice.ylattice, lattice.zlattice]
        else:
            scales = [1.0, 1.0, 1.0]
        self.invdelta = [0.0] * 3
        if not self.binflag:
            return
        if self.which in ("bin/1d", "bin/2d", "bin/3d", "bin/cylinder"):
            if self.which == "bin/cylinder":
                self.ndim = 1
            for m in range(self.ndim):
                scale = scales[self.dim[m]]
                self.delta[m] *= scale
                self.invdelta[m] = 1.0 / self.delta[m]
                if self.originflag[m] == COORD:
                    self.origin[m] *= scale
                d = self.dim[m]
                if self.minflag[d] == COORD:
                    self.minvalue[d] *= scale
                if self.maxflag[d] == COORD:
                    self.maxvalue[d] *= scale
        if self.which == "bin/sphere":
            self.sorigin_user = [self.sorigin_user[d] * scales[d] for d in range(3)]
            self.sradmin_user *= scales[0]
            self.sradmax_user *= scales[0]
        if self.which == "bin/cylinder":
            first = scales[self.cdim1]
            self.corigin_user[self.cdim1] *= scales[self.cdim1]
            self.corigin_user[self.cdim2] *= scales[self.cdim2]
            self.cradmin_user *= first
            self.cradmax_user *= first

    # -- run setup ---------------------------------------------------------------------------
    def _box_changes(self) -> bool:
        """Domain::box_change: shrink-wrapping or a fix that deforms the box."""
        return box_changes(self.system)

    def init(self) -> None:
        super().init()
        if self.region_id is not None and self.region_id not in self.system.regions:
            raise LammpsError("Region ID for compute chunk/atom does not exist")
        if self.which == "c" and self.cfvid not in self.system.computes:
            raise LammpsError("Compute ID for compute chunk/atom does not exist")
        if self.which == "f" and self.system.find_fix(self.cfvid) is None:
            raise LammpsError("Fix ID for compute chunk/atom does not exist")
        if self.which == "v" and not self.lmp.variables.exists(self.cfvid):
            raise LammpsError("Variable name for compute chunk/atom does not exist")
        if self.binflag and not self.nchunk_set and not self.compress and \
                self.scaleflag != "reduced":
            if not self._box_changes():
                if self.nchunkflag == "every" and self.invoked_setup >= 0:
                    self.invoked_setup = -1
                self.nchunkflag = "once"
            else:
                self.nchunkflag = "every"
        if self.idsflag == "once" and self.nchunkflag != "once":
            raise LammpsError("Compute chunk/atom ids once but nchunk is not once")

    def setup(self) -> None:
        if self.nchunkflag == "once":
            self.setup_chunks()
        if self.idsflag == "once":
            self.compute_ichunk()
        else:
            self.invoked_ichunk = -1

    # -- what other styles use ---------------------------------------------------------------
    def compute_peratom(self) -> np.ndarray:
        self.invoked_peratom = self.system.ntimestep
        self.setup_chunks()
        self.compute_ichunk()
        return self.ichunk.astype(np.float64)

    def compute_scalar(self) -> float:
        if self.invoked_peratom != self.system.ntimestep:
            self.compute_peratom()
        self.invoked_scalar = self.system.ntimestep
        self.scalar = float(self.nchunk)
        return self.scalar

    def lock(self, fix, startstep: int, stopstep: int) -> None:
        if self.lockfix is None:
            self.lockfix, self.lockstart, self.lockstop = fix, startstep, stopstep
            return
        if startstep != self.lockstart or stopstep != self.lockstop:
            raise LammpsError("Two fix commands using same compute chunk/atom command in "
                              "incompatible ways")
        self.lockfix = fix

    def unlock(self, fix) -> None:
        if fix is self.lockfix:
            self.lockfix = None

    # -- chunk IDs ---------------------------------------------------------------------------
    def compute_ichunk(self) -> None:
        step = self.system.ntimestep
        if self.invoked_ichunk == step:
            return
        atoms = self.system.atoms
        restore = (self.idsflag == "once" and self.invoked_ichunk >= 0) or \
            (self.idsflag == "nfreq" and self.lockfix is not None and step > self.lockstart)
        if restore and self.stored:
            self.invoked_ichunk = step
            self.ichunk = atoms.add_extra(self._store_name, np.int64).copy()
            return
        if step > self.invoked_setup or self.invoked_ichunk < 0:
            self._assign_chunk_ids()
        self.invoked_ichunk = step
        ichunk, exclude = self.ichunk, self.exclude
        if self.compress:
            keys = self.chunkID if self.chunkID is not None else np.zeros(0, np.int64)
            pos = np.searchsorted(keys, ichunk)
            pos_c = np.minimum(pos, max(len(keys) - 1, 0))
            known = (keys[pos_c] == ichunk) if len(keys) else np.zeros(len(ichunk), bool)
            mapped = pos_c + 1
            live = ~exclude
            if self.binflag or self.discard != "no":
                exclude |= live & ~known
                ichunk[live & known] = mapped[live & known]
            else:
                ichunk[live & ~known] = self.nchunk
                ichunk[live & known] = mapped[live & known]
        else:
            live = ~exclude
            outside = live & ((ichunk < 1) | (ichunk > self.nchunk))
            if self.discard == "no":
                ichunk[outside] = self.nchunk
            else:
                exclude |= outside
        ichunk[exclude] = 0
        if self.idsflag == "once" or (self.idsflag == "nfreq" and self.lockfix is not None):
            # LAMMPS's fix STORE: the IDs travel with the atoms; atoms added later get 0
            atoms.add_extra(self._store_name, np.int64)[:] = ichunk
            self.stored = True

    def setup_chunks(self) -> int:
        step = self.system.ntimestep
        if self.invoked_setup == step:
            return self.nchunk
        if self.lockfix is not None or (self.nchunkflag == "once" and self.invoked_setup >= 0):
            if self.binflag and self.scaleflag == "reduced" and self._box_changes():
                self._bin_volumes()
            return self.nchunk
        self.invoked_setup = step
        box = self.system.box
        if self.binflag:
            if self.which in ("bin/1d", "bin/2d", "bin/3d"):
                self.nchunk = self._setup_xyz_bins()
            elif self.which == "bin/sphere":
                self.nchunk = self._setup_sphere_bins()
            else:
                self.nchunk = self._setup_cylinder_bins()
            self._bin_volumes()
        else:
            prd = box.prd
            volume = prd[0] * prd[1]
            if self.system.dimension == 3:
                volume *= prd[2]
            self.chunk_volume_scalar = float(volume)
        self._assign_chunk_ids()
        if self.which == "type":
            self.nchunk = self.system.atoms.ntypes
        elif not self.binflag:
            live = self.ichunk[~self.exclude]
            self.nchunk = int(live.max()) if len(live) else -1
            if self.nchunk <= 0:
                self.nchunk = 1
        if self.limit and not self.binflag:
            if not self.compress:
                self.nchunk = min(self.nchunk, self.limit) if self.limitstyle == "max" \
                    else self.limit
            elif self.limitfirst:
                self.nchunk = min(self.nchunk, self.limit)
        if self.compress:
            # the populated original IDs, ascending (LAMMPS's std::map of them)
            self.chunkID = np.unique(self.ichunk[~self.exclude])
            self.nchunk = len(self.chunkID)
        if self.limit and not self.binflag and self.compress:
            self.nchunk = min(self.nchunk, self.limit) if self.limitstyle == "max" \
                else self.limit
        return self.nchunk

    def _assign_chunk_ids(self) -> None:
        system = self.system
        atoms = system.atoms
        n = atoms.n
        exclude = (atoms.mask[:n] & self.groupbit) == 0
        if self.region_id is not None:
            exclude |= ~np.asarray(system.regions[self.region_id].inside(atoms.x[:n]),
                                   dtype=bool)
        self.exclude = exclude
        self.ichunk = np.zeros(n, dtype=np.int64)
        if self.binflag:
            if self.which == "bin/sphere":
                self._atom2binsphere()
            elif self.which == "bin/cylinder":
                self._atom2bincylinder()
            else:
                self._atom2binxyz()
            return
        if self.which == "type":
            values = atoms.type[:n].astype(np.int64)
        elif self.which == "molecule":
            values = atoms.molecule.copy()
        elif self.which == "c":
            data = np.asarray(system.computes[self.cfvid].compute_peratom(), dtype=np.float64)
            values = _trunc_int(data if not self.argindex else data[:, self.argindex - 1])
        elif self.which == "f":
            fix = system.find_fix(self.cfvid)
            if system.ntimestep % getattr(fix, "peratom_freq", 1):
                raise LammpsError("Fix used in compute chunk/atom not computed at "
                                  "compatible time")
            data = np.asarray(fix.compute_peratom(), dtype=np.float64)
            values = _trunc_int(data if not self.argindex else data[:, self.argindex - 1])
        else:
            values = _trunc_int(self.lmp.variables.compute_atom(self.cfvid, self.groupbit))
        live = ~exclude
        self.ichunk[live] = values[live]

    # -- bins --------------------------------------------------------------------------------
    def _box_bounds(self):
        box = self.system.box
        if self.scaleflag == "reduced":
            return np.zeros(3), np.ones(3)
        return box.lo.copy(), box.hi.copy()

    def _setup_xyz_bins(self) -> int:
        binlo, binhi = self._box_bounds()
        for d in range(3):
            if self.minflag[d] == COORD:
                binlo[d] = self.minvalue[d]
            if self.maxflag[d] == COORD:
                binhi[d] = self.maxvalue[d]
        nbins = 1
        self.offset = [0.0] * 3
        self.nlayers = [0] * 3
        for m in range(self.ndim):
            d = self.dim[m]
            lo_d, hi_d = float(binlo[d]), float(binhi[d])
            if self.originflag[m] == LOWER:
                self.origin[m] = lo_d
            elif self.originflag[m] == UPPER:
                self.origin[m] = hi_d
            elif self.originflag[m] == CENTER:
                self.origin[m] = 0.5 * (lo_d + hi_d)
            origin, delta, inv = self.origin[m], self.delta[m], self.invdelta[m]
            if origin < lo_d:
                k = int((lo_d - origin) * inv)
                lo = origin + k * delta
            else:
                k = int((origin - lo_d) * inv)
                lo = origin - k * delta
                if lo > lo_d:
                    lo -= delta
            if origin < hi_d:
                k = int((hi_d - origin) * inv)
                hi = origin + k * delta
                if hi < hi_d:
                    hi += delta
            else:
                k = int((origin - hi_d) * inv)
                hi = origin - k * delta
            if lo > hi:
                raise LammpsError("Invalid bin bounds in compute chunk/atom")
            self.offset[m] = lo
            self.nlayers[m] = int((hi - lo) * inv + 0.5)
            nbins *= self.nlayers[m]
        centers = [self.offset[m] + (np.arange(self.nlayers[m]) + 0.5) * self.delta[m]
                   for m in range(self.ndim)]
        grids = np.meshgrid(*centers, indexing="ij")
        self.coord = np.stack([g.ravel() for g in grids], axis=1)
        return nbins

    def _setup_sphere_bins(self) -> int:
        box = self.system.box
        if self.scaleflag == "reduced":
            self.sorigin = [box.lo[d] + self.sorigin_user[d] * box.prd[d] for d in range(3)]
            self.sradmin = self.sradmin_user * (box.hi[0] - box.lo[0])
            self.sradmax = self.sradmax_user * (box.hi[0] - box.lo[0])
        else:
            self.sorigin = list(self.sorigin_user)
            self.sradmin, self.sradmax = self.sradmin_user, self.sradmax_user
        if self.pbcflag:
            half = 0.5 * box.prd
            periodic = box.periodic
            dims = 3 if self.system.dimension == 3 else 2
            if any(periodic[d] and self.sradmax > half[d] for d in range(dims)):
                raise LammpsError("Compute chunk/atom bin/sphere radius is too large for "
                                  "periodic box")
        self.sinvrad = self.nsbin / (self.sradmax - self.sradmin)
        self.coord = self._shell_centers(self.sradmin, self.sradmax, self.nsbin)[:, None]
        return self.nsbin

    @staticmethod
    def _shell_edges(rmin, rmax, n):
        i = np.arange(n)
        rlo = rmin + i * (rmax - rmin) / n
        rhi = rmin + (i + 1) * (rmax - rmin) / n
        rhi[-1] = rmax
        return rlo, rhi

    def _shell_centers(self, rmin, rmax, n):
        rlo, rhi = self._shell_edges(rmin, rmax, n)
        return 0.5 * (rlo + rhi)

    def _setup_cylinder_bins(self) -> int:
        self.ncplane = self._setup_xyz_bins()
        axiscoord = self.coord[:, 0]
        box = self.system.box
        c1, c2 = self.cdim1, self.cdim2
        self.corigin = [0.0] * 3
        if self.scaleflag == "reduced":
            for d in (c1, c2):
                self.corigin[d] = box.lo[d] + self.corigin_user[d] * box.prd[d]
            self.cradmin = self.cradmin_user * (box.hi[c1] - box.lo[c1])
            self.cradmax = self.cradmax_user * (box.hi[c1] - box.lo[c1])
        else:
            self.corigin[c1], self.corigin[c2] = self.corigin_user[c1], self.corigin_user[c2]
            self.cradmin, self.cradmax = self.cradmin_user, self.cradmax_user
        if self.pbcflag:
            half = 0.5 * box.prd
            periodic = box.periodic
            # LAMMPS compares the sphere radius here (sradmax), which a cylinder never sets
            if any(periodic[d] and getattr(self, "sradmax", 0.0) > half[d] for d in (c1, c2)):
                raise LammpsError("Compute chunk/atom bin/cylinder radius is too large for "
                                  "periodic box")
        self.cinvrad = self.ncbin / (self.cradmax - self.cradmin)
        radcoord = self._shell_centers(self.cradmin, self.cradmax, self.ncbin)
        self.coord = np.stack([np.repeat(radcoord, self.ncplane),
                               np.tile(axiscoord, self.ncbin)], axis=1)
        return self.ncbin * self.ncplane

    def _bin_volumes(self) -> None:
        box = self.system.box
        prd = box.prd
        if self.which in ("bin/1d", "bin/2d", "bin/3d"):
            volume = prd[0] * prd[1] * prd[2] if self.system.dimension == 3 else \
                prd[0] * prd[1]
            scaled = np.ones(3) if self.scaleflag == "reduced" else prd
            for m in range(self.ndim):
                volume *= self.delta[m] / scaled[self.dim[m]]
            self.chunk_volume_scalar = float(volume)
        elif self.which == "bin/sphere":
            rlo, rhi = self._shell_edges(self.sradmin, self.sradmax, self.nsbin)
            self.chunk_volume_vec = 4.0 / 3.0 * math.pi * rhi * rhi * rhi - \
                4.0 / 3.0 * math.pi * rlo * rlo * rlo
        elif self.which == "bin/cylinder":
            scaled = np.ones(3) if self.scaleflag == "reduced" else prd
            slabthick = prd[self.dim[0]] * self.delta[0] / scaled[self.dim[0]]
            rlo, rhi = self._shell_edges(self.cradmin, self.cradmax, self.ncbin)
            rlo = np.repeat(rlo, self.ncplane)
            rhi = np.repeat(rhi, self.ncplane)
            self.chunk_volume_vec = (math.pi * rhi * rhi - math.pi * rlo * rlo) * slabthick

    def _coordinate(self, d: int, rows: np.ndarray) -> np.ndarray:
        """x[rows, d] (box fractions in reduced units), wrapped once into the box in a
        periodic dimension."""
        box = self.system.box
        if self.scaleflag == "reduced":
            x = self._lamda[rows, d].copy()
            lo, hi, prd = 0.0, 1.0, 1.0
        else:
            x = self.system.atoms.x[rows, d].copy()
            lo, hi, prd = box.lo[d], box.hi[d], box.prd[d]
        if box.periodic[d]:
            x[x < lo] += prd
            x[x >= hi] -= prd
        return x

    def _to_lamda(self) -> None:
        """Reduced units: every atom to box fractions (Domain::x2lamda), as LAMMPS converts
        the atoms themselves while it bins them."""
        if self.scaleflag == "reduced":
            box = self.system.box
            self._lamda = lamda_rows(self.system.atoms.x, box)

    def _from_lamda(self) -> None:
        """Back to box coordinates (Domain::lamda2x): LAMMPS's round trip can move an atom by
        a rounding, so pylmp's atoms take the same round trip."""
        if self.scaleflag == "reduced":
            box = self.system.box
            self.system.atoms.x[:] = box_rows(self._lamda, box)

    def _layer(self, m: int, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Bin index along binning dimension m for the atoms of rows, and which of them the
        discard rule drops."""
        d = self.dim[m]
        x = self._coordinate(d, rows)
        ibin = _trunc_int((x - self.offset[m]) * self.invdelta[m])
        ibin[x < self.offset[m]] -= 1
        top = self.nlayers[m] - 1
        drop = np.zeros(len(rows), dtype=bool)
        if self.discard == "mixed":
            if self.minflag[d] == LOWER:
                ibin = np.maximum(ibin, 0)
            else:
                drop |= ibin < 0
            if self.maxflag[d] == UPPER:
                ibin = np.minimum(ibin, top)
            else:
                drop |= ibin > top
        elif self.discard == "no":
            ibin = np.clip(ibin, 0, top)
        else:
            drop |= (ibin < 0) | (ibin > top)
        return ibin, drop

    def _atom2binxyz(self) -> None:
        self._to_lamda()
        rows = np.flatnonzero(~self.exclude)
        index = np.zeros(len(rows), dtype=np.int64)
        dropped = np.zeros(len(rows), dtype=bool)
        stride = 1
        for m in reversed(range(self.ndim)):
            ibin, drop = self._layer(m, rows)
            dropped |= drop
            index += ibin * stride
            stride *= self.nlayers[m]
        self.exclude[rows[dropped]] = True
        keep = ~dropped
        self.ichunk[rows[keep]] = index[keep] + 1
        self._from_lamda()

    def _atom2binsphere(self) -> None:
        box = self.system.box
        rows = np.flatnonzero(~self.exclude)
        x = self.system.atoms.x[rows].copy()
        periodic = box.periodic
        for d in range(3):
            if periodic[d]:
                while True:
                    low = x[:, d] < box.lo[d]
                    if not low.any():
                        break
                    x[low, d] += box.prd[d]
                while True:
                    high = x[:, d] >= box.hi[d]
                    if not high.any():
                        break
                    x[high, d] -= box.prd[d]
        dx = [x[:, d] - self.sorigin[d] for d in range(3)]
        if self.pbcflag:
            half = 0.5 * box.prd
            for d in range(3):
                if periodic[d]:
                    while True:
                        far = np.fabs(dx[d]) > half[d]
                        if not far.any():
                            break
                        dx[d][far] += np.where(dx[d][far] < 0.0, box.prd[d], -box.prd[d])
        r = np.sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2])
        ibin, keep = self._radial_bins(r, self.sradmin, self.sinvrad, self.nchunk, rows)
        self.ichunk[rows[keep]] = ibin[keep] + 1

    def _radial_bins(self, r, rmin, invrad, nbins, rows):
        """The radial bin of each distance r of atoms ``rows`` (one below 0 under rmin) and
        which keep one: discard mixed or no puts those outside into the first or last bin,
        yes excludes them."""
        ibin = _trunc_int((r - rmin) * invrad)
        ibin[r < rmin] -= 1
        if self.discard in ("mixed", "no"):
            return np.clip(ibin, 0, nbins - 1), np.ones(len(rows), dtype=bool)
        keep = (ibin >= 0) & (ibin < nbins)
        self.exclude[rows[~keep]] = True
        return ibin, keep

    def _atom2bincylinder(self) -> None:
        self._atom2binxyz()
        box = self.system.box
        rows = np.flatnonzero(~self.exclude)
        kbin = self.ichunk[rows] - 1
        c1, c2 = self.cdim1, self.cdim2
        x = self.system.atoms.x
        remap = []
        for d in (c1, c2):
            v = x[rows, d].copy()
            if box.periodic[d]:
                v[v < box.lo[d]] += box.prd[d]
                v[v >= box.hi[d]] -= box.prd[d]
            remap.append(v - self.corigin[d])
        if self.pbcflag:
            half = 0.5 * box.prd
            for k, d in enumerate((c1, c2)):
                if box.periodic[d]:
                    far = np.fabs(remap[k]) > half[d]
                    remap[k][far] += np.where(remap[k][far] < 0.0, box.prd[d], -box.prd[d])
        r = np.sqrt(remap[0] * remap[0] + remap[1] * remap[1])
        rbin, keep = self._radial_bins(r, self.cradmin, self.cinvrad, self.ncbin, rows)
        self.ichunk[rows[keep]] = rbin[keep] * self.ncplane + kbin[keep] + 1
