"""A Python interface shaped like the ``lammps`` module's, so a driver script switches engines
by one import:

    from pylmp.api import lammps        # instead of: from lammps import lammps
    with lammps(cmdargs=["-log", "none"]) as L:
        L.file("in.pour")
        print(L.get_thermo("ke"), L.extract_atom("x")[:3])

Errors raise ``pylmp.errors.LammpsError`` after the ERROR line is written to screen and log,
as LAMMPS's library raises after printing its message. Per-atom data come back as numpy arrays
(views of pylmp's columns), so ``L.numpy`` is the object itself.
"""

from __future__ import annotations

import time

from .cli import parse_args, start, wall_time
from .errors import LammpsError
from .script.expression import VERSION

# variable kinds of extract_variable, as in the lammps module (LMP_VAR_*)
LMP_VAR_EQUAL = 0
LMP_VAR_ATOM = 1
LMP_VAR_VECTOR = 2
LMP_VAR_STRING = 3


class lammps:  # noqa: N801 - the lammps module's class name
    def __init__(self, name: str = "", cmdargs: list[str] | None = None, ptr=None, comm=None):
        if ptr is not None or comm is not None:
            raise LammpsError("pylmp.api.lammps does not take an existing LAMMPS pointer or "
                              "an MPI communicator")
        self.opts = parse_args(list(cmdargs or []))
        if self.opts.input is not None:
            raise LammpsError("-in is not used by the library interface: call file() instead")
        self.lmp = start(self.opts)
        self._closed = False

    # -- running commands -----------------------------------------------------------------
    def _call(self, fn, *args):
        if self._closed:
            raise LammpsError("This lammps instance has been closed")
        try:
            return fn(*args)
        except LammpsError as err:
            self.lmp.out.message(err.format())
            self.lmp.out.flush()
            raise

    def file(self, path: str) -> None:
        self._call(self.lmp.file, path)

    def command(self, cmd: str) -> None:
        self._call(self.lmp.command, cmd)

    def commands_list(self, cmdlist) -> None:
        self._call(self.lmp.commands_list, list(cmdlist))

    def commands_string(self, multicmd: str) -> None:
        self._call(self.lmp.commands_string, multicmd)

    def close(self) -> None:
        """End this instance: the total wall time line, then screen and log are closed."""
        if self._closed:
            return
        self._closed = True
        out = self.lmp.out
        out.message(wall_time(time.perf_counter() - self.lmp.start_time))
        self.lmp.release()
        out.close()

    finalize = close

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        self.close()

    # -- information ----------------------------------------------------------------------
    def version(self) -> int:
        """The LAMMPS version whose input syntax pylmp reads (22 Jul 2025 -> 20250722)."""
        return VERSION

    @property
    def numpy(self):
        return self

    @property
    def system(self):
        return self.lmp.system

    def get_natoms(self) -> int:
        return int(self.lmp.system.atoms.n)

    def extract_atom(self, name: str, *_ignored):
        """A per-atom column (x, v, f, id, type, mask, image, radius, rmass, omega, torque;
        molecule, q, temperature, heatflow and i_/d_/i2_/d2_ names once fix property/atom
        adds them) as a numpy array, or None for a property pylmp's atoms do not have."""
        atoms = self.lmp.system.atoms
        if name == "mass":
            return self.lmp.system.mass_by_type
        if name == "image":
            return packed_image(atoms.image)
        if name in atoms.extra:
            return atoms.extra[name][: atoms.n]
        for prefix in ("i2_", "d2_", "i_", "d_"):   # fix property/atom custom properties
            if name.startswith(prefix) and name[len(prefix):] in atoms.custom:
                return atoms.custom_column(name[len(prefix):])
        try:
            return getattr(atoms, name)
        except AttributeError:
            return None

    def get_thermo(self, name: str) -> float:
        return self._call(self.lmp.variables.keyword, name)

    def extract_global(self, name: str, *_ignored):
        system = self.lmp.system
        box = system.box
        values = {
            "ntimestep": lambda: system.ntimestep,
            "dt": lambda: system.dt,
            "atime": lambda: system.atime,
            "atimestep": lambda: system.atimestep,
            "natoms": lambda: system.atoms.n,
            "nlocal": lambda: system.atoms.n,
            "ntypes": lambda: system.atoms.ntypes,
            "dimension": lambda: system.dimension,
            "units": lambda: system.units.style,
            "boxlo": lambda: list(map(float, box.lo)),
            "boxhi": lambda: list(map(float, box.hi)),
            "boxxlo": lambda: float(box.lo[0]), "boxxhi": lambda: float(box.hi[0]),
            "boxylo": lambda: float(box.lo[1]), "boxyhi": lambda: float(box.hi[1]),
            "boxzlo": lambda: float(box.lo[2]), "boxzhi": lambda: float(box.hi[2]),
            "periodicity": lambda: [int(p) for p in box.periodic],
            "xperiodic": lambda: int(box.periodic[0]),
            "yperiodic": lambda: int(box.periodic[1]),
            "zperiodic": lambda: int(box.periodic[2]),
            "newton_pair": lambda: int(system.newton_pair),
        }
        fn = values.get(name)
        return None if fn is None else fn()

    def extract_variable(self, name: str, group: str | None = None,
                         vartype: int = LMP_VAR_EQUAL):
        """An equal-style variable's value (float) or a string-like variable's text."""
        variables = self.lmp.variables
        if not variables.exists(name):
            return None
        if vartype == LMP_VAR_EQUAL and variables.is_equal_style(name):
            return self._call(variables.evaluate, name)
        if vartype in (LMP_VAR_EQUAL, LMP_VAR_STRING):
            return self._call(variables.retrieve, name)
        raise LammpsError("extract_variable: atom- and vector-style variables are not "
                          "modelled by pylmp")

    def set_variable(self, name: str, value) -> None:
        """As the lammps module: (re)define a string variable."""
        self.command(f'variable {name} string "{value}"')

    def evaluate(self, formula: str) -> float:
        return self._call(self.lmp.evaluate, formula)


def packed_image(image):
    """Image flags packed as LAMMPS's imageint (10 bits per dimension, offset 512), the form
    its extract_atom("image") returns; a copy, not a view."""
    import numpy as np

    flags = image.astype(np.int32) + 512
    return ((flags[:, 2] << 20) | (flags[:, 1] << 10) | flags[:, 0]).astype(np.int32)
