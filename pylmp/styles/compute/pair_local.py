"""compute pair/local: per-pair values of the pair style (src/compute_pair_local.cpp).

Values: dist, dx, dy, dz, eng, force, fx, fy, fz, and pN = the pair style's Nth extra value
(granular styles: p1-p3 tangential force on I, p4 its magnitude, p5-p7 normal and p8-p10
tangential relative velocity). Optional keyword: cutoff type (pairs within the type-pair
cutoff, the default) or cutoff radius (touching pairs only).

Like LAMMPS, the pairs come from a neighbor list of their own built on the first invocation
after each reneighboring over that reneighboring's bins, or from the pair style's list when
that list is the same (pair styles without history); owned-ghost pairs count once with newton
off.
"""

from __future__ import annotations

import numpy as np

from ...arguments import Words, missing, options
from ...engine import neighbor_kernels as neigh_engine
from ...errors import LammpsError
from ...registry import style
from .common import LammpsCompute
from .occasional import HalfList

_VALUES = ("dist", "dx", "dy", "dz", "eng", "force", "fx", "fy", "fz")


@style("compute", "pair/local")
class ComputePairLocal(LammpsCompute):
    local_flag = True
    neighbor_request = True     # an occasional list of its own (see Neighbor.info_block)

    def settings(self, args):
        if not args:
            raise missing("compute pair/local")
        self.values: list = []     # names, or the 0-based extra index of pN
        iarg = 0
        while iarg < len(args):
            word = args[iarg]
            if word in _VALUES:
                self.values.append(word)
            elif word[0] == "p" and word[1:].isdigit():
                index = int(word[1:])
                if index <= 0:
                    raise LammpsError(f"Invalid keyword {word} in compute pair/local command")
                self.values.append(index - 1)
            else:
                break
            iarg += 1
        self.by_radius = False
        options(Words(args, "compute pair/local", pos=iarg), {"cutoff": self._read_cutoff},
                "Unknown compute pair/local keyword: {word}")
        if not self.values:
            raise LammpsError(f"Unknown compute pair/local keyword: {args[0]}")
        self.size_local_cols = 0 if len(self.values) == 1 else len(self.values)
        self.singleflag = any(v != "dist" for v in self.values)
        self.pairs = np.zeros((0, 2), np.int64)   # atom IDs (I, J) of each row
        self._half = HalfList()
        self.invoked_local = -1

    def _read_cutoff(self, words: Words) -> None:
        self.by_radius = words.choice(("type", "radius"),
                                      "Unknown compute pair/local cutoff keyword: {word}",
                                      "compute pair/local cutoff") == "radius"

    def init(self) -> None:
        pair = self.system.pair
        if self.singleflag and pair is None:
            raise LammpsError("No pair style is defined for compute pair/local")
        if self.singleflag and not hasattr(pair, "single"):
            raise LammpsError("Pair style does not support compute pair/local")
        for v in self.values:
            if isinstance(v, int) and v >= getattr(pair, "single_extra", 0):
                raise LammpsError(
                    "Pair style does not have extra field requested by compute pair/local")

    def _neighbors(self, nlist):
        """(first, jlist): the pair style's list when it has no history, else our own
        occasional list, built once per reneighboring (pylmp.styles.compute.occasional)."""
        return self._half.get(self.lmp, nlist)

    def compute_local(self) -> np.ndarray:
        """One row per pair: a vector when one value is asked for, else an (n, k) array."""
        system = self.system
        self.invoked_local = system.ntimestep
        nlist = self.lmp.neighbor.list
        if nlist is None:
            raise LammpsError("Compute pair/local used before a run set up neighbor lists")
        nlist.refresh_owned(system.atoms)
        first, jlist = self._neighbors(nlist)
        pair = system.pair
        cutsq = pair.cutsq if pair is not None else np.zeros((1, 1))
        pi, pj, rsq, dels = neigh_engine.select_pairs(
            first, jlist, nlist.xall, nlist.radius, nlist.type, nlist.mask, nlist.tag,
            nlist.nlocal, self.groupbit, nlist.newton, cutsq, self.by_radius)
        if self.singleflag:
            fforce, svector = pair.single(nlist, pi, pj, rsq)
        else:
            fforce = np.zeros(len(pi))
            svector = np.zeros((len(pi), 0))
        dist = np.sqrt(rsq)
        columns = []
        for v in self.values:
            if v == "dist":
                columns.append(dist)
            elif v in ("dx", "dy", "dz"):
                columns.append(dels[:, "xyz".index(v[1])])
            elif v == "eng":
                columns.append(np.zeros(len(pi)))
            elif v == "force":
                columns.append(dist * fforce)
            elif v in ("fx", "fy", "fz"):
                columns.append(dels[:, "xyz".index(v[1])] * fforce)
            else:
                columns.append(svector[:, v])
        self.pairs = np.stack([nlist.tag[pi], nlist.tag[pj]], axis=1)
        if self.size_local_cols == 0:
            return columns[0]
        return np.stack(columns, axis=1) if len(pi) else np.zeros((0, len(columns)))
