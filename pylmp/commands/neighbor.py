"""neighbor and neigh_modify (LAMMPS's Neighbor::set / Neighbor::modify_params); the settings
live in lmp.system.neighbor and take effect at the next run."""

from __future__ import annotations

from ..arguments import Words, options
from ..errors import LammpsError, more_info
from ..numeric import bounds, numeric
from ..output import cite
from ..registry import command


@command("neighbor")
def neighbor(lmp, args: list[str]) -> None:
    """neighbor skin style: bin, nsq (the same lists as bin; only the info block differs) or
    multi (per-collection bins and stencils, pylmp.engine.neighbor_multi)."""
    if len(args) != 2:
        raise LammpsError(
            f"Illegal neighbor command: expected 2 arguments but found {len(args)}")
    settings = lmp.system.neighbor
    skin = numeric(args[0])
    if skin < 0.0:
        raise LammpsError(f"Invalid neighbor argument: {args[0]}")
    if args[1] not in ("bin", "nsq", "multi", "multi/old"):
        raise LammpsError(f"Unknown neighbor {args[0]} argument: {args[1]}")
    if args[1] == "multi":
        cite.add(lmp.out, cite.NEIGHBOR_MULTI)
    if args[1] == "multi/old":
        cite.add(lmp.out, cite.NEIGHBOR_MULTI_OLD)
        lmp.out.warning("Neighbor list style 'multi/old' is deprecated and will be removed "
                        "soon.\nPlease contact the LAMMPS developers if you cannot use style "
                        "'multi'." + more_info(35))
    settings.skin = skin
    settings.style = args[1]


@command("neigh_modify")
def neigh_modify(lmp, args: list[str]) -> None:
    """every N, delay N, check yes/no, once yes/no, page N, one N, binsize X,
    exclude type I J | group G1 G2 | molecule/intra G | molecule/inter G | none,
    collection/type N types1 ... typesN, collection/interval N cut1 ... cutN
    (src/neighbor.cpp Neighbor::modify_params)."""
    system = lmp.system
    s = system.neighbor

    def read_every(words: Words) -> None:
        s.every = words.int("neigh_modify every")
        if s.every <= 0:
            raise LammpsError(f"Invalid neigh_modify every argument: {s.every}")

    def read_delay(words: Words) -> None:
        s.delay = words.int("neigh_modify delay")
        if s.delay < 0:
            raise LammpsError(f"Invalid neigh_modify delay argument: {s.delay}")

    def read_check(words: Words) -> None:
        s.check = words.logical("neigh_modify check")

    def read_once(words: Words) -> None:
        s.once = words.logical("neigh_modify once")

    def read_page(words: Words) -> None:
        s.page = words.int("neigh_modify page")

    def read_one(words: Words) -> None:
        s.one = words.int("neigh_modify one")

    def read_binsize(words: Words) -> None:
        binsize = words.float("neigh_modify binsize")
        s.binsize = binsize if binsize > 0.0 else 0.0

    def read_include(words: Words) -> None:
        group = words.word("neigh_modify include")
        if system.groups.find(group) < 0:
            raise LammpsError(f"Invalid include keyword: group {group} not found")
        raise LammpsError("Invalid include keyword: atom_modify first command must be used")

    def collection_count(words: Words, keyword: str) -> int:
        """How many collections collection/type or collection/interval defines: the multi
        setting they need, a count of at least 1, and that many words after it."""
        if s.style != "multi":
            raise LammpsError(f"Cannot use {keyword} command without multi setting")
        words.need(1, f"neigh_modify {keyword}")
        count = words.int()
        if count < 1:
            raise LammpsError(f"Invalid {keyword} keyword: illegal number of custom "
                              f"collections: {count}")
        if len(words) < count:
            raise LammpsError(f"Invalid {keyword} keyword: expected {count} separate lists "
                              "of types")
        return count

    def read_collection_type(words: Words) -> None:
        count = collection_count(words, "collection/type")
        ntypes = system.atoms.ntypes
        owner = [-1] * (ntypes + 1)
        collections = []
        for c in range(count):
            types = []
            for word in words.word().split(","):
                lo, hi = bounds(word, 1, ntypes)
                for t in range(lo, hi + 1):
                    if owner[t] != -1:
                        raise LammpsError(
                            "Type specified more than once in collection/type command")
                    owner[t] = c
                    types.append(t)
            collections.append(types)
        if -1 in owner[1:]:
            raise LammpsError("Type missing in collection/type command")
        s.collection_types = collections
        s.collection_cuts = None
        system.comm_cutoff_multi = {}

    def read_collection_interval(words: Words) -> None:
        count = collection_count(words, "collection/interval")
        cuts = []
        for _ in range(count):
            cuts.append(words.float())
            if len(cuts) > 1 and cuts[-2] >= cuts[-1]:
                raise LammpsError(
                    "Nonsequential interval cutoffs in collection/interval setting")
        s.collection_cuts = cuts
        s.collection_types = None
        system.comm_cutoff_multi = {}

    def unknown(key: str) -> LammpsError:
        if key == "cluster":
            return LammpsError(
                f"Neigh_modify keyword {key} exists in LAMMPS but is not modelled by pylmp")
        return LammpsError(f"Unknown neigh_modify keyword: {key}")

    options(Words(args, "neigh_modify"),
            {"every": read_every, "delay": read_delay, "check": read_check, "once": read_once,
             "page": read_page, "one": read_one, "binsize": read_binsize,
             "exclude": lambda words: _exclude(lmp, words), "include": read_include,
             "collection/type": read_collection_type,
             "collection/interval": read_collection_interval}, unknown)


def _exclude(lmp, words: Words) -> None:
    system = lmp.system
    s = system.neighbor
    kind = words.word("neigh_modify exclude")
    if kind == "type":
        words.need(2, "neigh_modify exclude type")
        s.exclude_types.append((words.int(), words.int()))
    elif kind == "group":
        names = words.take(2, "neigh_modify exclude group")
        for name in names:
            if system.groups.find(name) < 0:
                raise LammpsError(f"Invalid exclude group keyword: group {name} not found")
            if name in system.groups.dynamic:
                raise LammpsError(
                    "Neigh_modify exclude group is not compatible with dynamic groups")
        s.exclude_groups.append(tuple(system.groups.bit(name) for name in names))
    elif kind in ("molecule/inter", "molecule/intra"):
        words.need(1, "neigh_modify exclude molecule")
        if system.atoms.molecule is None:
            raise LammpsError("Neigh_modify exclude molecule requires atom attribute molecule")
        name = words.word()
        index = system.groups.find(name)
        if index < 0:
            raise LammpsError(f"Invalid exclude keyword:group {name} not found")
        s.exclude_molecules.append((index, kind == "molecule/intra"))
    elif kind == "none":
        s.exclude_types.clear()
        s.exclude_groups.clear()
        s.exclude_molecules.clear()
    else:
        raise LammpsError(f"Unknown neigh_modify exclude keyword: {kind}")
