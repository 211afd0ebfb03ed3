"""compute ID group property/local attr ... [cutoff type|radius]: per neighbor pair (natom1
natom2 ntype1 ntype2: every pair of the neighbor list) or per interacting pair (patom1 patom2
ptype1 ptype2: pairs within the type-pair cutoff, or touching with ``cutoff radius``), the
atom IDs and types of both atoms, both atoms in the group (src/compute_property_local.cpp).

The bond, angle, dihedral and improper attributes (batom1 ... itype) need an atom style with
bonds; atom_style sphere has none, and LAMMPS stops with the same error pylmp gives. Rows come
in LAMMPS's order: the occasional half list (pylmp.styles.compute.occasional), owned-ghost
pairs once with newton off, as compute pair/local."""

from __future__ import annotations

import numpy as np

from ...arguments import Words, missing, options
from ...engine import neighbor_kernels as neigh_engine
from ...errors import LammpsError
from ...registry import style
from .common import LammpsCompute
from .occasional import HalfList

# attribute -> (kind, which atom (0/1), "atom" or "type")
_PAIR_ATTRIBUTES = {
    "natom1": ("neigh", 0, "atom"), "natom2": ("neigh", 1, "atom"),
    "ntype1": ("neigh", 0, "type"), "ntype2": ("neigh", 1, "type"),
    "patom1": ("pair", 0, "atom"), "patom2": ("pair", 1, "atom"),
    "ptype1": ("pair", 0, "type"), "ptype2": ("pair", 1, "type"),
}
_TOPOLOGY_ATTRIBUTES = {
    "batom1": "bond", "batom2": "bond", "btype": "bond",
    "aatom1": "angle", "aatom2": "angle", "aatom3": "angle", "atype": "angle",
    "datom1": "dihedral", "datom2": "dihedral", "datom3": "dihedral", "datom4": "dihedral",
    "dtype": "dihedral",
    "iatom1": "improper", "iatom2": "improper", "iatom3": "improper", "iatom4": "improper",
    "itype": "improper",
}


@style("compute", "property/local")
class ComputePropertyLocal(LammpsCompute):
    local_flag = True
    neighbor_request = True

    def settings(self, args):
        if not args:
            raise missing("compute property/local")
        self.kind: str | None = None
        self.values: list[tuple[int, str]] = []
        iarg = 0
        while iarg < len(args) and args[iarg] != "cutoff":
            word = args[iarg]
            if word in _PAIR_ATTRIBUTES:
                kind, which, what = _PAIR_ATTRIBUTES[word]
            elif word in _TOPOLOGY_ATTRIBUTES:
                kind, which, what = _TOPOLOGY_ATTRIBUTES[word], 0, ""
            else:
                raise LammpsError(f"Unknown compute property/local keyword: {word}")
            if self.kind is not None and kind != self.kind:
                raise LammpsError("Compute property/local cannot use these inputs together")
            self.kind = kind
            self.values.append((which, what))
            iarg += 1
        self.by_radius = False
        options(Words(args, "compute property/local", pos=iarg), {"cutoff": self._read_cutoff},
                "Unknown compute property/local keyword: {word}")
        if self.kind is None:
            raise missing("compute property/local")
        if self.kind not in ("neigh", "pair"):
            # atom_style sphere allows no bonds, angles, dihedrals or impropers
            raise LammpsError("Compute property/local for property that isn't allocated")
        self.size_local_cols = 0 if len(self.values) == 1 else len(self.values)
        self.pairs = np.zeros((0, 2), np.int64)
        self.invoked_local = -1
        self._half = HalfList()

    def _read_cutoff(self, words: Words) -> None:
        self.by_radius = words.choice(("type", "radius"),
                                      "Unknown compute property/local cutoff keyword: {word}",
                                      "compute property/local cutoff") == "radius"

    def init(self) -> None:
        super().init()
        if self.system.pair is None:
            raise LammpsError("No pair style is defined for compute property/local")

    def compute_local(self) -> np.ndarray:
        system = self.system
        self.invoked_local = system.ntimestep
        nlist, first, jlist = self._half.current(self.lmp, "property/local")
        pair = system.pair
        if self.kind == "pair":
            cutsq, by_radius = pair.cutsq, self.by_radius
        else:
            cutsq, by_radius = np.full(pair.cutsq.shape, np.inf), False
        pi, pj, _, _ = neigh_engine.select_pairs(
            first, jlist, nlist.xall, nlist.radius, nlist.type, nlist.mask, nlist.tag,
            nlist.nlocal, self.groupbit, nlist.newton, cutsq, by_radius)
        rows = (pi, pj)
        columns = []
        for which, what in self.values:
            source = nlist.tag if what == "atom" else nlist.type
            columns.append(source[rows[which]].astype(np.float64))
        self.pairs = np.stack([nlist.tag[pi], nlist.tag[pj]], axis=1)
        if self.size_local_cols == 0:
            return columns[0]
        return np.stack(columns, axis=1) if len(pi) else np.zeros((0, len(columns)))
