"""The simulated state: units, box, atoms (structure of arrays), groups.

Configuration lives in Python objects; the per-atom data are plain numpy columns that the numba
kernels in pylmp.engine read and write directly.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .errors import LammpsError
from .styles.run_style.verlet import Verlet


@dataclass(frozen=True)
class Units:
    """The unit-style constants pylmp needs (LAMMPS's update.cpp / force.cpp values)."""

    style: str
    boltz: float
    mvv2e: float
    nktv2p: float
    dt: float          # default timestep
    skin: float        # default neighbor skin
    lattice_scaled: bool  # lj: lattice constants are reduced densities
    angstrom: float = 1.0  # Force::angstrom

    @staticmethod
    def of(style: str) -> "Units":
        try:
            return _UNITS[style]
        except KeyError:
            if style in ("real", "metal", "electron", "micro", "nano"):
                raise LammpsError(
                    f"Units style {style} exists in LAMMPS but is not modelled by pylmp "
                    "(granular decks use lj, si or cgs)") from None
            raise LammpsError(f"Illegal units command: unknown units style {style}") from None


_UNITS = {
    "lj": Units("lj", 1.0, 1.0, 1.0, 0.005, 0.3, True),
    "si": Units("si", 1.3806504e-23, 1.0, 1.0, 1.0e-8, 0.001, False, 1.0e-10),
    "cgs": Units("cgs", 1.3806504e-16, 1.0, 1.0, 1.0e-8, 0.1, False, 1.0e-8),
}


class Box:
    """The simulation box with per-dimension, per-side boundary kinds ('p' periodic, 'f'
    fixed, 's' shrink-wrapped, 'm' shrink-wrapped with a minimum): orthogonal, or triclinic
    with tilt factors xy, xz, yz (src/domain.cpp: the edge vectors are (xprd, 0, 0),
    (xy, yprd, 0), (xz, yz, zprd))."""

    def __init__(self):
        self.defined = False
        self.triclinic = False
        self.tilt = np.zeros(3)   # xy, xz, yz
        # triclinic: the owned atoms are in lamda coordinates (inside the reneighboring
        # part of a step), and the lamda coordinates borders will use (pylmp.domain)
        self.in_lamda = False
        self.lamda_owned = None
        self.boundary = [["p", "p"], ["p", "p"], ["p", "p"]]
        self.lo = np.zeros(3)
        self.hi = np.ones(3)
        # for 'm' boundaries: the box may not shrink inside the initial bounds
        self.minlo = np.zeros(3)
        self.minhi = np.ones(3)
        # the rate the box deforms at (Domain::h_rate: x y z lengths, then yz xz xy tilts;
        # h_ratelo: the lower bounds), set by fix deform
        self.h_rate = np.zeros(6)
        self.h_ratelo = np.zeros(3)
        # fix deform remap v: atoms of this group crossing a periodic boundary, and their
        # ghosts, take the box's velocity difference (Domain::deform_vremap)
        self.deform_vremap = False
        self.deform_groupbit = 0

    @property
    def periodic(self) -> np.ndarray:
        return np.array([b[0] == "p" for b in self.boundary])

    @property
    def prd(self) -> np.ndarray:
        return self.hi - self.lo

    @property
    def xy(self) -> float:
        return float(self.tilt[0])

    @property
    def xz(self) -> float:
        return float(self.tilt[1])

    @property
    def yz(self) -> float:
        return float(self.tilt[2])

    @property
    def h(self) -> np.ndarray:
        """Domain::h: xprd, yprd, zprd, yz, xz, xy (tilts 0 for an orthogonal box)."""
        p = self.hi - self.lo
        if not self.triclinic:
            return np.array([p[0], p[1], p[2], 0.0, 0.0, 0.0])
        return np.array([p[0], p[1], p[2], self.tilt[2], self.tilt[1], self.tilt[0]])

    @property
    def h_inv(self) -> np.ndarray:
        """Domain::h_inv, as Domain::set_global_box computes it."""
        h = self.h
        inv = np.array([1.0 / h[0], 1.0 / h[1], 1.0 / h[2], 0.0, 0.0, 0.0])
        if self.triclinic:
            inv[3] = -h[3] / (h[1] * h[2])
            inv[4] = (h[3] * h[5] - h[1] * h[4]) / (h[0] * h[1] * h[2])
            inv[5] = -h[5] / (h[0] * h[1])
        return inv

    @property
    def bound_lo(self) -> np.ndarray:
        """Domain::boxlo_bound: the lower corner of the tilted box's bounding box."""
        return self._bounding_corner(self.lo, min)

    @property
    def bound_hi(self) -> np.ndarray:
        """Domain::boxhi_bound."""
        return self._bounding_corner(self.hi, max)

    def _bounding_corner(self, corner: np.ndarray, extreme) -> np.ndarray:
        """The corner of the bounding box on the side of ``corner`` (lo with min, hi with
        max): x and y moved out by the tilts that lean that way."""
        if not self.triclinic:
            return corner.copy()
        xy, xz, yz = (float(t) for t in self.tilt)
        x = extreme(corner[0], corner[0] + xy)
        x = extreme(x, x + xz)
        return np.array([x, extreme(corner[1], corner[1] + yz), corner[2]])

    def set_bounds(self, lo, hi) -> None:
        self.lo = np.asarray(lo, dtype=np.float64).copy()
        self.hi = np.asarray(hi, dtype=np.float64).copy()
        self.minlo = self.lo.copy()
        self.minhi = self.hi.copy()
        self.defined = True

    def volume(self, dimension: int) -> float:
        p = self.prd
        return float(p[0] * p[1]) if dimension == 2 else float(p[0] * p[1] * p[2])


# Per-atom columns: name -> (dtype, width). width 0 means a 1-d column.
ATOM_COLUMNS = {
    "id": (np.int64, 0),
    "type": (np.int32, 0),
    "mask": (np.int32, 0),
    "x": (np.float64, 3),
    "v": (np.float64, 3),
    "f": (np.float64, 3),
    "radius": (np.float64, 0),
    "rmass": (np.float64, 0),
    "omega": (np.float64, 3),
    "torque": (np.float64, 3),
    "image": (np.int32, 3),
}


# Optional per-atom properties of LAMMPS's Atom that atom_style sphere lacks and fix
# property/atom (or a hybrid atom style) adds: name -> dtype. They live in ``Atoms.extra``
# under these names, so they follow the atoms through sorting, insertion and deletion.
OPTIONAL_COLUMNS = {
    "molecule": np.int64,      # tagint molecule ID, 0 = none
    "q": np.float64,
    "temperature": np.float64,
    "heatflow": np.float64,
}
CUSTOM_PREFIX = "custom:"      # Atoms.extra key of custom vector/array NAME


class Atoms:
    """atom_style sphere as structure-of-arrays numpy columns with room to grow.

    ``atoms.x`` etc. are views of the first ``n`` rows; they are invalidated by ``grow``,
    ``add`` and ``keep``, so kernels take them fresh each step.

    Optional columns (OPTIONAL_COLUMNS: ``molecule``, ``q``, ...) exist once an owner
    calls ``add_optional``; ``atoms.molecule`` is then the int64 view of the first ``n``
    rows, else None. Custom properties (LAMMPS's i_/d_/i2_/d2_ names) are registered in
    ``atoms.custom`` (name -> (is_double, cols), cols 0 for a vector) and read through
    ``custom_column(name)``."""

    def __init__(self, capacity: int = 1024):
        self.n = 0
        self.ntypes = 0
        self._cap = 0
        self._data: dict[str, np.ndarray] = {}
        # rows at and past this one are as the buffers were allocated (zero): never owned
        # atoms or ghosts since
        self._clean_from = 0
        self.extra: dict[str, np.ndarray] = {}  # fix-owned per-atom columns (grown in step)
        self.extra_count = 0   # columns named so far (extra_name)
        self.custom: dict[str, tuple[bool, int]] = {}
        self.reserve(capacity)
        self.next_id_hint = 1
        # Atom::sort settings (atom_modify sort Nfreq binsize) and the next step to sort on
        self.sortfreq = 1000
        self.sort_binsize = 0.0
        self.nextsort = 0
        # atom_modify first: the group kept at the front (Atom::firstgroupname), or None
        self.first_group: str | None = None

    def reserve(self, capacity: int, exact: bool = False) -> None:
        """Room for ``capacity`` rows: doubling (atoms arrive in batches), or with ``exact``
        the rows asked for and a little more (ghost rows: doubling a million-atom store
        for a few per cent of ghosts would double its memory)."""
        if capacity <= self._cap:
            return
        cap = capacity + capacity // 64 if exact else max(capacity, 2 * self._cap)
        for name, (dtype, width) in ATOM_COLUMNS.items():
            shape = (cap, width) if width else (cap,)
            new = np.zeros(shape, dtype=dtype)
            if name in self._data:
                new[: self.n] = self._data[name][: self.n]
            self._data[name] = new
        for name, arr in list(self.extra.items()):
            new = np.zeros((cap,) + arr.shape[1:], dtype=arr.dtype)
            new[: self.n] = arr[: self.n]
            self.extra[name] = new
        self._cap = cap
        self._clean_from = self.n

    def add(self, count: int) -> slice:
        """Append ``count`` zeroed atoms; return the slice of their rows."""
        self.reserve(self.n + count)
        start = self.n
        self.n += count
        used = min(self.n, self._clean_from)
        if used > start:
            for arr in list(self._data.values()) + list(self.extra.values()):
                arr[start: used] = 0
        self._clean_from = max(self._clean_from, self.n)
        return slice(start, self.n)

    def keep(self, keep: np.ndarray) -> None:
        """Delete the atoms where ``keep`` is False, preserving the order of the rest."""
        idx = np.flatnonzero(keep)
        for arr in list(self._data.values()) + list(self.extra.values()):
            arr[: len(idx)] = arr[idx]
        self.n = len(idx)

    def select(self, rows: np.ndarray) -> None:
        """Make the atoms the given rows of the current ones, in that order; rows may repeat
        (replicate copies every atom)."""
        self.reserve(len(rows))
        for arr in list(self._data.values()) + list(self.extra.values()):
            arr[: len(rows)] = arr[rows]
        self.n = len(rows)
        self._clean_from = max(self._clean_from, self.n)

    def permute(self, order: np.ndarray) -> None:
        for arr in list(self._data.values()) + list(self.extra.values()):
            arr[: self.n] = arr[order]

    def extra_name(self, owner: str) -> str:
        """A column name no other column has: a fix redefined under the same ID is built
        before the old one is deleted, so each instance names its columns afresh."""
        self.extra_count += 1
        return f"{owner}#{self.extra_count}"

    def add_extra(self, name: str, dtype, width: int = 0) -> np.ndarray:
        if name not in self.extra:
            shape = (self._cap, width) if width else (self._cap,)
            self.extra[name] = np.zeros(shape, dtype=dtype)
        return self.extra[name][: self.n]

    def column(self, name: str) -> np.ndarray:
        return self._data[name][: self.n]

    def with_ghosts(self, name: str, nall: int) -> np.ndarray:
        """Column ``name``'s owned rows then ``nall - n`` ghost rows, in one array as
        LAMMPS's per-atom arrays hold them (rows past ``n`` are the neighbor list's ghosts;
        ``ghost_room`` first). Views of ``storage(name)``: invalid once it grows."""
        self._clean_from = max(self._clean_from, nall)
        return self._data[name][:nall]

    def ghost_room(self, nall: int) -> None:
        """Make every column hold ``nall`` rows (owned and ghost)."""
        self.reserve(nall, exact=True)

    def storage(self, name: str) -> np.ndarray:
        """Column ``name``'s whole buffer (its identity changes when the columns grow)."""
        return self._data[name]

    def has(self, name: str) -> bool:
        """Whether optional column ``name`` (OPTIONAL_COLUMNS) exists."""
        return name in self.extra

    def add_optional(self, name: str) -> np.ndarray:
        return self.add_extra(name, OPTIONAL_COLUMNS[name])

    def remove_optional(self, name: str) -> None:
        self.extra.pop(name, None)

    @property
    def molecule(self) -> np.ndarray | None:
        """The molecule IDs (int64) of the owned atoms, None without a molecule attribute."""
        column = self.extra.get("molecule")
        return None if column is None else column[: self.n]

    def optional(self, name: str) -> np.ndarray | None:
        column = self.extra.get(name)
        return None if column is None else column[: self.n]

    def add_custom(self, name: str, is_double: bool, cols: int = 0) -> np.ndarray:
        """A custom per-atom vector (cols 0) or array: int32 (i_) or float64 (d_)."""
        self.custom[name] = (is_double, cols)
        return self.add_extra(CUSTOM_PREFIX + name, np.float64 if is_double else np.int32,
                              cols)

    def remove_custom(self, name: str) -> None:
        self.custom.pop(name, None)
        self.extra.pop(CUSTOM_PREFIX + name, None)

    def custom_column(self, name: str) -> np.ndarray:
        return self.extra[CUSTOM_PREFIX + name][: self.n]

    def max_id(self) -> int:
        return int(self._data["id"][: self.n].max()) if self.n else 0

    def index_of_ids(self) -> dict:
        return {int(t): i for i, t in enumerate(self._data["id"][: self.n])}


for _name in ATOM_COLUMNS:
    setattr(Atoms, _name, property(lambda self, _n=_name: self._data[_n][: self.n]))


def mask_bit(bit: int) -> np.int32:
    """A group bit as the int32 the mask holds (bit 31 is the sign bit)."""
    return np.int32(bit - (1 << 32) if bit >= 1 << 31 else bit)


class Groups:
    """Up to 32 named groups as bits of the per-atom mask; 'all' is bit 0."""

    MAX = 32

    def __init__(self):
        self.names: list[str | None] = ["all"] + [None] * (self.MAX - 1)
        self.dynamic: dict[str, object] = {}

    def find(self, name: str) -> int:
        try:
            return self.names.index(name)
        except ValueError:
            return -1

    def bit(self, name: str) -> int:
        """The mask bit of an existing group, else LAMMPS's error."""
        i = self.find(name)
        if i < 0:
            raise LammpsError(f"Could not find group ID {name}")
        return 1 << i

    def create(self, name: str) -> int:
        """The bit of ``name``, creating the group if needed."""
        i = self.find(name)
        if i >= 0:
            return 1 << i
        try:
            i = self.names.index(None)
        except ValueError:
            raise LammpsError("Too many groups") from None
        self.names[i] = name
        return 1 << i

    def delete(self, name: str, atoms: Atoms) -> None:
        i = self.find(name)
        if i < 0:
            raise LammpsError(f"Could not find group delete group ID {name}")
        if i == 0:
            raise LammpsError("Cannot delete group all")
        atoms.mask[:] &= np.array(0xFFFFFFFF ^ (1 << i), dtype=np.uint32).view(np.int32)
        self.names[i] = None


@dataclass
class NeighborSettings:
    skin: float | None = None  # None: the unit style's default
    style: str = "bin"
    every: int = 1
    delay: int = 0
    check: bool = True
    once: bool = False
    exclude_types: list = field(default_factory=list)   # (itype, jtype) pairs
    exclude_groups: list = field(default_factory=list)  # (bit_a, bit_b) pairs
    # molecule/intra (True) or molecule/inter (False) exclusions: (group index, intra)
    exclude_molecules: list = field(default_factory=list)
    one: int = 2000
    page: int = 100000
    binsize: float = 0.0   # neigh_modify binsize; 0: half the neighbor cutoff
    # neighbor multi: neigh_modify collection/type (the types of each collection) or
    # collection/interval (each collection's largest diameter); neither: one per type
    collection_types: list | None = None
    collection_cuts: list | None = None


class System:
    """Everything a deck sets up; the interpreter owns one and ``clear`` replaces it."""

    def __init__(self):
        self.units = Units.of("lj")
        self.dimension = 3
        self.atom_style: str | None = None
        # atom_style hybrid: its sub-styles in order (pylmp.commands.atom_style), else None
        self.atom_hybrid: list[str] | None = None
        self.radvary = False    # atom_style sphere 1: radii may change during a run
        self.newton_pair = True
        self.newton_bond = True
        self.comm_vel = False
        self.comm_cutoff: float | None = None
        self.comm_mode = "single"          # comm_modify mode single|multi
        self.comm_cutoff_multi: dict = {}  # comm_modify cutoff/multi: collection -> cutoff
        self.comm_reduce_multi = False     # comm_modify reduce/multi
        self.box = Box()
        self.atoms = Atoms()
        self.groups = Groups()
        self.mass_by_type: np.ndarray | None = None
        self.regions: dict[str, object] = {}
        self.molecules: dict[str, list] = {}   # molecule template sets (pylmp.molecule)
        self.lattice = None
        self.pair = None
        self.fixes: list = []          # in input order: hooks run in this order
        self.computes: dict[str, object] = {}
        self.dumps: list = []
        self.neighbor = NeighborSettings()
        self.dt: float = self.units.dt
        self.dt_set = False
        self.ntimestep = 0
        self.first_run = True
        self.run_style = Verlet()   # run_style replaces it
        self.atime = 0.0        # elapsed simulation time at atimestep
        self.atimestep = 0
        self.run_state = None   # set while a run is in progress (begin/end/first/last)
        self.natoms_lost = 0    # atoms removed through a boundary since thermo last checked
        # per-atom virial (pylmp.virial_steps): the computes that need it, the last step
        # it was tallied on (update->vflag_atom)
        self.vlist_atom: list = []
        self.vflag_atom = -1

    def atom_style_label(self) -> str:
        """The atom style as LAMMPS names it in messages (Atom::get_style)."""
        if self.atom_hybrid:
            return "hybrid " + " ".join(self.atom_hybrid)
        return self.atom_style or "atomic"

    @property
    def skin(self) -> float:
        s = self.neighbor.skin
        return self.units.skin if s is None else s

    def set_units(self, style: str) -> None:
        if self.box.defined:
            raise LammpsError("Units command after simulation box is defined")
        self.units = Units.of(style)
        if not self.dt_set:
            self.dt = self.units.dt

    def require_box(self, command: str) -> None:
        if not self.box.defined:
            raise LammpsError(f"{command} command before simulation box is defined")

    def find_fix(self, fix_id: str):
        for fix in self.fixes:
            if fix.id == fix_id:
                return fix
        return None

    @property
    def time(self) -> float:
        return self.atime + (self.ntimestep - self.atimestep) * self.dt
