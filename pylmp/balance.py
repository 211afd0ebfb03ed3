"""Load balancing across MPI ranks as LAMMPS does it on one rank (src/balance.cpp,
src/imbalance_*.cpp): what the balance command and fix balance share.

pylmp is one rank, where LAMMPS's balance validates its arguments, re-initializes the system
(lmp->init()), wraps and exchanges atoms, and measures the imbalance factor: always 1 on one
rank. Below the threshold it stops there; otherwise it "rebalances" the single subdomain (the
cuts stay 0 1), writes it to the ``out`` file and prints its statistics. pylmp does the same,
with the same lines. Weights (``weight time|neigh|group|var|store``) change the reported load
per rank only. The ``Balance``
class here also serves fix balance, which shares these keywords (Balance::options).
"""

from __future__ import annotations

import numpy as np

from .arguments import Words, options
from .errors import LammpsError
from .formatting import fmt
from .numeric import inumeric, numeric


class Weight:
    """One ``weight`` rule (LAMMPS's Imbalance classes): multiplies per-atom weights."""

    def __init__(self, balance):
        self.balance = balance

    def init(self) -> None: ...

    def apply(self, weights: np.ndarray) -> None: ...

    def info(self) -> str:
        return ""


class TimeWeight(Weight):
    """weight time factor: the compute time since the last balance, spread over the atoms
    (ImbalanceTime). On one rank every atom gets the same weight."""

    def __init__(self, balance, words):
        super().__init__(balance)
        self.factor = numeric(_next(words))
        if self.factor <= 0.0:
            raise LammpsError("Illegal balance weight command")
        self.last = 0.0

    def init(self) -> None:
        self.last = 0.0

    def apply(self, weights: np.ndarray) -> None:
        sections = self.balance.lmp.schedule.timer.sections
        cost = -self.last + sections.get("Pair", 0.0) + sections.get("Neigh", 0.0)
        if cost <= 0.0 or len(weights) == 0:
            return
        weights *= cost / len(weights)
        self.last += cost

    def info(self) -> str:
        return f"  time weight factor: {fmt(self.factor)}\n"


class NeighWeight(Weight):
    """weight neigh factor (ImbalanceNeigh): each atom weighs the rank's neighbor count per
    atom; skipped with LAMMPS's warning while no pair neighbor list has been built. A factor
    other than 1 spreads the ranks' weights between the lightest and heaviest, which on one
    rank coincide, so the weights stay as they are."""

    def __init__(self, balance, words):
        super().__init__(balance)
        self.factor = numeric(_next(words))
        if self.factor <= 0.0:
            raise LammpsError("Illegal balance weight command")
        self.warned = False

    def apply(self, weights: np.ndarray) -> None:
        lmp = self.balance.lmp
        neighbor = lmp.neighbor
        if (lmp.system.pair is None or getattr(neighbor, "list", None) is None
                or getattr(neighbor, "ago", -1) < 0):
            if not self.warned:
                lmp.out.warning("Balance weight neigh skipped b/c no suitable list found")
            self.warned = True
            return
        if self.factor != 1.0 or len(weights) == 0:
            return
        weights *= 1.0 * neighbor.total_neighbors() / len(weights)

    def info(self) -> str:
        return f"  neighbor weight factor: {fmt(self.factor)}\n"


class GroupWeight(Weight):
    """weight group N group1 weight1 ... (ImbalanceGroup)."""

    def __init__(self, balance, words):
        super().__init__(balance)
        count = inumeric(_next(words))
        if count < 1:
            raise LammpsError("Illegal balance weight command")
        groups = balance.lmp.system.groups
        self.rules = []
        for _ in range(count):
            name = _next(words)
            if groups.find(name) < 0:
                raise LammpsError(f"Unknown group in balance weight command: {name}")
            factor = numeric(_next(words))
            if factor <= 0.0:
                raise LammpsError("Illegal balance weight command")
            self.rules.append((name, factor))

    def apply(self, weights: np.ndarray) -> None:
        system = self.balance.lmp.system
        mask = system.atoms.mask
        for name, factor in self.rules:
            weights[(mask & system.groups.bit(name)) != 0] *= factor

    def info(self) -> str:
        return "  group weights:" + "".join(f" {n}={fmt(w)}" for n, w in self.rules) + "\n"


class VarWeight(Weight):
    """weight var name (ImbalanceVar): an atom-style variable, which pylmp's variable command
    does not define, so any variable pylmp knows has the wrong style."""

    def __init__(self, balance, words):
        super().__init__(balance)
        self.name = _next(words)
        if not balance.lmp.variables.exists(self.name):
            raise LammpsError("Variable name for balance weight does not exist")

    def init(self) -> None:
        if not self.balance.lmp.variables.exists(self.name):
            raise LammpsError("Variable name for balance weight does not exist")
        raise LammpsError("Variable for balance weight has invalid style")


