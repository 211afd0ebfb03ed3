"""Base classes fixing each style family's lifecycle, after LAMMPS's style classes.

A style is built when its command is read (settings), checked against the scene by ``init`` at
each run's setup, gets its ``setup*`` calls during Verlet setup, then its per-step hooks. The run
plan calls only the hooks a class overrides, so an unused hook costs nothing.
"""

from __future__ import annotations

import numpy as np

from ..errors import LammpsError

FIX_HOOKS = (
    "initial_integrate", "post_integrate", "pre_exchange", "pre_neighbor", "pre_force",
    "post_force", "final_integrate", "end_of_step",
)


class Style:
    """What every style shares: the interpreter and the system it acts on."""

    style_name = "?"

    def __init__(self, lmp):
        self.lmp = lmp
        self.system = lmp.system

    def init(self) -> None:
        """Run setup: validate against the scene as it is now."""


class Fix(Style):
    """fix ID group style args ... ; hooks run in input order within each hook."""

    # Global outputs a fix offers to thermo and variables (f_ID, f_ID[i]).
    scalar_flag = False
    vector_flag = False
    size_vector = 0
    extscalar = False
    extvector = False
    extlist = None          # per-element extensive flags where a vector mixes them
    array_flag = False      # a global array (f_ID[i][j])
    size_array_rows = 0
    size_array_cols = 0
    extarray = False
    time_integrate = False
    # A fix that inserts atoms (pour) forces a neighbor rebuild on the steps it inserts.
    force_reneighbor = False
    next_reneighbor = -1

    def __init__(self, lmp, fix_id: str, group: str, args: list[str]):
        super().__init__(lmp)
        self.id = fix_id
        self.group = group
        self.groupbit = self.system.groups.bit(group)
        self.args = args

    def hooks(self) -> set[str]:
        return {h for h in FIX_HOOKS if getattr(type(self), h) is not getattr(Fix, h)}

    def modify_param(self, words: list[str]) -> int:
        """A style's own fix_modify keyword at words[0]: the number of words it used, 0 if
        the style has no such keyword (the keywords all fixes share are parsed by
        pylmp.commands.fix.modify_params)."""
        return 0

    # setup calls of Verlet::setup, in its order
    def setup_pre_exchange(self) -> None: ...
    def setup_pre_neighbor(self) -> None: ...
    def setup(self) -> None: ...

    # per-step hooks (a subclass overrides the ones it needs)
    def initial_integrate(self) -> None: ...
    def post_integrate(self) -> None: ...
    def pre_exchange(self) -> None: ...
    def pre_neighbor(self) -> None: ...
    def pre_force(self) -> None: ...
    def post_force(self) -> None: ...
    def final_integrate(self) -> None: ...
    def end_of_step(self) -> None: ...

    def post_run(self) -> None: ...

    def max_insert_radius(self, itype: int) -> float:
        """Largest radius of type-itype atoms this fix will add later (fix pour), so the pair
        cutoff covers grains yet to come, as LAMMPS's granular pair init_style asks fixes."""
        return 0.0

    def compute_scalar(self) -> float:
        raise LammpsError(f"Fix {self.id} does not calculate a scalar")

    def compute_vector(self, i: int) -> float:
        raise LammpsError(f"Fix {self.id} does not calculate a vector")

    def compute_array(self, i: int, j: int) -> float:
        raise LammpsError(f"Fix {self.id} does not calculate an array")

    def unfix(self) -> None:
        """Release per-atom storage when the fix is deleted."""


class Compute(Style):
    """compute ID group style args ... ; values are computed on demand."""

    scalar_flag = False
    vector_flag = False
    size_vector = 0
    peratom_flag = False
    size_peratom_cols = 0   # 0: a vector per atom, else an array with this many columns
    local_flag = False
    size_local_cols = 0
    extscalar = False
    extvector = False
    tempflag = False        # a temperature compute (thermo_temp and friends)
    initialized = False     # set by a run's init; formulas may not invoke it before

    def __init__(self, lmp, compute_id: str, group: str, args: list[str]):
        super().__init__(lmp)
        self.id = compute_id
        self.group = group
        self.groupbit = self.system.groups.bit(group)
        self.args = args

    def modify_param(self, words: list[str]) -> int:
        """A compute_modify keyword of this style's own at words[0]: the number of words it
        used, 0 if it is not one (the caller reports that)."""
        return 0

    def setup(self) -> None:
        """At each run's setup, before the fixes' setup (Modify::setup)."""

    def compute_scalar(self) -> float:
        raise LammpsError(f"Compute {self.id} does not calculate a scalar")

    def compute_vector(self) -> np.ndarray:
        raise LammpsError(f"Compute {self.id} does not calculate a vector")

    def compute_peratom(self) -> np.ndarray:
        raise LammpsError(f"Compute {self.id} does not calculate per-atom values")

    def compute_local(self) -> np.ndarray:
        raise LammpsError(f"Compute {self.id} does not calculate local values")


class Pair(Style):
    """pair_style settings, pair_coeff per type pair, ``compute`` each step."""

    def __init__(self, lmp, args: list[str]):
        super().__init__(lmp)
        self.args = args

    def coeff(self, args: list[str]) -> None:
        raise NotImplementedError

    def cutoff(self) -> float:
        """The largest interaction distance (for granular styles: from the radii)."""
        raise NotImplementedError

    def compute(self, neighbor_list) -> None:
        raise NotImplementedError


class Region(Style):
    """region ID style args keyword value ... ; ``inside`` answers for many points at once."""

    def __init__(self, lmp, region_id: str, args: list[str]):
        super().__init__(lmp)
        self.id = region_id
        self.args = args
        self.interior = True   # side in

    def inside(self, x: np.ndarray) -> np.ndarray:
        """Boolean per row of x (n, 3): the point lies in the region (honouring side)."""
        raise NotImplementedError

    def extent(self) -> tuple[np.ndarray, np.ndarray]:
        """Bounding box (lo, hi) of the interior, for regions that have one."""
        raise LammpsError(f"Region {self.id} does not have a bounding box")
