"""LAMMPS's Python module in this process. Its liblammps needs MPICH's libmpi loaded first
(the ``lmp`` launcher does the same); the mpich wheel that ``lammps[mpi]`` brings has it."""

from __future__ import annotations

import ctypes
import re
from importlib import metadata

_CLASS = None


def lammps_class():
    """The ``lammps.lammps`` class, ready to instantiate; ImportError when it cannot load."""
    global _CLASS
    if _CLASS is None:
        try:
            mpi = next(p.locate() for p in metadata.files("mpich") or ()
                       if re.search(r"libmpi\.so\.\d+$", str(p)))
        except (StopIteration, metadata.PackageNotFoundError):
            raise ImportError("no MPICH library: pip install 'lammps[mpi]'") from None
        ctypes.CDLL(str(mpi), mode=ctypes.RTLD_GLOBAL)
        from lammps import lammps

        _CLASS = lammps
    return _CLASS