class StoreWeight(Weight):
    """weight store name (ImbalanceStore): a per-atom custom vector (fix property/atom),
    which pylmp does not model, so it never exists."""

    def __init__(self, balance, words):
        super().__init__(balance)
        self.name = _next(words)

    def apply(self, weights: np.ndarray) -> None:
        raise LammpsError("Balance weight store vector does not exist")


WEIGHTS = {"time": TimeWeight, "neigh": NeighWeight, "group": GroupWeight, "var": VarWeight,
           "store": StoreWeight}


def _next(words: Words) -> str | None:
    """The next word of a weight rule (None past the end, which numeric() reports as LAMMPS
    does)."""
    word = words.peek()
    words.pos += 1
    return word


class Balance:
    """What balance and fix balance share: the keywords of Balance::options, the weights
    and the imbalance factor."""

    def __init__(self, lmp):
        self.lmp = lmp
        self.weights: list[Weight] = []
        self.atom_weights: np.ndarray | None = None
        self.out = None   # the ``out`` file, opened (emptied) when the keyword is read

    def options(self, words: list[str], pos: int, sortflag_allowed: bool) -> None:
        """Balance::options: the weight, sort and out keywords from ``words[pos]`` on."""
        options(Words(words, "balance", pos),
                {"weight": self._read_weight, "sort": self._read_sort, "out": self._read_out},
                "Unknown (fix) balance keyword {word}")

    def _read_weight(self, words: Words) -> None:
        method = words.word("balance weight")
        if method not in WEIGHTS:
            raise LammpsError(f"Unknown (fix) balance weight method: {method}")
        self.weights.append(WEIGHTS[method](self, words))

    def _read_sort(self, words: Words) -> None:
        words.logical("(fix) balance sort")

    def _read_out(self, words: Words) -> None:
        path = words.word("(fix) balance out")
        if self.out is not None:
            self.out.close()
        try:
            self.out = open(path, "w")
        except OSError as err:
            raise LammpsError(f"Cannot open (fix) balance output file {path}: "
                              f"{err.strerror}") from None

    def init_imbalance(self) -> None:
        for weight in self.weights:
            weight.init()

    def set_weights(self) -> None:
        """Balance::set_weights: every rule multiplies the per-atom weights, once."""
        if not self.weights:
            return
        weights = np.ones(self.lmp.system.atoms.n)
        for weight in self.weights:
            weight.apply(weights)
        self.atom_weights = weights

    def imbalance_factor(self) -> tuple[float, float]:
        """(imbalance, maximal load per rank): the load is the summed atom weights (the atom
        count without weights); one rank carries the whole load."""
        if self.weights and self.atom_weights is not None:
            weights = self.atom_weights
            load = float(np.add.accumulate(weights)[-1]) if len(weights) else 0.0
        else:
            load = float(self.lmp.system.atoms.n)
        return (load / load if load > 0.0 else 1.0), load

    def info(self) -> str:
        return "".join(weight.info() for weight in self.weights)

    def dumpout(self, step: int) -> None:
        """Balance::dumpout: the subdomains as a mesh of nodes and cubes (squares in 2d); on
        one rank the one subdomain is the box."""
        if self.out is None:
            return
        system = self.lmp.system
        lo, hi = system.box.lo, system.box.hi
        two_d = system.dimension == 2
        corners = [(lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1])]
        layers = [0.0] if two_d else [lo[2], hi[2]]
        nodes = [(x, y, z) for z in layers for x, y in corners]
        shape = "SQUARES" if two_d else "CUBES"
        lines = ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF NODES", str(len(nodes)),
                 "ITEM: BOX BOUNDS"]
        lines += [f"{fmt(lo[d])} {fmt(hi[d])}" for d in range(3)]
        lines.append("ITEM: NODES")
        lines += [f"{i + 1} 1 {fmt(x)} {fmt(y)} {fmt(z)}" for i, (x, y, z) in enumerate(nodes)]
        lines += ["ITEM: TIMESTEP", str(step), f"ITEM: NUMBER OF {shape}", "1",
                  f"ITEM: {shape}", "1 1 " + " ".join(str(i + 1) for i in range(len(nodes)))]
        self.out.write("\n".join(lines) + "\n")
        self.out.flush()

    def close(self) -> None:
        if self.out is not None:
            self.out.close()
            self.out = None


def shift_iterations(dims: str, stopthresh: float) -> int:
    """Balance::shift on one rank: nothing moves, so each dimension takes one iteration, and
    the loop stops after the first whose imbalance (1) is within the stopping threshold."""
    return 1 if 1.0 <= stopthresh else len(dims)


def check_shift_string(dims: str, dimension: int, message: str) -> None:
    for i, c in enumerate(dims):
        if c not in "xyz" or (c == "z" and dimension == 2) or c in dims[i + 1:]:
            raise LammpsError(message)
