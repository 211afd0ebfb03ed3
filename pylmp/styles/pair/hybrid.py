"""pair_style hybrid and hybrid/overlay over the granular sub-styles (src/pair_hybrid.cpp,
src/pair_hybrid_overlay.cpp).

Each type pair is assigned to one sub-style (hybrid) or to several (hybrid/overlay) by
``pair_coeff I J substyle [index] args``. Each sub-style gets its own neighbor list: the master
list itself when the sub-style covers every type pair, else a skip list (NPairSkip) that keeps
the master list's order and drops the pairs of types the sub-style does not cover. A sub-style
with shear history keeps its own history on its own list. Forces are summed sub-style by
sub-style into the same per-atom arrays, ghost forces reach their owners once after all of them
(Verlet's reverse_comm), and the virial is the sum of the sub-styles' (or f.r over the summed
forces when every sub-style allows it and newton is on), as PairHybrid::compute does.
"""

from __future__ import annotations

import numpy as np

from ...arguments import missing
from ...engine import contact
from ...errors import LammpsError
from ...formatting import fmt
from ...registry import lookup_style, style
from ..base import Pair


def _is_pair_style(word: str) -> bool:
    """force->pair_map: a word naming a pair style starts the next sub-style."""
    from ...lammps_names import LAMMPS_STYLES
    from ...registry import strip_suffix, style_names

    names = LAMMPS_STYLES.get("pair", frozenset()) | style_names("pair")
    return word in names or strip_suffix(word) in names


class SubList:
    """A sub-style's list over the master list's atoms and ghosts: its own pairs (a skip
    list, NPairSkipSize, keeps the master order and drops the pairs of types the sub-style
    does not cover) and its own history bits."""

    def __init__(self, master, first, jlist, touching):
        self.master = master
        self.first = first
        self.jlist = jlist
        self.touching = touching

    @classmethod
    def skip(cls, master, ijskip: np.ndarray) -> SubList:
        n = master.nlocal
        owner = np.repeat(np.arange(n), np.diff(master.first))
        keep = ~ijskip[master.type[owner], master.type[master.jlist]]
        first = np.zeros(n + 1, np.int64)
        first[1:] = np.cumsum(np.bincount(owner[keep], minlength=n))
        return cls(master, first, master.jlist[keep].copy(), master.touching[keep].copy())

    @classmethod
    def without_history_bits(cls, master) -> SubList:
        return cls(master, master.first, master.jlist, np.zeros_like(master.touching))

    def __getattr__(self, name):
        return getattr(self.master, name)

    @property
    def npairs(self) -> int:
        return len(self.jlist)


