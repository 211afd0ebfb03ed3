"""Base classes fixing each style family's lifecycle, after LAMMPS's style classes.

A style is built when its command is read (settings), checked against the scene by ``init`` at
each run's setup, gets its ``setup*`` calls during Verlet setup, then its per-step hooks. A fix
declares the hooks it joins (``hooks``, pylmp.hooks); the run plan calls only those, so an unused
hook costs nothing.
"""

from __future__ import annotations

import numpy as np

from ..errors import LammpsError
from ..numeric import bounds


class Style:
    """What every style shares: the interpreter and the system it acts on."""

    style_name = "?"

    def __init__(self, lmp):
        self.lmp = lmp
        self.system = lmp.system

    def init(self) -> None:
        """Run setup: validate against the scene as it is now."""


class GroupStyle(Style):
    """A style acting on a group, with an ID: what fixes and computes share."""

    def __init__(self, lmp, style_id: str, group: str, args: list[str]):
        super().__init__(lmp)
        self.id = style_id
        self.group = group
        self.groupbit = self.system.groups.bit(group)
        self.args = args
        self.settings(args)

    def settings(self, args: list[str]) -> None:
        """Read the style's own arguments (those after the style name), as LAMMPS's fix and
        compute constructors do; called last in the constructor."""

    def require_sphere(self, message: str) -> None:
        """The atoms have radius, rmass, omega and torque (atom_style sphere, the one pylmp
        models that does), else LAMMPS's ``message``."""
        if self.system.atom_style != "sphere":
            raise LammpsError(message)

    def variable_style(self, name: str, unknown: str, invalid: str, atom: bool = True) -> str:
        """The style of the variable a v_name argument names: "equal", or "atom" where
        ``atom`` allows it; otherwise LAMMPS's message ``unknown`` (no such variable) or
        ``invalid`` (another style)."""
        variables = self.lmp.variables
        if not variables.exists(name):
            raise LammpsError(unknown)
        if variables.is_equal_style(name):
            return "equal"
        if atom and variables.is_atom_style(name):
            return "atom"
        raise LammpsError(invalid)

    def find_region(self, region_id: str):
        """The region a keyword of this style names, with LAMMPS's message if it is gone."""
        region = self.system.regions.get(region_id)
        if region is None:
            raise LammpsError(f"Region {region_id} for {self.family} {self.style_name} does "
                              "not exist")
        return region


class Fix(GroupStyle):
    """fix ID group style args ... ; hooks run in input order within each hook."""

    family = "fix"

    # The step hooks the fix joins (pylmp.hooks names, as LAMMPS's setmask): the plan calls
    # only these, and the setup hooks that go with them.
    hooks: tuple[str, ...] = ()

    # Global outputs a fix offers to thermo and variables (f_ID, f_ID[i]).
    scalar_flag = False
    vector_flag = False
    size_vector = 0
    extscalar = False
    extvector = False
    extlist = None          # per-element extensive flags where a vector mixes them
    array_flag = False      # a global array (f_ID[i][j])
    peratom_flag = False    # per-atom values (f_ID in dumps, compute reduce)
    size_peratom_cols = 0   # 0: a vector per atom, else an array with this many columns
    local_flag = False
    size_local_cols = 0
    size_array_rows = 0
    size_array_cols = 0
    extarray = False
    time_integrate = False
    # the fix may act on a dynamic group (LAMMPS's dynamic_group_allow; Modify::init refuses
    # the others)
    dynamic_group_allow = False
    # the fix moves atoms between processors in pre_exchange (fix balance, fix deform):
    # pair styles with history must come first (FixNeighHistory::init)
    pre_exchange_migrate = False
    # A fix that inserts atoms (pour) forces a neighbor rebuild on the steps it inserts.
    force_reneighbor = False
    next_reneighbor = -1
    # per-atom values that live with the atoms (LAMMPS's atom->add_callback): replicate refuses
    stores_per_atom = False
    # the fix changes the box during a run (LAMMPS's box_change flags)
    box_change = False

    def modify_param(self, words: list[str]) -> int:
        """A style's own fix_modify keyword at words[0]: the number of words it used, 0 if
        the style has no such keyword (the keywords all fixes share are parsed by
        pylmp.commands.fix.modify_params)."""
        return 0

    # setup calls of Verlet::setup, in its order (the first three only for a fix declaring
    # pre_exchange, pre_neighbor, pre_force; setup for every fix)
    def setup_pre_exchange(self) -> None: ...
    def setup_pre_neighbor(self) -> None: ...
    def setup_pre_force(self) -> None: ...
    def setup(self) -> None: ...

    # per-step hooks (a subclass implements and declares the ones it joins)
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