@style("pair", "hybrid")
class PairHybrid(Pair):
    """pair_style hybrid style1 args style2 args ..."""

    overlay = False
    single_extra = 0

    def __init__(self, lmp, args: list[str]):
        super().__init__(lmp, args)
        self.name_given = self.style_name
        self.styles: list = []
        self.keywords: list[str] = []
        self.multiple: list[int] = []
        self.settings(args)

    # -- pair_style ---------------------------------------------------------------------------
    def settings(self, args: list[str]) -> None:
        """PairHybrid::settings: each word naming a pair style starts a sub-style; the words
        up to the next style name are its settings. Re-issuing the command starts over."""
        if not args:
            raise missing(f"pair_style {self.style_name}")
        self.styles, self.keywords = [], []
        iarg = 0
        while iarg < len(args):
            name = args[iarg]
            if name.startswith("hybrid"):
                raise LammpsError(
                    f"Pair style {self.style_name} cannot have hybrid as a sub-style")
            if name == "none":
                raise LammpsError(
                    f"Pair style {self.style_name} cannot have none as a sub-style")
            cls = lookup_style("pair", name)
            jarg = iarg + 1
            while jarg < len(args) and not _is_pair_style(args[jarg]):
                jarg += 1
            sub = cls(self.lmp, args[iarg + 1: jarg])
            sub.name_given = name
            self.styles.append(sub)
            self.keywords.append(name)
            iarg = jarg
        # multiple[m]: 1..M when a sub-style name is listed M > 1 times, else 0
        self.multiple = []
        for m, name in enumerate(self.keywords):
            count = self.keywords.count(name)
            self.multiple.append(self.keywords[: m + 1].count(name) if count > 1 else 0)
        self.single_extra = min(getattr(s, "single_extra", 0) for s in self.styles)
        self.setflag = None
        self.map: dict[tuple[int, int], list[int]] = {}
        self.cutsq = np.zeros((1, 1))
        self.virial = np.zeros(6)
        self.vatom: np.ndarray | None = None
        self._built_on = None
        self._lists: list = []

    @property
    def history(self) -> bool:
        return any(s.history for s in self.styles)

    # -- pair_coeff ---------------------------------------------------------------------------
    def coeff(self, args: list[str]) -> None:
        """PairHybrid::coeff: pair_coeff I J substyle [index] args (or none). hybrid assigns
        the type pairs to that sub-style alone; hybrid/overlay adds it to their list."""
        if len(args) < 3:
            raise missing("pair_coeff")
        (ilo, ihi), (jlo, jhi) = self.coeff_types(args)
        name = args[2]
        rest = args[3:]
        m = None
        if name != "none":
            matches = [k for k, kw in enumerate(self.keywords) if kw == name]
            if not matches:
                raise LammpsError(
                    f"Expected hybrid sub-style instead of {name} in pair_coeff command")
            m = matches[0]
            if self.multiple[m]:
                if not rest:
                    raise missing("pair_coeff")
                word = rest[0]
                if not word[:1].isdigit():
                    raise LammpsError(
                        f"Pair style {name} was listed multiple times, but there is no index "
                        f"in the pair_coeff command (expected 1-{len(matches)} but found "
                        f"{word})")
                index = int(word)
                if index < 1 or index > len(matches):
                    raise LammpsError(
                        f"Pair style {name} was listed multiple times but its pair_coeff "
                        f"index of {index} is out of range (1-{len(matches)})")
                m = matches[index - 1]
                rest = rest[1:]
            sub = self.styles[m]
            sub.coeff([args[0], args[1], *rest])
        count = 0
        for i in range(ilo, ihi + 1):
            for j in range(max(jlo, i), jhi + 1):
                if m is None:
                    self.setflag[i, j] = True
                    self.map[i, j] = []
                    count += 1
                elif sub.setflag[i, j]:
                    self.setflag[i, j] = True
                    if self.overlay:
                        styles = self.map.setdefault((i, j), [])
                        if m not in styles:
                            styles.append(m)
                    else:
                        self.map[i, j] = [m]
                    count += 1
        if count == 0:
            raise LammpsError("Incorrect args for pair coefficients")

    # -- run init -----------------------------------------------------------------------------
    def reset_dt(self) -> None:
        for sub in self.styles:
            sub.reset_dt()

    def init(self) -> None:
        """PairHybrid::init_style + init_one: every sub-style used, each sub-style's own
        init, mixing of an unset I,J only when I,I and J,J map to the same single sub-style,
        the cutoff of I,J the largest of its sub-styles'; then the skip flags of each
        sub-style's list."""
        system = self.system
        if system.run_style.style_name != "verlet":
            raise LammpsError(f"run_style {system.run_style.style_name} with pair_style "
                              f"{self.style_name} is not modelled by pylmp")
        ntypes = system.atoms.ntypes
        setflag = self.setflag
        if setflag is None or setflag.shape[0] != ntypes + 1:
            raise LammpsError("All pair coeffs are not set. Status:\n"
                              "Pair style not yet initialized\n")
        for m, sub in enumerate(self.styles):
            if not any(m in styles for styles in self.map.values()):
                raise LammpsError(f"Pair hybrid sub-style {self.keywords[m]} is not used")
        status = "All pair coeffs are not set. Status:\n" + "".join(
            f"{i:6d} {j:6d}: is {'' if setflag[i, j] else 'not '}set\n"
            for i in range(1, ntypes + 1) for j in range(i, ntypes + 1))
        if not all(setflag[i, i] for i in range(1, ntypes + 1)):
            raise LammpsError(status)
        mapping = {}
        for i in range(1, ntypes + 1):
            for j in range(i, ntypes + 1):
                if setflag[i, j]:
                    mapping[i, j] = list(self.map.get((i, j), []))
                    continue
                ii, jj = self.map.get((i, i), []), self.map.get((j, j), [])
                if len(ii) != 1 or len(jj) != 1 or ii[0] != jj[0]:
                    raise LammpsError(status)
                mapping[i, j] = [ii[0]]
        self.mapping = mapping
        for sub in self.styles:
            sub.init_style()
            sub.check_history_order()
        self.cutsq = np.zeros((ntypes + 1, ntypes + 1))
        self.cutmax_style = np.zeros(len(self.styles))
        self.ijskip = []
        for m, sub in enumerate(self.styles):
            ijskip = np.ones((ntypes + 1, ntypes + 1), np.bool_)
            for (i, j), styles in mapping.items():
                if m in styles:
                    ijskip[i, j] = ijskip[j, i] = False
                    cut = float(np.sqrt(sub.cutsq[i, j]))
                    self.cutmax_style[m] = max(self.cutmax_style[m], cut)
            self.ijskip.append(ijskip)
        for (i, j), styles in mapping.items():
            cut = max((float(np.sqrt(self.styles[m].cutsq[i, j])) for m in styles), default=0.0)
            self.cutsq[i, j] = self.cutsq[j, i] = cut * cut
        self.skips = [bool(ijskip[1:, 1:].any()) for ijskip in self.ijskip]
        self.history_bits_lost = self._shared_lists()
        self._built_on = None
        self.lmp.out.message(f"Generated 0 of {ntypes * (ntypes - 1) // 2} mixed pair_coeff "
                             "terms from geometric mixing rule")

    def _shared_lists(self) -> list[bool]:
        """Neighbor::morph_copy_trim: of two sub-styles with identical lists (no skipping,
        the same history flag) the first one's list is a copy of the second's, sharing its
        pages; three cannot be ordered. With history, the first sub-style's FixNeighHistory
        clears the history bits of the shared pages at each build before the second one's
        reads them, so the second sub-style finds no contact it had: returns, per sub-style,
        whether that happens to it."""
        lost = [False] * len(self.styles)
        for history in (False, True):
            same = [m for m, sub in enumerate(self.styles)
                    if not self.skips[m] and sub.history == history]
            if len(same) > 2:
                raise LammpsError("Failed to reorder neighbor lists to satisfy constraints - "
                                  "Please contact the LAMMPS developers.")
            if history and len(same) == 2:
                lost[same[1]] = True
        return lost

    def cutoff(self) -> float:
        return float(np.sqrt(self.cutsq.max()))

    def list_requests(self) -> list[tuple]:
        """(sub-style, name, history, skip, cut) of each sub-style's list request: a list
        with no skipping carries the sub-style's own cutoff (PairHybrid::init_style)."""
        skin = self.system.skin
        return [(sub, self.keywords[m], sub.history, self.skips[m],
                 None if self.skips[m] else fmt(self.cutmax_style[m] + skin))
                for m, sub in enumerate(self.styles)]

    # -- forces -------------------------------------------------------------------------------
    def sublists(self, nlist) -> list:
        if self._built_on is not nlist:
            self._lists = [
                SubList.skip(nlist, self.ijskip[m]) if self.skips[m]
                else SubList.without_history_bits(nlist) if self.history_bits_lost[m]
                else nlist for m in range(len(self.styles))]
            self._built_on = nlist
        return self._lists

    def compute(self, nlist, setup: bool = False) -> None:
        """PairHybrid::compute: each sub-style in turn on its own list into the same force
        and torque arrays; ghost forces go to their owners after the last sub-style."""
        atoms = self.system.atoms
        nlist.forward(atoms)
        n = nlist.nlocal
        nall = n + nlist.nghost
        fall = np.zeros((nall, 3))
        tall = np.zeros((nall, 3))
        fall[:n] = atoms.f
        tall[:n] = atoms.torque
        # no_virial_fdotr_compute when any sub-style cannot do f.r; with newton off the
        # virial is always summed pair by pair (Integrate::init)
        fdotr = nlist.newton and all(s.virial_fdotr for s in self.styles)
        self.virial[:] = 0.0
        # the per-atom virial on the steps a compute asks for it: the sum of the sub-styles'
        system = self.system
        per_atom = system.vflag_atom == system.ntimestep
        self.vatom = np.zeros((nall, 6)) if per_atom else None
        for sub, sublist in zip(self.styles, self.sublists(nlist)):
            if sub.history:
                sub.sync_history(sublist)
            sub.virial[:] = 0.0
            sub.vatom = np.zeros((nall, 6)) if per_atom else None
            sub.kernel(sublist, fall, tall, not setup, not fdotr)
            self.virial += sub.virial
            if per_atom:
                self.vatom += sub.vatom
        if fdotr:
            contact.virial_fdotr(nlist.xall, fall, self.virial)
        if nlist.newton:
            nlist.reverse(fall, tall)
        atoms.f[:] = fall[:n]
        atoms.torque[:] = tall[:n]

    # -- what pylmp does not model with hybrid -------------------------------------------------
    def single(self, nlist, pi, pj, rsq):
        raise LammpsError("Compute pair/local with pair_style hybrid exists in LAMMPS but is "
                          "not modelled by pylmp")

    def write_restart(self, writer) -> None:
        raise LammpsError("Restart files with pair_style hybrid exist in LAMMPS but are not "
                          "modelled by pylmp")


@style("pair", "hybrid/overlay")
class PairHybridOverlay(PairHybrid):
    """pair_style hybrid/overlay: a type pair may be assigned to several sub-styles, whose
    forces add (src/pair_hybrid_overlay.cpp)."""

    overlay = True