class Compute(GroupStyle):
    """compute ID group style args ... ; values are computed on demand."""

    family = "compute"

    scalar_flag = False
    vector_flag = False
    size_vector = 0
    peratom_flag = False
    size_peratom_cols = 0   # 0: a vector per atom, else an array with this many columns
    local_flag = False
    size_local_cols = 0
    extscalar = False
    extvector = False
    array_flag = False      # a global array (c_ID[i][j])
    size_array_rows = 0
    size_array_cols = 0
    extarray = False
    tempflag = False        # a temperature compute (thermo_temp and friends)
    initialized = False     # set by a run's init; formulas may not invoke it before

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

    def compute_array(self) -> np.ndarray:
        raise LammpsError(f"Compute {self.id} does not calculate an array")

    def compute_local(self) -> np.ndarray:
        raise LammpsError(f"Compute {self.id} does not calculate local values")


class Pair(Style):
    """pair_style settings, pair_coeff per type pair, ``compute`` each step."""

    history = False   # per-contact shear history (LAMMPS's fix NEIGH_HISTORY)

    def __init__(self, lmp, args: list[str]):
        super().__init__(lmp)
        self.args = args
        self.setflag: np.ndarray | None = None   # type pairs I <= J with coefficients

    def coeff(self, args: list[str]) -> None:
        raise NotImplementedError

    def coeff_types(self, args: list[str]) -> tuple[tuple[int, int], tuple[int, int]]:
        """pair_coeff's I and J as type ranges (utils::bounds), setflag allocated on the
        first call as Pair::allocate does."""
        ntypes = self.system.atoms.ntypes
        if self.setflag is None:
            self.setflag = np.zeros((ntypes + 1, ntypes + 1), np.bool_)
        return bounds(args[0], 1, ntypes), bounds(args[1], 1, ntypes)

    def cutoff(self) -> float:
        """The largest interaction distance (for granular styles: from the radii)."""
        raise NotImplementedError

    def compute(self, neighbor_list, setup: bool = False) -> None:
        """Add the forces and torques of the listed pairs to the atoms' (``setup``: the call
        of Verlet::setup rather than of a step)."""
        raise NotImplementedError


class Region(Style):
    """region ID style args keyword value ... (src/region.h); the styles share their machinery
    in pylmp/styles/region/geometry.py.

    Matching (points as (n, 3) float64 arrays in box units):
      ``prematch()``          evaluate this step's shape variables and move/rotate variables
                              (Region::prematch); callers looping over atoms call it once
      ``match_points(x)``     (n,) bool, Region::match with the values of the last prematch
      ``inside(x)``           prematch() then match_points(x): what group/set/delete_atoms use
      ``match(x, y, z)``      one point; prematches once per timestep
      ``extent()``, ``bboxflag``, ``interior``, ``dynamic`` (move/rotate), ``varshape``
      (variable shape arguments), ``dynamic_check()`` (either), ``openflag``

    Surface (for wall styles, fix wall/gran/region):
      ``surface(x, cutoff)``  Contacts (pylmp/styles/region/contacts.py) of every point with
                              the faces nearer than cutoff (scalar or (n,) per point, box
                              units), LAMMPS's Region::surface: side and open faces honoured,
                              moving/rotating regions transform the point and the delta
      ``set_velocity()``      once per step after prematch (Region::set_velocity)
      ``velocity_contact(x, contacts)``  (m, 3) wall velocity at each contact point
                              (Region::velocity_contact; x the same points given to surface)
      ``cmax``                most contacts per point (offsets union/intersect iwall)
    """

    def __init__(self, lmp, region_id: str, args: list[str]):
        super().__init__(lmp)
        self.id = region_id
        self.args = args
        self.interior = True   # side in
        self.bboxflag = False

    def init(self) -> None:
        """Run setup (Region::init): the variables it uses still exist and are equal-style,
        the sub-regions of union/intersect still exist."""

    def inside(self, x: np.ndarray) -> np.ndarray:
        """Boolean per row of x (n, 3): the point lies in the region (honouring side)."""
        raise NotImplementedError

    def extent(self) -> tuple[np.ndarray, np.ndarray]:
        """Bounding box (lo, hi) of the interior, for regions that have one."""
        raise LammpsError(f"Region {self.id} does not have a bounding box")


class RunStyle:
    """run_style NAME args (src/update.cpp, Update::create_integrate): the integrator's
    settings. The loop is always LAMMPS's Verlet (pylmp.verlet); a run style may add work to
    its steps, the pylmp.hooks.RunExtra objects ``extras`` makes at each run's setup. The
    settings have defaults (a System starts with ``run_style verlet``), so ``from_words``
    reads the command and ``__init__`` takes the settings."""

    style_name = "?"

    @classmethod
    def from_words(cls, lmp, words) -> RunStyle:
        """The style as ``run_style NAME ...`` sets it; ``words`` (pylmp.arguments.Words)
        holds the words after NAME."""
        raise NotImplementedError

    def extras(self, lmp) -> list:
        """What this style adds to the steps of the run being set up."""
        return []
